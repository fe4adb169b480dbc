// The block interface that every block type implements, in the engine and in plugins.
//
// Call order for one block instance (the engine guarantees it):
//   1. constructor (from the factory, with evaluated Params): declare ports with addInput/addOutput
//   2. inferWidths(w)       repeatedly, until no port width changes; all widths known afterwards
//   3. feedthrough(i, j), continuousStates(), discreteStates()   queried once, after widths
//                           (inputWidth()/outputWidth() are valid from here on)
//   4. initialize(ctx)      once before t=0: allocate everything, set x0 in x() and xd()
//   5. step loop, at every major step t_n in order of the sorted diagram:
//        output(ctx)        Continuous: every major and minor step; Discrete: at hits only;
//                           Constant: once at t=0
//        update(ctx)        after all outputs of the step are computed:
//                           Discrete: at hits; Continuous: at every major step (major-step memory)
//      and between major steps, at every solver stage, for the Continuous blocks that feed a state
//        output(ctx)        derivative (directly or not), with ctx.major == false
//        derivatives(ctx)   writes dx() from x() and the inputs
//   6. finish(ctx)          once after the last step, also when the run failed
//   7. metrics()            end-of-run numbers for run.json
// Nothing in 5 may allocate, throw for ordinary input, or look anything up by name: do all of that
// in the constructor or initialize(). A block that detects a fatal condition mid-run may throw
// superblock::Error(ErrorCode::BlockFailure, ...); the engine adds its path and the time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "superblock/sdk/error.hpp"
#include "superblock/sdk/sample_time.hpp"

namespace superblock {

struct PortSpec {
  std::string name;
  int width = -1;  // -1: inferred
  std::string doc;
};

// Width inference view handed to Block::inferWidths. -1 means not yet known.
class Widths {
 public:
  Widths(std::vector<int>& in, std::vector<int>& out) : in_(in), out_(out) {}
  int numInputs() const { return static_cast<int>(in_.size()); }
  int numOutputs() const { return static_cast<int>(out_.size()); }
  int in(int i) const { return in_.at(i); }
  int out(int j) const { return out_.at(j); }
  // Set a width; setting a different width than a known one throws Error(Width).
  void setIn(int i, int width);
  void setOut(int j, int width);
  bool changed() const { return changed_; }
  void resetChanged() { changed_ = false; }

 private:
  std::vector<int>& in_;
  std::vector<int>& out_;
  bool changed_ = false;
};

// What a block gets before t=0.
struct InitContext {
  std::string path;            // full block path, e.g. "ctrl/intlim"
  SampleTime sample_time;      // resolved: Continuous, Discrete or Constant
  double base_step = 0.0;      // simulation base step (s)
  double t_final = 0.0;        // end time (s)
  std::uint64_t seed = 0;      // stream seed for this block: from the run seed and the block path
};

// What a block gets in the step loop.
struct StepContext {
  double t = 0.0;      // current time (s)
  bool major = true;   // false at solver stages between major steps
  std::int64_t tick = 0;  // index of the major step (t = tick * base_step at major steps)
};

class Block {
 public:
  virtual ~Block() = default;

  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  // ---- declared ports (fixed by the constructor) ----
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }

  // ---- before t=0 ----
  // Default: sets every declared fixed port width. Override to relate widths (y same as u, ...).
  virtual void inferWidths(Widths& w);
  // Whether output j depends on input i at the same instant. Default: true (conservative).
  virtual bool feedthrough(int input, int output) const;
  virtual int continuousStates() const { return 0; }
  virtual int discreteStates() const { return 0; }
  virtual void initialize(const InitContext& ctx) { (void)ctx; }

  // ---- step loop ----
  virtual void output(const StepContext& ctx) = 0;
  virtual void update(const StepContext& ctx) { (void)ctx; }
  virtual void derivatives(const StepContext& ctx) { (void)ctx; }

  // ---- after the run ----
  virtual void finish(const StepContext& ctx) { (void)ctx; }
  virtual nlohmann::json metrics() const { return nullptr; }

  // ---- engine side: binding of ports and states (called by the engine only) ----
  void bindInput(int i, const double* data, int width);
  void bindOutput(int j, double* data, int width);
  void bindStates(double* x, double* dx, double* xd);
  int inputWidth(int i) const { return in_width_[i]; }
  int outputWidth(int j) const { return out_width_[j]; }

 protected:
  Block() = default;

  // Declare ports in the constructor. width -1: inferred.
  int addInput(std::string name, int width = -1, std::string doc = {});
  int addOutput(std::string name, int width = -1, std::string doc = {});

  // Views of the bound signals and states (valid from initialize() on).
  Eigen::Map<const Eigen::VectorXd> in(int i) const {
    return Eigen::Map<const Eigen::VectorXd>(in_ptr_[i], in_width_[i]);
  }
  Eigen::Map<Eigen::VectorXd> out(int j) {
    return Eigen::Map<Eigen::VectorXd>(out_ptr_[j], out_width_[j]);
  }
  const double* inData(int i) const { return in_ptr_[i]; }
  double* outData(int j) { return out_ptr_[j]; }
  Eigen::Map<Eigen::VectorXd> x() { return Eigen::Map<Eigen::VectorXd>(x_, continuousStates()); }
  Eigen::Map<Eigen::VectorXd> dx() { return Eigen::Map<Eigen::VectorXd>(dx_, continuousStates()); }
  Eigen::Map<Eigen::VectorXd> xd() { return Eigen::Map<Eigen::VectorXd>(xd_, discreteStates()); }

 private:
  std::vector<PortSpec> inputs_;
  std::vector<PortSpec> outputs_;
  std::vector<const double*> in_ptr_;
  std::vector<int> in_width_;
  std::vector<double*> out_ptr_;
  std::vector<int> out_width_;
  double* x_ = nullptr;
  double* dx_ = nullptr;
  double* xd_ = nullptr;
};

}  // namespace superblock
