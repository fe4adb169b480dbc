// simulate(): the step loop. For n = 0..N at t = n*h: outputs in order, a finiteness check of
// every signal, the log row, then (before N) update() and the integration of X over [t, t+h].
// Every run-time failure ends the run with an Error in the result; rows computed so far are kept,
// and finish() and metrics() always run.
#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <string>

#include <sys/mman.h>

#include "accelerate/accelerate.hpp"
#include "simulate/simulate_internal.hpp"
#include "superblock/host/engine.hpp"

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
    return Error(ErrorCode::Numerical, blockAt(m, sig.block, t),
                 elem + "output '" + port + "' of block '" + b.path + "' (" + b.type + ") is " +
                     what + " at t=" + when + " s");
  }
  return Error(ErrorCode::Internal, blockAt(m, -1, t), "non-finite value outside every signal");
}

}  // namespace

RunResult simulate(Model& m) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult r;

  // ---- everything allocated before t = 0 ----
  const std::vector<LogColumn>& cols = m.logColumns();
  const std::size_t ncol = cols.size() + 1;
  r.columns.reserve(ncol);
  r.groups.reserve(ncol);
  r.columns.push_back("time");
  r.groups.push_back("");
  std::vector<std::size_t> offsets;
  offsets.reserve(cols.size());
  for (const LogColumn& c : cols) {
    r.columns.push_back(c.name);
    r.groups.push_back(c.group);
    offsets.push_back(c.offset);
  }
  const std::int64_t N = m.finalTick();
  const std::int64_t every = m.logTicks();
  const std::size_t rows = static_cast<std::size_t>(N / every + 1);
  allocateSamples(r.samples, rows * ncol);
  std::size_t logged = 0;
  std::int64_t until_log = 1;  // steps to the next log row

  const double h = m.baseStep();
  const std::vector<double>& sig = m.signalBuffer();
  const bool integrate = !m.continuousStates().empty();
  std::unique_ptr<Integrator> integrator = makeIntegrator(m);
  // An accelerated plan that steps itself: its stage calls no block, only its updates can throw.
  const AcceleratedPlan* fast = m.accelerated() && m.accelerated()->stepsItself() ? m.accelerated() : nullptr;

  double t_end = 0.0;
  std::int64_t n = 0;
  double t = 0.0;
  bool in_stage = false;
  try {
    m.initialize();
    for (n = 0;; ++n) {
      t = static_cast<double>(n) * h;
      in_stage = false;
      const StepContext ctx{t, true, n};
      m.outputs(ctx);
      if (std::optional<Error> bad = checkFinite(m, t)) {
        r.error = std::move(bad);
        break;
      }
      t_end = t;
      if (--until_log == 0) {  // n % every == 0, without a division per step
        until_log = every;
        double* row = r.samples.data() + logged * ncol;
        row[0] = t;
        for (std::size_t c = 0; c < offsets.size(); ++c) row[c + 1] = sig[offsets[c]];
        ++logged;
      }
      if (n == N) break;
      if (fast && fast->marked() == n) {  // the accelerated update pass and rk4 / euler step
        fast->advance(m.continuousStates(), t, h, n);
        continue;
      }
      m.updates(ctx);
      if (integrate) {
        in_stage = true;
        integrator->advance(t, h, n);
      }
    }
  } catch (const std::exception& e) {
    const double when = in_stage ? integrator->stageTime() : t;
    const int who = in_stage && integrator->stageBlock() >= 0 ? integrator->stageBlock()
                    : fast && fast->current() >= 0          ? fast->current()
                                                            : m.currentBlock();
    r.error = blockFailure(m, integrator->failed() ? -1 : who, when, e);
  } catch (...) {
    r.error = Error(ErrorCode::BlockFailure, blockAt(m, fast && fast->current() >= 0 ? fast->current() : m.currentBlock(), t),
                    "threw an exception that is not a std::exception");
  }
  r.samples.resize(logged * ncol);
  r.t_end = t_end;

  // ---- after the run: always ----
  const StepContext last{t_end, true, static_cast<std::int64_t>(std::llround(t_end / h))};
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
  for (const ModelBlock& b : m.blocks()) {
    try {
      nlohmann::json j = b.block->metrics();
      if (!j.is_null()) r.metrics[b.path] = std::move(j);
    } catch (const std::exception& e) {
      r.metrics[b.path] = {{"error", std::string("metrics() threw: ") + e.what()}};
    } catch (...) {
      r.metrics[b.path] = {{"error", "metrics() threw"}};
    }
  }
  r.complete = !r.error.has_value();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace superblock
