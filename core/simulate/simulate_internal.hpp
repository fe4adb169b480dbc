// The continuous-state integrators of simulate(). Internal to the core.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "superblock/host/model.hpp"

namespace superblock {

// Runs call(entry) for the entries of a pass (each with .index, the block's) that are due. The
// block the pass is in is noted in `current` only when it throws, not with a store per call.
// The passes of Model and the solver stages share it.
template <class List, class Due, class Call>
void walkPass(const List& list, int& current, Due&& due, Call&& call) {
  const auto* at = list.data();
  try {
    for (const auto& e : list) {
      if (!due(e)) continue;
      at = &e;
      call(e);
    }
  } catch (...) {
    current = at->index;
    throw;
  }
}

// Advances the model's continuous states X from a major step t to t + h. Everything it needs is
// allocated by the constructor, before t = 0.
class Integrator {
 public:
  virtual ~Integrator() = default;
  // Integrates over [t, t + h]; stage evaluations call the Continuous blocks' output() (minor)
  // and derivatives(). Throws whatever a block throws; Error(Numerical) if dopri5 cannot proceed.
  virtual void advance(double t, double h, std::int64_t tick) = 0;
  // Time of the last stage evaluated (to date a failure).
  double stageTime() const { return stage_t_; }
  // The block whose stage output() threw, -1 if the derivatives pass threw (then
  // Model::currentBlock() names it).
  int stageBlock() const { return stage_block_; }
  // True when the integrator itself gave up (not a block).
  bool failed() const { return failed_; }

 protected:
  double stage_t_ = 0.0;
  int stage_block_ = -1;
  bool failed_ = false;
};

// Stage pruning: at solver stages only the Continuous blocks whose outputs reach a block with
// continuous states run output() (then every derivatives()). The other Continuous blocks' stage
// outputs are never read before the next major step recomputes them (discrete blocks, logs and
// the finiteness check run at major steps only), so the states are the same as with
// Model::outputs() + Model::derivatives(). Model::outputs() itself is unchanged (linearisation
// reads root outports at stages).
// The pruned list, in order: the blocks with states, and every Continuous block feeding any input
// of one already in the list (all inputs, conservatively: derivatives() may read any of them),
// except views (never called) and blocks whose output is held between major steps (StepHints),
// whose inputs are then not followed either.
std::vector<int> stageBlocks(const Model& model);
// On by default; off evaluates every Continuous block at every stage (the reference, for tests).
void setStagePruning(bool on);
bool stagePruning();

// StepHints (step_hints.hpp): views, skipped updates, outputs held at stages. Read by compile();
// on by default; off compiles the plan that calls every block (the reference, for tests).
void setStepHints(bool on);
bool stepHints();

// rk4 (runge_kutta4), euler, or dopri5 (controlled runge_kutta_dopri5 with the model's rtol and
// atol, landing exactly on every major step). The solver name was checked by compile().
std::unique_ptr<Integrator> makeIntegrator(Model& model);

}  // namespace superblock
