// The compiled model: the flattened diagram as an execution plan, produced by compile().
//
// Storage: one contiguous vector holds every output signal (each output port an offset and a
// width), one the continuous states X, one their derivatives dX, one the discrete states Xd. Every
// Block's ports and states are bound to that storage once, by compile(). Inport/Outport blocks
// inside sub-diagrams are pure aliases: an input fed through any chain of them is bound directly to
// the producing output, so nothing is copied at run time. A root-level Inport is a zero source of
// its width (the input of a linearization), a root-level Outport a sink (its output).
//
// Time is counted in ticks of the base step h = simulation.step: t_n = n*h, n = 0..finalTick().
// A Discrete block with period p*h and offset o*h runs at ticks n >= o with (n - o) % p == 0.
//
// Random streams: InitContext::seed of each block is splitmix64(run seed XOR FNV-1a-64(block
// path)), so every random block has its own stream, reproducible and independent of the order or
// the number of other blocks.
//
// Log columns: "time" first, then one per logged element: the log's name (default: its signal as
// written) for a width-1 signal, name[i] with i = 0..width-1 otherwise. Logs written inside a
// sub-diagram are prefixed with the superblock path and '/': "ctrl/e".
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "superblock/sdk/block.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/sdk/sample_time.hpp"

namespace superblock {

class AcceleratedPlan;  // core/accelerate/accelerate.hpp: made by accelerate() (engine.hpp)

// The blocks' events of one major step (Block::reportReset, requestStop), collected by the engine.
// Sized by compile(); recording allocates nothing.
class ModelEvents final : public EventSink {
 public:
  struct Pending {
    int block = -1;
    EventKind kind = EventKind::Reset;
  };
  void blockEvent(int block, EventKind kind) override {
    if (kind == EventKind::Stop && stop_block < 0) stop_block = block;
    reset = reset || kind == EventKind::Reset;
    if (count < pending.size()) pending[count++] = {block, kind};
  }
  void clear() { count = 0, reset = false, stop_block = -1; }
  std::vector<Pending> pending;  // [0, count) this major step
  std::size_t count = 0;
  bool reset = false;   // some block changed X
  int stop_block = -1;  // the first block that asked to stop
};

// One executing block of the flattened diagram.
struct ModelBlock {
  std::string path;    // full path, e.g. "ctrl/k1"
  std::string type;    // block type id
  std::string plugin;  // plugin that provides the type ("builtin" for the core types)
  Location where;      // file and pointer of the block object, block_path = path
  SampleTimeRule rule = SampleTimeRule::Inherited;
  SampleTime sample_time;           // resolved: Continuous, Discrete or Constant
  std::int64_t period_ticks = 0;    // Discrete: period / h
  std::int64_t offset_ticks = 0;    // Discrete: offset / h
  std::unique_ptr<Block> block;
  std::vector<int> inputs;   // per input: index of the signal bound to it
  std::vector<int> outputs;  // per output: index of its signal
  int x_offset = 0;          // continuous states: X[x_offset .. x_offset + nx)
  int nx = 0;
  int xd_offset = 0;         // discrete states: Xd[xd_offset .. xd_offset + nxd)
  int nxd = 0;
  std::uint64_t seed = 0;    // InitContext::seed
  // From StepHints (step_hints.hpp), fixed by compile():
  bool view = false;          // every output a slice of an input: never called in the step loop
  bool held_at_stages = false;  // output() not needed at solver stages
  bool on_demand = false;       // major-step output() only at the rate of its readers
  int crossings = 0;            // zero-crossing functions the run locates (0 when it does not)
  int group = -1;               // the innermost conditional superblock it is in, -1: none

  // Whether the block's output()/update() run at major step `tick`.
  bool hits(std::int64_t tick) const {
    switch (sample_time.kind) {
      case SampleTime::Kind::Continuous: return true;
      case SampleTime::Kind::Constant: return tick == 0;
      case SampleTime::Kind::Discrete:
        return tick >= offset_ticks && (tick - offset_ticks) % period_ticks == 0;
      case SampleTime::Kind::Inherited: break;
    }
    return false;
  }
};

// The storage of one output port of an executing block.
struct ModelSignal {
  std::string name;        // "path.port", e.g. "ctrl/k1.y"
  int block = -1;          // index into Model::blocks()
  int port = -1;           // output index of that block
  std::size_t offset = 0;  // first element in Model::signalBuffer()
  int width = 0;
  bool view = false;       // a slice of another signal's storage (StepHints::outputIsSlice)
};

// One column of the log (after "time").
struct LogColumn {
  std::string name;        // CSV column name
  std::string group;       // the log entry's group, "" if none
  std::string signal;      // the log entry's signal, as written
  int signal_index = -1;   // index into Model::signalList()
  std::size_t offset = 0;  // element in Model::signalBuffer()
};

class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  // ---- the plan ----
  const SimulationSpec& simulation() const { return sim_; }
  double baseStep() const { return sim_.step; }
  std::int64_t finalTick() const { return final_tick_; }   // N = t_final / h
  std::int64_t logTicks() const { return log_ticks_; }     // log every this many ticks
  std::uint64_t seed() const { return sim_.seed; }

  const std::vector<ModelBlock>& blocks() const { return blocks_; }
  ModelBlock& block(int i) { return blocks_.at(i); }
  int findBlock(const std::string& path) const;      // -1 when absent
  const std::vector<int>& order() const { return order_; }  // block indices, sorted for output()
  const std::vector<int>& rootInports() const { return root_inports_; }    // block indices
  const std::vector<int>& rootOutports() const { return root_outports_; }  // block indices

  // Signals by name: "path.port" of any output or input of an executing block, and of the ports of
  // superblocks and of Inport/Outport aliases ("ac.gamma", "ac/gamma.u"), all resolved to the
  // producing output. -1 when absent.
  int findSignal(const std::string& name) const;
  const std::vector<ModelSignal>& signalList() const { return signal_list_; }
  const ModelSignal& signal(int i) const { return signal_list_.at(i); }
  Eigen::Map<const Eigen::VectorXd> signalValue(int i) const {
    const ModelSignal& s = signal_list_.at(i);
    return Eigen::Map<const Eigen::VectorXd>(signals_.data() + s.offset, s.width);
  }

  // ---- storage (sizes fixed by compile(); never resized) ----
  std::vector<double>& signalBuffer() { return signals_; }
  const std::vector<double>& signalBuffer() const { return signals_; }
  std::vector<double>& continuousStates() { return x_; }
  const std::vector<double>& continuousStates() const { return x_; }
  std::vector<double>& stateDerivatives() { return dx_; }
  const std::vector<double>& stateDerivatives() const { return dx_; }
  std::vector<double>& discreteStates() { return xd_; }
  const std::vector<double>& discreteStates() const { return xd_; }

  const std::vector<LogColumn>& logColumns() const { return log_columns_; }
  // The signals some block may write at every major step come first in the signal buffer:
  // [0, everyStepSignals()); the rest are written by discrete blocks, at their hits only.
  std::size_t everyStepSignals() const { return every_step_signals_; }
  // Whether some discrete rate hit at the tick of the last major output pass.
  bool rateHit() const { return rate_hit_; }

  // ---- execution passes (used by simulate(); also by linearization and trimming) ----
  // Zero all storage, then Block::initialize() every block in order. A throwing block is reported
  // as Error(BlockFailure) located at the block.
  void initialize();
  // ctx.major: output() of every block that hits at ctx.tick, in order. Otherwise (a solver
  // stage): output() of the Continuous blocks, in order, with ctx.major == false. Views
  // (ModelBlock::view) are never called: their outputs are their input's storage.
  void outputs(const StepContext& ctx);
  // After outputs(ctx) at the same major step on the grid: output() again of the blocks flagged in
  // `blocks` (by index into blocks()) that are due, in order; for a caller that has written root
  // Inports since (Simulation::recomputeOutputs). Not for conditional superblocks or an accelerated plan.
  void outputsAgain(const StepContext& ctx, const std::vector<char>& blocks);
  // update() of the Discrete blocks that hit and of every Continuous block, in order, except the
  // blocks whose StepHints say update() does nothing.
  void updates(const StepContext& ctx);
  // derivatives() of the blocks with continuous states.
  void derivatives(const StepContext& ctx);
  // The block whose method threw out of the last pass (to attribute the exception); -1 if none.
  int currentBlock() const { return current_; }
  // The accelerated plan (accelerate(), engine.hpp), or null. When present, the major-step
  // outputs and the updates run its compiled functions, and so do simulate()'s solver stages.
  AcceleratedPlan* accelerated() const { return accelerated_.get(); }

  // ---- hybrid (docs/hybrid.md) ----
  // Copies X into the outputs that carry states (Block::carriesStates); the passes call it first.
  void copyStatePorts();
  // Whether some block reads an output that carries states (then stages copy X into it too).
  bool hasStatePorts() const { return state_ports_read_; }
  // Zero-crossing functions of the blocks whose crossings the run locates, in order, into
  // g[0..crossingCount()), from the present signals and states.
  int crossingCount() const { return ncross_; }
  void crossings(const StepContext& ctx, double* g);
  // The block of crossing function k.
  int crossingBlock(int k) const { return cross_block_[static_cast<std::size_t>(k)]; }
  // Whether the solver locates zero crossings (variable-step, simulation.zero_crossing).
  bool locatesCrossings() const { return locating_; }
  ModelEvents& events() { return events_; }
  // An event's source: a block index, or blocks().size() + k for conditional superblock k.
  std::size_t eventSources() const { return blocks_.size() + groups_.size(); }
  const std::string& eventSourcePath(int source) const {
    const auto i = static_cast<std::size_t>(source);
    return i < blocks_.size() ? blocks_[i].path : groups_[i - blocks_.size()].path;
  }
  bool hasConditionalSuperblocks() const { return !groups_.empty(); }
  // At solver stages: whether the blocks of conditional superblock g run (enabled; a triggered
  // one's never do).
  bool groupRunning(int g) const { return groups_[static_cast<std::size_t>(g)].running; }
  // Major step off the base-step grid: only Continuous blocks run (they see the last grid tick).
  void offGridOutputs(const StepContext& ctx);
  void offGridUpdates(const StepContext& ctx);

  // ---- algebraic loops solved by Newton (simulation.algebraic_loops "solve") ----
  // What compile() found worth telling (a solved loop, named); `superblock run` and `check` print it.
  const std::vector<std::string>& warnings() const { return warnings_; }
  int loopCount() const { return static_cast<int>(loops_.size()); }
  // What a solver stage calls for block f: its Block, or for a block of a solved loop the loop's
  // solver (for its first called block) or nothing (the others).
  Block* stageCallee(int f) const {
    return callee_.empty() ? blocks_[static_cast<std::size_t>(f)].block.get() : callee_[static_cast<std::size_t>(f)];
  }

 private:
  friend class Compiler;
  friend class Accelerator;

  SimulationSpec sim_;
  std::int64_t final_tick_ = 0;
  std::int64_t log_ticks_ = 1;
  std::vector<ModelBlock> blocks_;
  std::map<std::string, int> block_index_;
  std::vector<int> order_;
  // One entry of a pass: the block and when it is due, copied out of ModelBlock so that the step
  // loop walks one flat array. Discrete blocks share their (period, offset) rate: whether a rate
  // hits is worked out once per step (rate_due_), not once per block.
  struct PassEntry {
    Block* block = nullptr;
    int index = -1;  // into blocks_
    int rate = -1;   // -1: every major step (Continuous); -2: tick 0 only (Constant); else rates_
    int group = -1;  // the innermost conditional superblock it is in (groups_), -1: none
  };
  struct Rate {
    std::int64_t period = 1, offset = 0;
  };
  void markDueRates(std::int64_t tick);
  bool due(const PassEntry& e, std::int64_t tick) {
    const bool hit = e.rate == -1 || (e.rate == -2 ? tick == 0 : rate_due_[static_cast<std::size_t>(e.rate)] != 0);
    return hit && (e.group < 0 || groupActive(e.group));
  }
  // Conditional superblocks (enable, trigger): their state is decided once per major step, when
  // the first of their blocks is due (after the enable or trigger signal has been computed: the
  // compiler orders its producer before every block of the group).
  struct Group {
    std::string path;        // the SuperBlock
    int parent = -1;
    std::ptrdiff_t enable = -1, trigger = -1;  // signal offsets, -1: none
    int edges = 0;           // trigger: 1 rising, 2 falling, 3 either
    bool reset_states = false;
    struct Range {
      std::size_t offset = 0;
      int n = 0;
    };
    std::vector<Range> x, xd;       // its blocks' states (reset on enabling, dX zeroed on disabling)
    std::vector<double> x0, xd0;    // their values after initialize()
    struct Held {
      std::size_t signal = 0;
      std::vector<double> initial;
      bool reset = false;  // when_disabled "reset"
    };
    std::vector<Held> outs;  // its Outports
    // run state
    std::uint64_t stamp = ~std::uint64_t{0};
    bool known = false, enabled = false, active = false, running = false;
    double last_trigger = 0.0;
  };
  bool groupActive(int g);
  void initializeGroups();
  std::vector<Group> groups_;
  std::uint64_t write_clock_ = 0;  // the write stamps of the conditional Outports (ReadsWriteStamps)
  std::vector<int> cross_groups_;  // groups whose enable or trigger is located as a crossing
  std::uint64_t stamp_ = 0;
  std::vector<Rate> rates_;
  std::vector<char> rate_due_;  // per rate, at the tick of the pass that runs
  bool rate_hit_ = true;
  std::size_t every_step_signals_ = 0;
  std::vector<PassEntry> major_list_;   // order_ without views
  std::vector<PassEntry> minor_list_;   // Continuous blocks, in order, without views
  std::vector<PassEntry> update_list_;  // Discrete and Continuous blocks that need update(), in order
  std::vector<PassEntry> deriv_list_;   // blocks with continuous states, in order
  std::vector<int> root_inports_;
  std::vector<int> root_outports_;
  std::vector<ModelSignal> signal_list_;
  std::map<std::string, int> signal_index_;
  std::vector<double> signals_;
  std::vector<double> x_;
  std::vector<double> dx_;
  std::vector<double> xd_;
  std::vector<LogColumn> log_columns_;
  int current_ = -1;
  std::shared_ptr<AcceleratedPlan> accelerated_;
  struct StatePort {
    std::size_t x = 0, signal = 0;
    int n = 0;
  };
  std::vector<StatePort> state_ports_;
  bool state_ports_read_ = false;
  std::vector<PassEntry> cross_list_;  // blocks with located crossings, in order
  std::vector<int> cross_block_;       // per crossing function, its block
  int ncross_ = 0;
  bool locating_ = false;
  ModelEvents events_;
  std::vector<std::unique_ptr<Block>> loops_;  // a LoopSolver per solved loop
  std::vector<Block*> callee_;                // per block when there are loops: stageCallee()
  std::vector<std::string> warnings_;
};

}  // namespace superblock
