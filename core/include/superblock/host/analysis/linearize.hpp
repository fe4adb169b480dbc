// Linearization of a compiled diagram by finite differences of the model's own passes.
//
// Whole diagram, purely continuous: dx = A x + B u, y = C x + D u from the root Inports (u) to the
// root Outports (y), by central differences of Model::derivatives()/outputs().
// Whole diagram with discrete blocks: the sampled-data map over one frame F (the largest discrete
// period; every discrete period must divide it) of z = [continuous X; discrete Xd]:
// z(k+1) = A z(k) + B u(k), y(k) = C z(k) + D u(k), by central differences of one frame of the real
// step loop (outputs, updates, integration), so it is exact to the solver's accuracy; the
// eigenvalues of A are the closed-loop discrete roots. Root inputs are held over the frame.
// One block (--block): the continuous model of that block or superblock alone, from its input ports
// to its output ports, about the operating point it sees in the diagram: its states and inputs are
// perturbed in place, only its own blocks run, every other signal keeps its value.
// Blocks with memory outside their declared states (an estimator) are held frozen and listed in
// LinearModel::frozen, so an adaptive loop gives its frozen-parameter roots, never silently.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "superblock/host/diagram.hpp"
#include "superblock/host/model.hpp"

namespace superblock::analysis {

struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  bool discrete = false;   // true: a sampled-data map over `period`
  double period = 0.0;     // the frame (s) when discrete
  double at = 0.0;         // operating time (s)
  std::vector<std::string> states, inputs, outputs;  // one label per element
  // Blocks evaluated whose internal memory (superblock::InternalState) was held at its value at `at`:
  // the model is the frozen-parameter linearization with respect to them.
  std::vector<std::string> frozen;
};

struct LinearizeOptions {
  double at = 0.0;                   // linearize about the state at this time (simulated to it)
  std::string block;                 // "" = whole diagram; else a block or superblock path
  std::vector<std::string> inputs;   // --block: input port names to keep ("" / empty = all)
  std::vector<std::string> outputs;  // --block: output port names to keep
  // Central-difference step of element i: delta * max(1, |z_i|) (per-state scaling).
  double delta = 1e-5;
};

// `diagram` must be the node `model` was compiled from (it names the superblock ports). The model
// is re-initialized as needed. Throws Error(Usage) for a bad --block / --at, Error(SampleTime) when
// the discrete rates have no common frame.
LinearModel linearize(const DiagramNode& diagram, Model& model, const LinearizeOptions& options);

// Eigenvalues sorted by modulus (then by argument), as complex numbers.
std::vector<std::complex<double>> eigenvaluesByModulus(const Eigen::MatrixXd& A);
// The order used for every printed set of roots and zeros: by modulus, then real, then imaginary part.
void sortByModulus(std::vector<std::complex<double>>& v);

}  // namespace superblock::analysis
