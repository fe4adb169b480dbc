// simulate(): the step loop. For n = 0..N at t = n*h: outputs in order, a finiteness check of
// every signal, the log row, then (before N) update() and the integration of X over [t, t+h].
// Every run-time failure ends the run with an Error in the result; rows computed so far are kept,
// and finish() and metrics() always run.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <sys/mman.h>

#include "accelerate/accelerate.hpp"
#include "simulate/simulate_internal.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/simulation.hpp"

namespace superblock {

namespace {

// The log is written once, row by row: for a large one, ask for transparent huge pages before
// it is first touched. On a VM a 4 kB page fault costs microseconds; a 1000 s log of five
// signals at 10 ms (4 MB) spent a tenth of its run in them.
void allocateSamples(std::vector<double>& samples, std::size_t n) {
  samples.clear();
  samples.reserve(n);
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(samples.data());
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = begin + n * sizeof(double);
  if (end > first + kHuge)  // advice only: failure or THP "never" changes nothing
    (void)madvise(reinterpret_cast<void*>(first), (end - first) & ~(kHuge - 1), MADV_HUGEPAGE);
#endif
  samples.assign(n, 0.0);
}

Location blockAt(const Model& m, int block, double t) {
  Location l;
  if (block >= 0) l = m.blocks()[block].where;
  l.time = t;
  return l;
}

// The Error a block's exception becomes.
Error blockFailure(const Model& m, int block, double t, const std::exception& e) {
  const Error* err = dynamic_cast<const Error*>(&e);
  std::string msg = err ? err->message() : std::string(e.what());
  if (block < 0) return Error(err ? err->code() : ErrorCode::Internal, blockAt(m, block, t), msg);
  if (err && err->code() == ErrorCode::Numerical)
    return Error(ErrorCode::Numerical, blockAt(m, block, t), msg);
  const ModelBlock& b = m.blocks()[block];
  if (!err) msg = "block type '" + b.type + "' threw: " + msg;
  return Error(ErrorCode::BlockFailure, blockAt(m, block, t), msg);
}

// The first non-finite signal element, as an Error naming its block and port; nullopt if none.
std::optional<Error> checkFinite(const Model& m, double t) {
  const std::vector<double>& s = m.signalBuffer();
  // Fast path, every major step: a sum with a NaN or an Inf among its terms is not finite, so
  // one vectorised sum (Eigen's redux; allFinite() is not vectorised) passes all-finite signals.
  // A sum that overflows is not finite either: the scan below then finds nothing and passes them.
  // Between hits of the discrete rates only the signals written at every step can have changed.
  // An accelerated plan sums what it writes as it goes: reloading the elements it has just stored
  // one by one as 16-byte vectors stalls (a load spanning two pending stores is not forwarded).
  const std::size_t n = m.rateHit() ? s.size() : m.everyStepSignals();
  const auto len = static_cast<Eigen::Index>(n);
  const double sum = m.accelerated() ? m.accelerated()->writtenSum()
                     : reinterpret_cast<std::uintptr_t>(s.data()) % 16 == 0
                         ? Eigen::Map<const Eigen::ArrayXd, Eigen::Aligned16>(s.data(), len).sum()
                         : Eigen::Map<const Eigen::ArrayXd>(s.data(), len).sum();
  if (std::isfinite(sum)) return std::nullopt;
  std::size_t bad = 0;
  for (; bad < s.size(); ++bad)
    if (!std::isfinite(s[bad])) break;
  if (bad == s.size()) return std::nullopt;
  for (const ModelSignal& sig : m.signalList()) {
    if (sig.view) continue;  // name the block that computed it
    if (bad < sig.offset || bad >= sig.offset + static_cast<std::size_t>(sig.width)) continue;
    const ModelBlock& b = m.blocks()[sig.block];
    const std::string port = b.block->outputs()[sig.port].name;
    const char* what = std::isnan(s[bad]) ? "NaN" : "Inf";
    std::string elem = sig.width > 1 ? "element " + std::to_string(bad - sig.offset) + " of " : "";
    char when[48];
    std::snprintf(when, sizeof when, "%.12g", t);
    // A fixed-step solver diverges when its step is too large for the fastest dynamics.
    const std::string& solver = m.simulation().solver;
    std::string hint;
    if ((solver == "rk4" || solver == "euler") && !m.continuousStates().empty()) {
      char step[48];
      std::snprintf(step, sizeof step, "%.12g", m.baseStep());
      hint = std::string("; the fixed-step solver ") + solver + " at step " + step +
             " s may be unstable: the step may be too large for the dynamics (a fast or stiff mode); try a "
             "smaller step or a variable-step solver (\"solver\": \"dopri5\", or \"cvode_bdf\" for stiff "
             "models; --solver on the command line)";
    }
    return Error(ErrorCode::Numerical, blockAt(m, sig.block, t),
                 elem + "output '" + port + "' of block '" + b.path + "' (" + b.type + ") is " +
                     what + " at t=" + when + " s" + hint);
  }
  return Error(ErrorCode::Internal, blockAt(m, -1, t), "non-finite value outside every signal");
}

}  // namespace

// The blocks whose outputs at an instant depend on the root Inports' values at that instant: the
// Inports, and every block with a feedthrough input from one of these (sinks: any input). Empty
// when recomputing only them would not be the same as a whole output pass: conditional superblocks
// (an enable may follow an input), Newton-solved loops, no root Inports.
static std::vector<char> reachedByRootInports(const Model& m) {
  if (m.rootInports().empty() || m.hasConditionalSuperblocks() || m.loopCount() > 0) return {};
  const std::vector<ModelBlock>& blocks = m.blocks();
  std::vector<char> reached(blocks.size(), 0);
  for (int b : m.rootInports()) reached[static_cast<std::size_t>(b)] = 1;
  for (int f : m.order()) {  // producers before their feedthrough consumers
    const ModelBlock& b = blocks[static_cast<std::size_t>(f)];
    const int nout = static_cast<int>(b.block->outputs().size());
    for (std::size_t i = 0; i < b.inputs.size() && !reached[static_cast<std::size_t>(f)]; ++i) {
      if (!reached[static_cast<std::size_t>(m.signal(b.inputs[i]).block)]) continue;
      bool feeds = nout == 0;
      for (int j = 0; j < nout && !feeds; ++j) feeds = b.block->feedthrough(static_cast<int>(i), j);
      if (feeds) reached[static_cast<std::size_t>(f)] = 1;
    }
  }
  return reached;
}

struct Simulation::State {
  Model& m;
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  RunResult r;

  // ---- everything allocated before t = 0 ----
  const std::vector<LogColumn>& cols;
  const std::size_t ncol;
  std::vector<std::size_t> offsets;
  const std::int64_t N;
  const std::int64_t every;
  const SimulationSpec& spec;
  std::size_t logged = 0;
  std::int64_t until_log = 1;  // grid steps to the next log row
  std::vector<double> before_row;
  std::vector<std::uint64_t> block_events;

  const double h;
  const std::vector<double>& sig;
  std::unique_ptr<Integrator> integrator;
  bool variable = false;
  bool integrate = false;
  // An accelerated plan that steps itself: its stage calls no block, only its updates can throw.
  const AcceleratedPlan* fast = nullptr;
  ModelEvents& events;
  // Zeno: events closer than min_event_spacing, counted while they keep coming.
  std::uint64_t max_events = 0;
  std::uint64_t close_events = 0;
  double last_event_t = -1.0;

  // Time events (Block::nextTimeEvent): asked of the Continuous blocks that declare them, with a
  // variable-step solver only (fixed-step runs are as before: their grid is their major steps).
  std::vector<int> timed;
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  std::vector<double> timed_at;  // each one's next event, as last asked
  double t_event = kNever;       // the earliest of them
  int asking = -1;               // the block being asked (to blame a throw)

  double t_end = 0.0;
  std::int64_t n = 0;  // the last grid point reached
  double t = 0.0;
  bool on_grid = true;
  bool crossed = false;  // the step into t ended at a located crossing
  bool in_stage = false;
  std::uint64_t fast_steps = 0;  // steps the accelerated plan took itself
  bool restart = true;
  bool happened = false;  // an event at the open major step (its output pass to its update pass)
  bool started = false;
  bool computed = false;  // the open major step's output pass has run
  bool ended = false;     // error, stop, or the final tick's output pass done
  std::vector<char> inputs_reach;  // reachedByRootInports: what recomputeOutputs() runs again

  State(Model& model, const SimulationOptions& options)
      : m(model), cols(model.logColumns()), ncol(cols.size() + 1), N(model.finalTick()), every(model.logTicks()),
        spec(model.simulation()), h(model.baseStep()), sig(model.signalBuffer()), events(model.events()) {
    r.columns.reserve(ncol);
    r.groups.reserve(ncol);
    r.columns.push_back("time");
    r.groups.push_back("");
    offsets.reserve(cols.size());
    for (const LogColumn& c : cols) {
      r.columns.push_back(c.name);
      r.groups.push_back(c.group);
      offsets.push_back(c.offset);
    }
    // With log_events, a row before and one after each of the first kMaxRecordedEvents events.
    const std::size_t event_rows = spec.log_events ? 2 * kMaxRecordedEvents : 0;
    const std::size_t rows = static_cast<std::size_t>(N / every + 1);
    if (options.keep_log) allocateSamples(r.samples, (rows + event_rows) * ncol);
    before_row.resize(spec.log_events ? ncol : 0);
    r.events.reserve(kMaxRecordedEvents);
    block_events.assign(m.eventSources(), 0);

    integrator = makeIntegrator(m);
    variable = integrator->variableStep();
    integrate = !m.continuousStates().empty() || (variable && m.crossingCount() > 0);
    fast = m.accelerated() && m.accelerated()->stepsItself() ? m.accelerated() : nullptr;
    max_events = spec.max_consecutive_events;
    if (variable)
      for (int f : m.order()) {
        const ModelBlock& b = m.blocks()[f];
        if (b.block->timeEvents() && b.sample_time.isContinuous() && !b.view) timed.push_back(f);
      }
    timed_at.assign(timed.size(), kNever);
    inputs_reach = reachedByRootInports(m);
  }

  void writeRow(double at, const double* values) {
    if (logged * ncol >= r.samples.size()) return;
    double* row = r.samples.data() + logged * ncol;
    row[0] = at;
    for (std::size_t c = 0; c < offsets.size(); ++c) row[c + 1] = values ? values[c + 1] : sig[offsets[c]];
    ++logged;
  }
  void record(double at, int block, EventKind kind) {
    ++r.event_count;
    if (block >= 0) ++block_events[static_cast<std::size_t>(block)];
    if (r.events.size() < kMaxRecordedEvents) r.events.push_back({at, block, kind});
  }
  // The events the blocks reported in the pass just run; true when there were some.
  bool drain(double at) {
    for (std::size_t k = 0; k < events.count; ++k) record(at, events.pending[k].block, events.pending[k].kind);
    const bool any = events.count > 0;
    events.count = 0;
    return any;
  }

  // Runs `pass`; a block's exception ends the run with its Error.
  template <class Pass>
  void guarded(Pass&& pass) {
    try {
      pass();
    } catch (const std::exception& e) {
      const double when = in_stage ? integrator->stageTime() : t;
      const int who = asking >= 0                                 ? asking
                      : in_stage && integrator->stageBlock() >= 0 ? integrator->stageBlock()
                      : fast && fast->current() >= 0              ? fast->current()
                                                                  : m.currentBlock();
      r.error = blockFailure(m, integrator->failed() ? -1 : who, when, e);
      ended = true;
    } catch (...) {
      r.error = Error(ErrorCode::BlockFailure, blockAt(m, fast && fast->current() >= 0 ? fast->current() : m.currentBlock(), t),
                      "threw an exception that is not a std::exception");
      ended = true;
    }
  }

  void start() {
    started = true;
    guarded([&] {
      m.initialize();
      events.clear();
      restart = true;
    });
  }

  // The output half of the major step at (t, n): outputs, finiteness, events, the log row.
  void outputPass() {
    computed = true;
    in_stage = false;
    const StepContext ctx{t, true, n};
    if (spec.log_events) {  // what the row before an event shows: X here, modes as held
      m.outputs(StepContext{t, false, n});
      before_row[0] = t;
      for (std::size_t c = 0; c < offsets.size(); ++c) before_row[c + 1] = sig[offsets[c]];
    }
    if (on_grid) m.outputs(ctx);
    else m.offGridOutputs(ctx);
    if (std::optional<Error> bad = checkFinite(m, t)) {
      r.error = std::move(bad);
      ended = true;
      return;
    }
    t_end = t;
    happened = crossed;
    if (crossed) {
      const std::vector<char>& fn = integrator->crossedFunctions();
      int last = -1;
      for (std::size_t k = 0; k < fn.size(); ++k) {
        if (!fn[k] || m.crossingBlock(static_cast<int>(k)) == last) continue;
        last = m.crossingBlock(static_cast<int>(k));
        record(t, last, EventKind::ZeroCrossing);
      }
    }
    if (t == t_event) {
      for (std::size_t k = 0; k < timed.size(); ++k)
        if (timed_at[k] == t) record(t, timed[k], EventKind::TimeEvent);
      happened = true;
    }
    happened = drain(t) || happened;
    const bool event_rows = happened && spec.log_events && r.events.size() < kMaxRecordedEvents;
    if (event_rows) writeRow(t, before_row.data());
    if (on_grid && --until_log == 0) {  // n % every == 0, without a division per step
      until_log = every;
      writeRow(t, nullptr);
    } else if (event_rows) {
      writeRow(t, nullptr);
    }
    if (events.stop_block >= 0) {
      r.stopped = true;
      ended = true;
      return;
    }
    if (on_grid && n == N) ended = true;
  }

  // The update half of the major step at (t, n) and the integration to the next major step.
  void advancePass() {
    computed = false;
    const StepContext ctx{t, true, n};
    if (fast && on_grid && fast->marked() == n) {  // the accelerated update pass and rk4 / euler step
      fast->advance(m.continuousStates(), t, h, n);
      ++fast_steps;
      ++n;
      t = static_cast<double>(n) * h;
      return;
    }
    if (on_grid) m.updates(ctx);
    else m.offGridUpdates(ctx);
    happened = drain(t) || happened;
    if (happened) {
      // Zeno: too many events without time moving on.
      const double spacing = spec.min_event_spacing > 0.0
                                 ? spec.min_event_spacing
                                 : 10.0 * 128.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t));
      close_events = last_event_t >= 0.0 && t - last_event_t <= spacing ? close_events + 1 : 0;
      last_event_t = t;
      if (close_events >= max_events) {
        const int who = r.events.empty() ? -1 : r.events.back().block;
        char when[48], apart[32];
        std::snprintf(when, sizeof when, "%.12g", t);
        std::snprintf(apart, sizeof apart, "%.3g", spacing);
        r.error = Error(ErrorCode::Numerical, blockAt(m, who < static_cast<int>(m.blocks().size()) ? who : -1, t),
                        std::to_string(close_events + 1) + " consecutive events within " + apart +
                            " s of each other at t=" + when + " s" +
                            (who >= 0 ? " (the last at '" + m.eventSourcePath(who) + "')" : std::string()) +
                            ": the model chatters or is Zeno (simulation.max_consecutive_events, min_event_spacing)");
        ended = true;
        return;
      }
    }
    restart = restart || happened || events.reset || (on_grid && m.rateHit());
    events.reset = false;
    const double t_next = static_cast<double>(n + 1) * h;
    double t_stop = t_next;
    if (!timed.empty()) {
      t_event = kNever;
      for (std::size_t k = 0; k < timed.size(); ++k) {
        const ModelBlock& b = m.blocks()[timed[k]];
        double at = kNever;
        if (b.group < 0 || m.groupRunning(b.group)) {
          asking = timed[k];
          at = b.block->nextTimeEvent(ctx);
          asking = -1;
        }
        timed_at[k] = at > t ? at : kNever;
        t_event = std::min(t_event, timed_at[k]);
      }
      t_stop = std::min(t_event, t_next);
    }
    double reached = t_stop;
    // A step of a few ulps (an event next to a grid point, rounded apart) only moves time on:
    // CVODE cannot start one, and X cannot change in it.
    const bool tiny = !timed.empty() && t_stop - t <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t));
    if (integrate && !tiny) {
      in_stage = true;
      if (restart) integrator->restart(t);
      restart = false;
      reached = integrator->step(t, t_stop, n);
      crossed = integrator->crossed();
    } else if (tiny) {
      crossed = false;
    }
    if (reached >= t_next) {
      ++n;
      t = static_cast<double>(n) * h;
      on_grid = true;
    } else {
      t = reached;
      on_grid = false;
    }
  }

  bool advanceTo(std::int64_t tick) {
    while (!ended && !(on_grid && n >= tick)) {
      if (!computed) guarded([&] { outputPass(); });
      if (ended) break;
      guarded([&] { advancePass(); });
    }
    return !ended;
  }

  RunResult finish() {
    if (started && !ended && !computed) guarded([&] { outputPass(); });
    r.samples.resize(logged * ncol);
    r.t_end = t_end;
    r.solver = integrator->stats();
    if (fast_steps > 0) r.solver["steps"] = r.solver.value("steps", std::uint64_t{0}) + fast_steps;
    if (events.stop_block >= 0) r.stop_block = m.blocks()[events.stop_block].path;

    // ---- after the run: always ----
    const StepContext last{t_end, true, n};
    for (int i : m.order()) {
      const ModelBlock& b = m.blocks()[i];
      try {
        b.block->finish(last);
      } catch (const std::exception& e) {
        if (!r.error) r.error = blockFailure(m, i, t_end, e);
      } catch (...) {
        if (!r.error)
          r.error = Error(ErrorCode::BlockFailure, blockAt(m, i, t_end), "finish() threw");
      }
    }
    for (std::size_t i = 0; i < m.blocks().size(); ++i) {
      const ModelBlock& b = m.blocks()[i];
      try {
        nlohmann::json j = b.block->metrics();
        if (block_events[i] > 0) {
          if (j.is_null()) j = nlohmann::json::object();
          j["events"] = block_events[i];
        }
        if (!j.is_null()) r.metrics[b.path] = std::move(j);
      } catch (const std::exception& e) {
        r.metrics[b.path] = {{"error", std::string("metrics() threw: ") + e.what()}};
      } catch (...) {
        r.metrics[b.path] = {{"error", "metrics() threw"}};
      }
    }
    for (std::size_t g = m.blocks().size(); g < block_events.size(); ++g)
      if (block_events[g] > 0) r.metrics[m.eventSourcePath(static_cast<int>(g))]["events"] = block_events[g];
    r.complete = !r.error.has_value();
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return std::move(r);
  }
};

Simulation::Simulation(Model& model, SimulationOptions options) : s_(std::make_unique<State>(model, options)) {}
Simulation::~Simulation() = default;

bool Simulation::start() {
  s_->start();
  return !s_->ended;
}

bool Simulation::advanceTo(std::int64_t tick) {
  if (!s_->started) return false;
  return s_->advanceTo(tick);
}

bool Simulation::outputs() {
  if (!s_->started || s_->ended) return !s_->ended && s_->started;
  if (!s_->computed) s_->guarded([&] { s_->outputPass(); });
  return !s_->ended;
}

bool Simulation::recomputeOutputs() {
  State& s = *s_;
  if (!s.started || s.r.error || s.r.stopped) return false;
  if (!s.computed) return outputs();
  s.guarded([&] {
    s.in_stage = false;
    const StepContext ctx{s.t, true, s.n};
    // Only the root Inports have changed since the output pass: what they reach again.
    if (s.on_grid && !s.inputs_reach.empty() && !s.m.accelerated()) s.m.outputsAgain(ctx, s.inputs_reach);
    else if (s.on_grid) s.m.outputs(ctx);
    else s.m.offGridOutputs(ctx);
    if (std::optional<Error> bad = checkFinite(s.m, s.t)) {
      s.r.error = std::move(bad);
      s.ended = true;
    }
  });
  return !s.r.error;
}

RunResult Simulation::finish() { return s_->finish(); }
double Simulation::time() const { return s_->t; }
std::int64_t Simulation::tick() const { return s_->n; }
bool Simulation::running() const { return s_->started && !s_->ended; }
const Error* Simulation::error() const { return s_->r.error ? &*s_->r.error : nullptr; }

RunResult simulate(Model& m) {
  Simulation s(m);
  s.start();
  s.advanceTo(m.finalTick());
  return s.finish();
}

}  // namespace superblock
