// Integrators over one major step, on Boost.Odeint. The odeint state is a copy of X: the system
// function copies each stage state into X, runs the Continuous blocks' output() (minor) and
// derivatives(), and copies dX out. X itself is the committed state a block may change in
// update() (clamping), so it is copied in at the start of every step.
#include <cstdint>
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "accelerate/accelerate.hpp"
#include "simulate/simulate_internal.hpp"

namespace superblock {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// Copies of the few states between odeint and the model: an Eigen assignment, not std::copy,
// which calls libc's memmove, whose start-up cost dominated these ~10-element copies (11 % of the
// flagship's time).
void copyStates(const std::vector<double>& from, std::vector<double>& to) {
  const auto n = static_cast<Eigen::Index>(to.size());
  // std::vector's storage comes from operator new, 16-byte aligned on the usual ABIs: an aligned
  // map skips the peeling Eigen does for an unaligned one (8 states, 10 copies per step).
  if ((reinterpret_cast<std::uintptr_t>(to.data()) | reinterpret_cast<std::uintptr_t>(from.data())) % 16 == 0) {
    Eigen::Map<Eigen::VectorXd, Eigen::Aligned16>(to.data(), n) =
        Eigen::Map<const Eigen::VectorXd, Eigen::Aligned16>(from.data(), n);
    return;
  }
  Eigen::Map<Eigen::VectorXd>(to.data(), n) = Eigen::Map<const Eigen::VectorXd>(from.data(), n);
}

bool g_prune = true;

// What one solver stage evaluates: the pruned blocks (or every Continuous one), fixed before t = 0.
struct StagePass {
  struct Entry {
    Block* block;
    int index;  // into Model::blocks()
  };
  std::vector<Entry> entries;
  const AcceleratedPlan* plan;  // its stage function replaces the entries when present
  explicit StagePass(Model& m) : plan(m.accelerated()) {
    std::vector<int> index;
    if (g_prune) {
      index = stageBlocks(m);
    } else {
      for (int f : m.order())
        if (m.blocks()[f].sample_time.isContinuous() && !m.blocks()[f].view) index.push_back(f);
    }
    for (int f : index) entries.push_back({m.block(f).block.get(), f});
  }
};

// The odeint system; copied by value into every odeint call, so it only holds pointers.
struct Stages {
  Model* model;
  const StagePass* pass;
  std::int64_t tick;
  double* stage_t;
  int* stage_block;
  void operator()(const State& x, State& dxdt, double t) const {
    *stage_t = t;
    if (pass->plan) return accelerated(*pass->plan, x, dxdt, t);
    copyStates(x, model->continuousStates());
    const StepContext ctx{t, false, tick};
    *stage_block = -1;  // set to the block if its output() throws
    walkPass(pass->entries, *stage_block, [](const StagePass::Entry&) { return true; },
             [&](const StagePass::Entry& e) { e.block->output(ctx); });
    model->derivatives(ctx);
    const std::vector<double>& dx = model->stateDerivatives();
    copyStates(dx, dxdt);
  }
  // The plan's compiled stage: on odeint's vectors when no called block reads X or dX.
  void accelerated(const AcceleratedPlan& plan, const State& x, State& dxdt, double t) const {
    *stage_block = -1;
    try {
      if (plan.direct()) {
        plan.stage(x.data(), dxdt.data(), t, tick);
        return;
      }
      copyStates(x, model->continuousStates());
      plan.stage(model->continuousStates().data(), model->stateDerivatives().data(), t, tick);
      copyStates(model->stateDerivatives(), dxdt);
    } catch (...) {
      *stage_block = plan.current();
      throw;
    }
  }
};

template <class Stepper>
class FixedStep final : public Integrator {
 public:
  explicit FixedStep(Model& m) : m_(m), pass_(m), xs_(m.continuousStates()) { stepper_.adjust_size(xs_); }
  void advance(double t, double h, std::int64_t tick) override {
    std::vector<double>& x = m_.continuousStates();
    copyStates(x, xs_);
    stepper_.do_step(Stages{&m_, &pass_, tick, &stage_t_, &stage_block_}, xs_, t, h);
    copyStates(xs_, x);
  }

 private:
  Model& m_;
  StagePass pass_;
  State xs_;
  Stepper stepper_;
};

class Dopri5 final : public Integrator {
  using Stepper = odeint::runge_kutta_dopri5<State>;
  using Controlled = odeint::controlled_runge_kutta<Stepper>;
  using Checker = odeint::default_error_checker<double, odeint::range_algebra,
                                                odeint::default_operations>;

 public:
  explicit Dopri5(Model& m)
      : m_(m),
        pass_(m),
        xs_(m.continuousStates()),
        stepper_(Checker(m.simulation().atol, m.simulation().rtol)),
        dt_(m.simulation().step) {
    stepper_.adjust_size(xs_);
    stepper_.stepper().adjust_size(xs_);
  }

  void advance(double t, double h, std::int64_t tick) override {
    std::vector<double>& x = m_.continuousStates();
    copyStates(x, xs_);
    // Inputs held from discrete blocks and X may have changed at the major step: the FSAL
    // derivative of the previous interval is stale.
    stepper_.reset();
    const Stages sys{&m_, &pass_, tick, &stage_t_, &stage_block_};
    const double t1 = t + h;
    double tt = t;
    int rejected = 0;
    while (t1 - tt > 1e-12 * h) {
      const double remaining = t1 - tt;
      const bool clamped = dt_ >= remaining;
      double dt = clamped ? remaining : dt_;
      if (stepper_.try_step(sys, xs_, tt, dt) == odeint::success) {
        rejected = 0;
        // A step shortened to land on t1 says nothing against the natural step size.
        dt_ = clamped ? std::max(dt_, dt) : dt;
      } else {
        dt_ = dt;
        if (++rejected > 500 || !(dt_ > 1e-14 * h)) {
          failed_ = true;
          throw Error(ErrorCode::Numerical, {},
                      "dopri5 cannot meet rtol/atol: the step size fell to " +
                          std::to_string(dt_) + " s");
        }
      }
    }
    copyStates(xs_, x);
  }

 private:
  Model& m_;
  StagePass pass_;
  State xs_;
  Controlled stepper_;
  double dt_;  // the step size the controller suggests
};

}  // namespace

std::vector<int> stageBlocks(const Model& m) {
  const std::vector<ModelBlock>& blocks = m.blocks();
  std::vector<char> needed(blocks.size(), 0);
  std::vector<int> work;
  for (int f : m.order())
    if (blocks[f].nx > 0) needed[f] = 1, work.push_back(f);
  while (!work.empty()) {
    const int c = work.back();
    work.pop_back();
    for (int sig : blocks[c].inputs) {
      const int b = m.signalList()[sig].block;
      // A view is its input's storage: follow it. A held output is the major step's: stop there.
      if (!needed[b] && blocks[b].sample_time.isContinuous() && !blocks[b].held_at_stages)
        needed[b] = 1, work.push_back(b);
    }
  }
  std::vector<int> list;
  for (int f : m.order())
    if (needed[f] && blocks[f].sample_time.isContinuous() && !blocks[f].view) list.push_back(f);
  return list;
}

void setStagePruning(bool on) { g_prune = on; }
bool stagePruning() { return g_prune; }

std::unique_ptr<Integrator> makeIntegrator(Model& model) {
  const std::string& name = model.simulation().solver;
  if (name == "euler") return std::make_unique<FixedStep<odeint::euler<State>>>(model);
  if (name == "dopri5") return std::make_unique<Dopri5>(model);
  return std::make_unique<FixedStep<odeint::runge_kutta4<State>>>(model);
}

}  // namespace superblock
