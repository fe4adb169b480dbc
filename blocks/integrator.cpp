// Integrator: y = x, dx/dt = u, with optional limits lower <= x <= upper.
#include <algorithm>
#include <limits>

#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

constexpr double kNoLimit = 1e308;

class Integrator final : public Block, public GeneratesCode {
 public:
  explicit Integrator(const Params& p) : p_x0_(p.vector("x0")), where_(p.blockLocation()) {
    fixed_ = commonLength(p, {"x0", "lower", "upper"});
    if (fixed_ < 0 && p.given("x0")) fixed_ = 1;  // a written scalar x0 means a scalar state
    lower_in_ = p.vector("lower");
    upper_in_ = p.vector("upper");
    const int n = fixed_ > 0 ? fixed_ : 1;
    const Eigen::VectorXd lo = broadcast(lower_in_, n), hi = broadcast(upper_in_, n), x0 = broadcast(p_x0_, n);
    const std::string defaulted = p.given("x0") ? "" : " (x0 defaults to 0; give an x0 within the limits)";
    for (int i = 0; i < n; ++i) {
      const std::string at = n > 1 ? "[" + std::to_string(i) + "]" : "";
      if (!(lo(i) <= hi(i)))
        p.fail("lower", "lower" + at + " = " + num(lo(i)) + " is above upper" + at + " = " + num(hi(i)));
      if (x0(i) < lo(i)) p.fail("x0", "x0" + at + " = " + num(x0(i)) + " is below lower" + at + " = " + num(lo(i)) + defaulted);
      if (x0(i) > hi(i)) p.fail("x0", "x0" + at + " = " + num(x0(i)) + " is above upper" + at + " = " + num(hi(i)) + defaulted);
    }
    limited_ = (lo.array() > -kNoLimit).any() || (hi.array() < kNoLimit).any();
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where_, "u", "y", "x0/lower/upper give width " + std::to_string(fixed_),
              rounds_.settled());
    if (w.in(0) >= 0) n_ = w.in(0);
  }
  bool feedthrough(int, int) const override { return false; }
  int continuousStates() const override { return n_; }

  void initialize(const InitContext&) override {
    lower_ = broadcast(lower_in_, n_);
    upper_ = broadcast(upper_in_, n_);
    x() = broadcast(p_x0_, n_);
    limited_steps_ = 0;
    if (n_ == 1) {  // a scalar state (the surface positions): pointers and limits cached before t=0
      xp_ = x().data(), dxp_ = dx().data(), inp_ = inData(0), yp_ = outData(0);
      lo0_ = lower_(0), hi0_ = upper_(0);
    }
  }

  void output(const StepContext&) override {
    if (n_ == 1) {  // the same max/min as Eigen's one-element expression below
      const double v = *xp_;
      *yp_ = limited_ ? std::min(std::max(v, lo0_), hi0_) : v;
      return;
    }
    if (limited_) out(0) = x().cwiseMax(lower_).cwiseMin(upper_);
    else out(0) = x();
  }

  void derivatives(const StepContext&) override {
    if (n_ == 1) {  // as the loop below, for one element
      const double xs = *xp_, u = *inp_;
      const bool stuck = (xs >= hi0_ && u > 0.0) || (xs <= lo0_ && u < 0.0);
      *dxp_ = stuck ? 0.0 : u;
      return;
    }
    auto u = in(0);
    auto xs = x();
    auto d = dx();
    for (int i = 0; i < n_; ++i) {
      // At a limit the state stays there while the input pushes outward.
      const bool stuck = (xs(i) >= upper_(i) && u(i) > 0.0) || (xs(i) <= lower_(i) && u(i) < 0.0);
      d(i) = stuck ? 0.0 : u(i);
    }
  }

  // One state (the surface positions); wider integrators are called.
  bool writeCode(Method m, CodeWriter& w) override {
    if (n_ != 1) return false;
    const std::string lo = w.number(lo0_), hi = w.number(hi0_), xs = w.x(0);
    switch (m) {
      case Method::Output:
        w.line(w.out(0, 0) + " = " + (limited_ ? "std::min(std::max(" + xs + ", " + lo + "), " + hi + ")" : xs) + ";");
        return true;
      case Method::Derivatives: {
        const std::string u = w.in(0, 0);
        w.line(w.dx(0) + " = ((" + xs + " >= " + hi + " && " + u + " > 0.0) || (" + xs + " <= " + lo + " && " + u +
               " < 0.0)) ? 0.0 : " + u + ";");
        return true;
      }
      case Method::Update:
        if (!limited_) {
          w.line("/* no limits: nothing to do */");
          return true;
        }
        w.line(xs + " = std::clamp(" + xs + ", " + lo + ", " + hi + ");");
        w.line(w.field(&limited_steps_, "long") + " += (" + xs + " == " + lo + " || " + xs + " == " + hi + ");");
        return true;
    }
    return false;
  }

  void update(const StepContext&) override {
    if (!limited_) return;
    auto xs = x();
    bool at_limit = false;
    for (int i = 0; i < n_; ++i) {
      xs(i) = std::clamp(xs(i), lower_(i), upper_(i));
      at_limit = at_limit || xs(i) == lower_(i) || xs(i) == upper_(i);
    }
    limited_steps_ += at_limit;
  }

  nlohmann::json metrics() const override {
    if (!limited_) return nullptr;
    return {{"limited_steps", limited_steps_}};
  }

 private:
  // n = 1: the state, its derivative, the input and the output, bound before t=0.
  double* xp_ = nullptr;
  double* dxp_ = nullptr;
  const double* inp_ = nullptr;
  double* yp_ = nullptr;
  double lo0_ = 0.0, hi0_ = 0.0;
  Eigen::VectorXd p_x0_, lower_in_, upper_in_, lower_, upper_;
  Location where_;
  InferRounds rounds_;
  int fixed_ = -1;  // width fixed by x0/lower/upper, or -1
  int n_ = 0;
  bool limited_ = false;
  long limited_steps_ = 0;
};

}  // namespace

void registerIntegrator(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Integrator";
  info.category = "continuous";
  info.doc = "Integrates its input: dx/dt = u, y = x, x(0) = x0. With limits, the state is clamped "
             "to [lower, upper] at every major step, its derivative is zero while it sits at a "
             "limit and u pushes outward (so it leaves the limit as soon as u reverses), and the "
             "output is clamped. The width is the length of x0/lower/upper when one has more than "
             "one element, 1 when x0 is written as a scalar, else the width of u.";
  info.params = {
      param("x0", ParamKind::Vector, 0.0, "", "initial state; when omitted, zeros of the width of u"),
      param("lower", ParamKind::Vector, -kNoLimit, "", "lower limit of the state; -1e308 = no limit"),
      param("upper", ParamKind::Vector, kNoLimit, "", "upper limit of the state; 1e308 = no limit"),
  };
  info.inputs = {{"u", -1, "derivative of the state"}};
  info.outputs = {{"y", -1, "the state (clamped to the limits)"}};
  info.sample_time = SampleTimeRule::Continuous;
  info.feedthrough = "none";
  info.states = "continuous: one per element";
  info.metrics = {{"limited_steps", "major steps at which some element sat at a limit (only with limits)"}};
  info.example = {{"id", "intlim"}, {"type", "Integrator"}, {"params", {{"x0", 0.0}, {"lower", -1.0}, {"upper", 1.0}}}};
  info.create = [](const Params& p) { return std::make_unique<Integrator>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
