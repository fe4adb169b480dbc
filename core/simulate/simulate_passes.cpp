// The execution passes of a compiled Model: what one major step or one solver stage calls.
// These walk precomputed index lists only: no lookups, no allocation.
#include <algorithm>

#include "accelerate/accelerate.hpp"
#include "simulate/simulate_internal.hpp"
#include "simulate/simulate_loops.hpp"
#include "superblock/host/model.hpp"

namespace superblock {

int Model::findBlock(const std::string& path) const {
  auto it = block_index_.find(path);
  return it == block_index_.end() ? -1 : it->second;
}

int Model::findSignal(const std::string& name) const {
  auto it = signal_index_.find(name);
  return it == signal_index_.end() ? -1 : it->second;
}

void Model::initialize() {
  std::fill(signals_.begin(), signals_.end(), 0.0);
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(dx_.begin(), dx_.end(), 0.0);
  std::fill(xd_.begin(), xd_.end(), 0.0);
  current_ = -1;
  write_clock_ = 0;
  if (accelerated_) accelerated_->clearCurrent();
  for (auto& loop : loops_) static_cast<LoopSolver&>(*loop).reset();  // every run from the same guess
  for (int i : order_) {
    ModelBlock& b = blocks_[i];
    current_ = i;
    InitContext ctx{b.path, b.sample_time, sim_.step, sim_.t_final, b.seed};
    try {
      b.block->initialize(ctx);
    } catch (const Error& e) {
      const Location& l = e.where();
      if (l.file.empty() && l.pointer.empty() && l.block_path.empty())
        throw Error(e.code(), b.where, "initialize: " + e.message());
      throw;
    } catch (const std::exception& e) {
      throw Error(ErrorCode::BlockFailure, b.where, std::string("initialize: ") + e.what());
    }
  }
  initializeGroups();
}

void Model::markDueRates(std::int64_t tick) {
  rate_hit_ = tick == 0;
  for (std::size_t r = 0; r < rates_.size(); ++r) {
    rate_due_[r] = tick >= rates_[r].offset && (tick - rates_[r].offset) % rates_[r].period == 0;
    rate_hit_ = rate_hit_ || rate_due_[r];
  }
}


void Model::copyStatePorts() {
  for (const StatePort& p : state_ports_)
    for (int k = 0; k < p.n; ++k) signals_[p.signal + static_cast<std::size_t>(k)] = x_[p.x + static_cast<std::size_t>(k)];
}

void Model::crossings(const StepContext& ctx, double* g) {
  int at = 0;
  walkPass(cross_list_, current_, [](const PassEntry&) { return true; }, [&](const PassEntry& e) {
    e.block->crossings(ctx, g + at);
    at += blocks_[static_cast<std::size_t>(e.index)].crossings;
  });
  // The enable and trigger signals that continuous blocks produce: their edges are crossings.
  for (const int k : cross_groups_) {
    const Group& gr = groups_[static_cast<std::size_t>(k)];
    g[at++] = signals_[static_cast<std::size_t>(gr.trigger >= 0 ? gr.trigger : gr.enable)];
  }
}

bool Model::groupActive(int index) {
  Group& g = groups_[static_cast<std::size_t>(index)];
  if (g.stamp == stamp_) return g.active;
  g.stamp = stamp_;
  const bool parent = g.parent < 0 || groupActive(g.parent);
  const int source = static_cast<int>(blocks_.size()) + index;
  bool enabled = parent;
  if (g.enable >= 0) {
    enabled = parent && signals_[static_cast<std::size_t>(g.enable)] > 0.0;
    if (g.known && enabled != g.enabled) {
      events_.blockEvent(source, enabled ? EventKind::Enable : EventKind::Disable);
      if (enabled && g.reset_states) {
        std::size_t k = 0;
        for (const Group::Range& r : g.x)
          for (int i = 0; i < r.n; ++i) x_[r.offset + static_cast<std::size_t>(i)] = g.x0[k++];
        k = 0;
        for (const Group::Range& r : g.xd)
          for (int i = 0; i < r.n; ++i) xd_[r.offset + static_cast<std::size_t>(i)] = g.xd0[k++];
        events_.reset = true;
      }
      if (!enabled) {
        for (const Group::Range& r : g.x)
          for (int i = 0; i < r.n; ++i) dx_[r.offset + static_cast<std::size_t>(i)] = 0.0;
        for (const Group::Held& h : g.outs)
          if (h.reset) std::copy(h.initial.begin(), h.initial.end(), signals_.begin() + static_cast<std::ptrdiff_t>(h.signal));
        events_.reset = true;  // the derivatives of its states are zero from here
      }
    }
    g.enabled = enabled;
  }
  bool fire = true;
  if (g.trigger >= 0) {
    const double v = signals_[static_cast<std::size_t>(g.trigger)];
    const bool rising = g.last_trigger <= 0.0 && v > 0.0, falling = g.last_trigger > 0.0 && v <= 0.0;
    fire = g.known && (((g.edges & 1) && rising) || ((g.edges & 2) && falling)) && enabled;
    g.last_trigger = v;
    if (fire) events_.blockEvent(source, EventKind::Trigger);
  }
  g.known = true;
  g.running = enabled && g.trigger < 0;
  g.active = enabled && fire;
  return g.active;
}

void Model::initializeGroups() {
  for (Group& g : groups_) {
    g.stamp = ~std::uint64_t{0};
    g.known = false;
    g.enabled = g.active = false;
    g.running = g.enable < 0 && g.trigger < 0;
    g.last_trigger = 0.0;
    g.x0.clear();
    g.xd0.clear();
    for (const Group::Range& r : g.x) g.x0.insert(g.x0.end(), x_.begin() + static_cast<std::ptrdiff_t>(r.offset), x_.begin() + static_cast<std::ptrdiff_t>(r.offset) + r.n);
    for (const Group::Range& r : g.xd) g.xd0.insert(g.xd0.end(), xd_.begin() + static_cast<std::ptrdiff_t>(r.offset), xd_.begin() + static_cast<std::ptrdiff_t>(r.offset) + r.n);
    for (const Group::Held& h : g.outs) std::copy(h.initial.begin(), h.initial.end(), signals_.begin() + static_cast<std::ptrdiff_t>(h.signal));
  }
}

void Model::offGridOutputs(const StepContext& ctx) {
  copyStatePorts();
  rate_hit_ = false;
  ++stamp_;
  walkPass(major_list_, current_, [&](const PassEntry& e) { return e.rate == -1 && (e.group < 0 || groupActive(e.group)); },
           [&](const PassEntry& e) { e.block->output(ctx); });
}

void Model::offGridUpdates(const StepContext& ctx) {
  walkPass(update_list_, current_, [&](const PassEntry& e) { return e.rate == -1 && (e.group < 0 || groupActive(e.group)); },
           [&](const PassEntry& e) { e.block->update(ctx); });
}

void Model::outputs(const StepContext& ctx) {
  copyStatePorts();
  if (ctx.major && accelerated_) {
    ++stamp_;  // the plan's blocks of conditional superblocks ask groupActive()
    try {
      rate_hit_ = accelerated_->outputs(x_, ctx.t, ctx.tick);  // marks the due rates itself
    } catch (...) {
      current_ = accelerated_->current();
      throw;
    }
    return;
  }
  if (ctx.major) {
    markDueRates(ctx.tick);
    ++stamp_;
    walkPass(major_list_, current_, [&](const PassEntry& e) { return due(e, ctx.tick); },
         [&](const PassEntry& e) { e.block->output(ctx); });
  } else {
    walkPass(minor_list_, current_, [&](const PassEntry& e) { return e.group < 0 || groupRunning(e.group); },
         [&](const PassEntry& e) { e.block->output(ctx); });
  }
}

void Model::outputsAgain(const StepContext& ctx, const std::vector<char>& blocks) {
  walkPass(major_list_, current_,
           [&](const PassEntry& e) { return blocks[static_cast<std::size_t>(e.index)] != 0 && due(e, ctx.tick); },
           [&](const PassEntry& e) { e.block->output(ctx); });
}

void Model::updates(const StepContext& ctx) {
  if (accelerated_) {
    if (accelerated_->marked() != ctx.tick) markDueRates(ctx.tick);
    try {
      accelerated_->updates(x_, ctx.t, ctx.tick);
    } catch (...) {
      current_ = accelerated_->current();
      throw;
    }
    return;
  }
  markDueRates(ctx.tick);
  walkPass(update_list_, current_, [&](const PassEntry& e) { return due(e, ctx.tick); },
       [&](const PassEntry& e) { e.block->update(ctx); });
}

void Model::derivatives(const StepContext& ctx) {
  walkPass(deriv_list_, current_, [&](const PassEntry& e) { return e.group < 0 || groupRunning(e.group); },
       [&](const PassEntry& e) { e.block->derivatives(ctx); });
}

}  // namespace superblock
