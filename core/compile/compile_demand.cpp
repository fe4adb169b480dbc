// On-demand major steps: a Continuous block whose output() is a function of its inputs and the
// time (StepHints::outputOnDemand) runs at the major steps at which something reads it. Its
// demand is worked out backwards from its readers: a block that runs every major step (states,
// update(), no hint, Constant), a root outport or a block without readers wants it always; a
// discrete block wants it at its rate; a log wants it at the log ticks; another on-demand block
// or a view passes its own demand on. A block whose readers all run at one rate gets that rate
// in the major pass (the rate's first tick included, so its value is fresh whenever it is read);
// any other mix keeps it at every step.
#include <functional>
#include <optional>

#include "compile/compile_internal.hpp"
#include "simulate/simulate_internal.hpp"
#include "superblock/sdk/step_hints.hpp"

namespace superblock {

namespace {

// A demand: every major step, or the ticks of one rate.
struct Demand {
  bool always = false;
  std::int64_t period = 0, offset = 0;
};

std::optional<Demand> merge(const std::optional<Demand>& a, const Demand& b) {
  if (!a) return b;
  if (a->always || b.always || a->period != b.period || a->offset != b.offset) return Demand{true};
  return a;
}

}  // namespace

void Compiler::scheduleOnDemand() {
  if (!stepHints()) return;
  Model& m = *model_;
  const int count = static_cast<int>(m.blocks_.size());
  std::vector<char> eligible(count, 0);
  for (int f = 0; f < count; ++f) {
    const ModelBlock& b = m.blocks_[f];
    const auto* hints = dynamic_cast<const StepHints*>(b.block.get());
    eligible[f] = hints && hints->outputOnDemand() && !hints->needsUpdate() && b.nx == 0 && b.nxd == 0 &&
                  !b.view && b.sample_time.isContinuous();
  }
  // Readers of each block's outputs, and the blocks whose signals are logged.
  std::vector<std::vector<int>> readers(count);
  for (int f = 0; f < count; ++f)
    for (int sig : m.blocks_[f].inputs) readers[m.signal_list_[sig].block].push_back(f);
  std::vector<char> logged(count, 0), root_out(count, 0);
  for (const LogColumn& c : m.log_columns_) logged[m.signal_list_[c.signal_index].block] = 1;
  for (int f : m.root_outports_) root_out[f] = 1;  // read by linearisation at any step
  const Demand log_rate{false, m.log_ticks_, 0};

  std::vector<std::optional<Demand>> memo(count);
  std::vector<char> busy(count, 0);
  std::function<Demand(int)> demand = [&](int f) -> Demand {
    if (memo[f]) return *memo[f];
    const ModelBlock& b = m.blocks_[f];
    if (busy[f]) return Demand{true};  // not expected (sorted diagram); be conservative
    busy[f] = 1;
    std::optional<Demand> d;
    if (logged[f]) d = merge(d, log_rate);
    for (int r : readers[f]) {
      const ModelBlock& rb = m.blocks_[r];
      if (root_out[r]) d = merge(d, Demand{true});
      else if (eligible[r] || rb.view) d = merge(d, demand(r));
      else if (rb.sample_time.isDiscrete()) d = merge(d, Demand{false, rb.period_ticks, rb.offset_ticks});
      else d = merge(d, Demand{true});
    }
    // A view or an on-demand block nobody reads keeps running every step (as if always read).
    if (!d || (!eligible[f] && !b.view)) d = Demand{true};
    busy[f] = 0;
    memo[f] = d;
    return *d;
  };

  for (Model::PassEntry& e : m.major_list_) {
    if (!eligible[e.index]) continue;
    const Demand d = demand(e.index);
    if (d.always) continue;
    e.rate = rateIndex(d.period, d.offset);
    m.blocks_[e.index].on_demand = true;
  }
  m.rate_due_.assign(m.rates_.size(), 0);
}

}  // namespace superblock
