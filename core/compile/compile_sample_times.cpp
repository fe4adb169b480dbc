// Sample-time resolution. A block's own sample_time wins; else the nearest enclosing SuperBlock's
// sample_time applies to its Discrete, Inherited and Source blocks; else the type's rule decides:
// Discrete -> the base step, Source and Continuous -> continuous, Constant -> constant, Inherited
// -> from its inputs (all constant -> constant; one discrete rate besides constants -> that rate;
// anything else -> continuous; no inputs -> constant). A block that implements ChoosesSampleTime
// (sdk/instance_rate.hpp) decides from the written one (own or enclosing) instead. Discrete periods and offsets must be integer
// multiples of the base step (the grid of load/simulation.hpp).
#include <cmath>

#include "compile/compile_internal.hpp"
#include "load/simulation.hpp"
#include "superblock/host/limits.hpp"
#include "superblock/sdk/instance_rate.hpp"

namespace superblock {

namespace {

using Kind = SampleTime::Kind;

// Least upper bound on unknown (Inherited) < constant < one discrete rate < continuous.
SampleTime join(const SampleTime& a, const SampleTime& b) {
  if (a.kind == Kind::Inherited || a.kind == Kind::Constant) return b.kind == Kind::Inherited ? a : b;
  if (b.kind == Kind::Inherited || b.kind == Kind::Constant) return a;
  if (a.kind == Kind::Continuous || b.kind == Kind::Continuous) return SampleTime::continuous();
  return a == b ? a : SampleTime::continuous();
}

const char* ruleWord(SampleTimeRule r) {
  switch (r) {
    case SampleTimeRule::Continuous: return "continuous";
    case SampleTimeRule::Discrete: return "discrete";
    case SampleTimeRule::Constant: return "constant";
    default: return "inherited";
  }
}

// Where a block's sample_time was written (the block itself when the loader gave no location).
Location written(const BlockNode& b, const Location& block_where, const std::string& path) {
  const Location& w = b.sample_time_where;
  Location l = at(w.file.empty() && w.pointer.empty() ? block_where : w, path);
  if (l.file.empty()) l.file = block_where.file;
  return l;
}

}  // namespace

void Compiler::resolveSampleTimes() {
  const double h = model_->sim_.step;
  const std::size_t count = exec_.size();
  rate_.assign(count, SampleTime::inherited());
  period_ticks_.assign(count, 0);
  offset_ticks_.assign(count, 0);
  std::vector<int> pending;  // Inherited blocks resolved from their inputs

  for (std::size_t f = 0; f < count; ++f) {
    const Node& n = nodes_[exec_[f]];
    const SampleTimeRule rule = n.info->sample_time;
    const BlockNode& b = *n.src;

    // Where the applicable sample time was written, and by whom.
    std::optional<SampleTime> st;
    Location st_where;
    std::string from;  // "" when the block's own
    if (b.sample_time && b.sample_time->kind != Kind::Inherited) {
      st = b.sample_time;
      st_where = written(b, n.where, n.path);
    } else if (rule == SampleTimeRule::Discrete || rule == SampleTimeRule::Inherited ||
               rule == SampleTimeRule::Source) {
      for (int lv = n.level; levels_[lv].owner >= 0; lv = nodes_[levels_[lv].owner].level) {
        const Node& sb = nodes_[levels_[lv].owner];
        const auto& sst = sb.src->sample_time;
        if (sst && sst->kind != Kind::Inherited) {
          st = sst;
          st_where = written(*sb.src, sb.where, n.path);
          from = sb.path;
          break;
        }
      }
    }

    if (const auto* c = dynamic_cast<const ChoosesSampleTime*>(n.block.get())) {
      if (std::optional<SampleTime> own = c->chooseSampleTime(st, h); own && !(st && *own == *st)) {
        st = own;
        st_where = n.where;
        from.clear();
      }
    }

    const std::string who = "block '" + n.path + "'" +
                            (from.empty() ? "" : " (from its superblock '" + from + "')");
    SampleTime r;
    if (st) {
      const bool bad = (st->kind == Kind::Discrete && rule == SampleTimeRule::Continuous) ||
                       (st->kind == Kind::Continuous && rule == SampleTimeRule::Discrete) ||
                       (st->kind == Kind::Constant && (rule == SampleTimeRule::Discrete ||
                                                       rule == SampleTimeRule::Continuous));
      if (bad)
        throw Error(ErrorCode::SampleTime, st_where,
                    "sample time " + st->toString() + " of " + who + " does not fit its type '" +
                        b.type + "', which is " + ruleWord(rule) +
                        (rule == SampleTimeRule::Continuous ? " (remove the sample_time)" : ""));
      r = *st;
    } else {
      switch (rule) {
        case SampleTimeRule::Discrete: r = SampleTime::discrete(h); break;
        case SampleTimeRule::Source:
        case SampleTimeRule::Continuous: r = SampleTime::continuous(); break;
        case SampleTimeRule::Constant: r = SampleTime::constant(); break;
        case SampleTimeRule::Inherited: pending.push_back(static_cast<int>(f)); break;
      }
    }

    if (r.kind == Kind::Discrete) {
      auto ticks = [&](double v, const char* what, bool period) -> std::int64_t {
        const std::string name = std::string("sample time ") + what + num(v) + " of " + who;
        if (!std::isfinite(v) || (period ? v <= 0.0 : v < 0.0))
          throw Error(ErrorCode::SampleTime, st ? st_where : n.where,
                      name + (period ? " must be positive" : " must be >= 0"));
        const std::optional<double> k = detail::stepsOf(v, h);
        if (!k || (period && *k < 1.0))
          throw Error(ErrorCode::SampleTime, st ? st_where : n.where, detail::notOnStepGrid(name, h, false));
        if (*k > static_cast<double>(limits::kMaxPeriodTicks))
          throw Error(ErrorCode::SampleTime, st ? st_where : n.where,
                      name + " is " + num(*k) + " base steps of " + num(h) + " s, above the limit of " +
                          std::to_string(limits::kMaxPeriodTicks) + " base steps");
        return static_cast<std::int64_t>(*k);
      };
      period_ticks_[f] = ticks(r.period, "", true);
      offset_ticks_[f] = ticks(r.offset, "offset ", false);
    }
    rate_[f] = r;
  }

  // Inherited blocks: fixpoint of the join over the inputs' rates.
  for (bool changed = true; changed;) {
    changed = false;
    for (int f : pending) {
      const Node& n = nodes_[exec_[f]];
      if (n.numIn() == 0) {
        if (rate_[f].kind != Kind::Constant) changed = true;
        rate_[f] = SampleTime::constant();
        continue;
      }
      SampleTime r = SampleTime::inherited();
      for (int p = 0; p < n.numIn(); ++p) {
        const int src = nodes_[out_slots_[in_slots_[n.in_base + p].source].node].flat;
        r = join(r, rate_[src]);
      }
      // An Outport of a conditional superblock changes when the superblock runs, though fed by a
      // constant: its readers run at every major step.
      if (r.kind == Kind::Constant && n.src && n.src->type == "Outport" && conditionalOwner(n.level) >= 0)
        r = SampleTime::continuous();
      if (!(r == rate_[f])) {
        rate_[f] = r;
        changed = true;
      }
    }
  }
  for (int f : pending) {
    if (rate_[f].kind == Kind::Inherited) rate_[f] = SampleTime::constant();  // a ring of unknowns
    if (rate_[f].kind == Kind::Discrete) {
      period_ticks_[f] = static_cast<std::int64_t>(std::round(rate_[f].period / h));
      offset_ticks_[f] = static_cast<std::int64_t>(std::round(rate_[f].offset / h));
    }
  }

  // Continuous states need a continuous block.
  for (std::size_t f = 0; f < count; ++f) {
    const Node& n = nodes_[exec_[f]];
    n.block->bindRate(rate_[f]);
    const int nx = n.block->continuousStates();
    if (nx > 0 && rate_[f].kind != Kind::Continuous)
      throw Error(ErrorCode::SampleTime, n.where,
                  "block '" + n.path + "' has " + std::to_string(nx) +
                      " continuous states but its sample time is " + rate_[f].toString() +
                      "; it must be continuous");
  }
}

}  // namespace superblock
