// Optional interface a block implements alongside Block to tell the engine which step-loop calls
// would change nothing, so that the plan leaves them out:
//   class Demux final : public superblock::Block, public superblock::StepHints { ... };
// compile() queries it once (dynamic_cast, after initialize order and widths are fixed), never the
// step loop. A block without it gets every call of block.hpp's call order. A hint must be true for
// the whole run of that instance; the results must be the same with and without it (tests/perf).
#pragma once

namespace superblock {

class StepHints {
 public:
  virtual ~StepHints();  // defined in libsuperblock: one type_info for engine and plugins

  // Output `output` is elements [offset, offset + its width) of input `input`, unchanged. When
  // this holds for every output of a block without states, the engine binds the readers of those
  // outputs to the input's storage and never calls the block's output() (a zero-copy view, as
  // Inport/Outport are). Otherwise the hint is ignored.
  virtual bool outputIsSlice(int output, int& input, int& offset) const {
    (void)output, (void)input, (void)offset;
    return false;
  }
  // Input `input` is copied unchanged to elements [offset, offset + its width) of output
  // `output`. When this holds for every input of a block without states, and each signal feeding
  // it is computed by a block that writes it nowhere else, the engine places those signals inside
  // the output's storage (their producers write there directly) and never calls output(): a
  // zero-copy concatenation. Otherwise the block runs as usual.
  virtual bool inputIsSlice(int input, int& output, int& offset) const {
    (void)input, (void)output, (void)offset;
    return false;
  }
  // update() does nothing for this instance: it is left out of the update pass.
  virtual bool needsUpdate() const { return true; }
  // output() is a function of the inputs and the time alone (no memory, no side effects; a
  // block without states whose update() does nothing). At major steps the engine then calls it
  // only at the steps at which something reads it: a block that runs every step, a discrete
  // block at its hits, a log row, a root outport. Honoured for Continuous blocks whose readers
  // all run at one rate (e.g. a command shaping chain that only feeds a 10 ms controller).
  virtual bool outputOnDemand() const { return false; }
  // The outputs computed at a major step hold until the next one (they depend on the tick, not on
  // the stage time or the states): output() is not called at solver stages.
  virtual bool outputHeldBetweenMajorSteps() const { return false; }
};

// Blocks whose update() does nothing say so, and the engine leaves them out of the update pass:
// class Gain final : public superblock::Block, public superblock::NoUpdate.
struct NoUpdate : StepHints {
  bool needsUpdate() const override { return false; }
};
// ... and those whose output() is moreover a function of the inputs and the time alone, so the
// engine may compute it only when something reads it: class Sum final : public Block, public Memoryless.
struct Memoryless : NoUpdate {
  bool outputOnDemand() const override { return true; }
};

}  // namespace superblock
