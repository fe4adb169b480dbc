// The run of a compiled model in steps, for a caller that writes inputs between them (the
// exported FMU's doStep). simulate() (engine.hpp) is
//   Simulation s(model); s.start(); s.advanceTo(model.finalTick()); return s.finish();
// so that both compute the same signals, bit for bit.
//
// Call order: Simulation(model) (allocates everything), start() (Model::initialize(), which zeroes
// the storage), then any number of advanceTo(tick) with ticks not decreasing and <= finalTick(),
// with outputs() in between when the outputs at the open step are wanted, then finish() once.
// Between calls the caller may write the storage of the root Inports (their output() writes
// nothing): the next output pass of the open major step reads it.
#pragma once

#include <cstdint>
#include <memory>

#include "superblock/host/engine.hpp"

namespace superblock {

class Model;

struct SimulationOptions {
  bool keep_log = true;  // off: RunResult::samples stays empty (nothing allocated for the log)
};

class Simulation {
 public:
  explicit Simulation(Model& model, SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Model::initialize(). False when it failed (the error is in finish()'s result).
  bool start();
  // Completes the open major step (its outputs if not yet computed, its updates and the
  // integration) and every one after it until time reaches grid tick `tick`, whose major step is
  // left open: its outputs are computed by outputs(), the next advanceTo() or finish(). A tick at
  // or before the open one does nothing. False when the run has ended (an error, a block's stop,
  // or the final tick reached).
  bool advanceTo(std::int64_t tick);
  // The output pass of the open major step (finiteness check, log row, events), once per step.
  // False when the run has ended.
  bool outputs();
  // After outputs(), when the caller has changed inputs since: the blocks' outputs again (and the
  // finiteness check), without a second log row or event record. False when the run has ended.
  bool recomputeOutputs();
  // The open step's outputs if not yet computed, then every block's finish() and metrics().
  RunResult finish();

  // The time and grid tick of the open major step.
  double time() const;
  std::int64_t tick() const;
  // Whether the run can go on (no error, no stop, final tick not yet passed).
  bool running() const;
  // The error that ended the run, or null.
  const Error* error() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace superblock
