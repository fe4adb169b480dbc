// Integrator: y = x, dx/dt = u, with optional limits lower <= x <= upper.
#include "kernels/continuous.hpp"
#include "kernels/routing.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

constexpr double kNoLimit = 1e308;

class Integrator final : public Block, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<Integrator>(
               "Integrator", "continuous",
               "Integrates its input: dx/dt = u, y = x, x(0) = x0. With limits, the state is clamped "
               "to [lower, upper] at every major step, its derivative is zero while it sits at a "
               "limit and u pushes outward (so it leaves the limit as soon as u reverses), and the "
               "output is clamped. The width is the length of x0/lower/upper when one has more than "
               "one element, 1 when x0 is written as a scalar, else the width of u.")
        .param("x0", &Integrator::x0_in_, 0.0, "initial state; when omitted, zeros of the width of u")
        .param("lower", &Integrator::lower_in_, -kNoLimit, "lower limit of the state; -1e308 = no limit")
        .param("upper", &Integrator::upper_in_, kNoLimit, "upper limit of the state; 1e308 = no limit")
        .input("u", "derivative of the state")
        .output("y", "the state (clamped to the limits)")
        .feedthrough(none)
        .continuousStates("one per element", [](const Integrator& b) { return b.n_; })
        .metric("limited_steps", &Integrator::limited_steps_, "major steps at which some element sat at a limit")
        .when("it has limits", [](const Integrator& b) { return b.limited_; })
        .sampleTime(SampleTimeRule::Continuous)
        .example(R"({"id": "intlim", "params": {"x0": 0.0, "lower": -1.0, "upper": 1.0}})");
  }

  void setup(const Params& p) {
    fixed_ = commonLength(p, {"x0", "lower", "upper"});
    if (fixed_ < 0 && p.given("x0")) fixed_ = 1;  // a written scalar x0 means a scalar state
    const int n = fixed_ > 0 ? fixed_ : 1;
    const Eigen::VectorXd lo = broadcast(lower_in_, n), hi = broadcast(upper_in_, n), x0 = broadcast(x0_in_, n);
    const std::string defaulted = p.given("x0") ? "" : " (x0 defaults to 0; give an x0 within the limits)";
    for (int i = 0; i < n; ++i) {
      const std::string at = n > 1 ? "[" + std::to_string(i) + "]" : "";
      if (!(lo(i) <= hi(i)))
        p.fail("lower", "lower" + at + " = " + num(lo(i)) + " is above upper" + at + " = " + num(hi(i)));
      if (x0(i) < lo(i)) p.fail("x0", "x0" + at + " = " + num(x0(i)) + " is below lower" + at + " = " + num(lo(i)) + defaulted);
      if (x0(i) > hi(i)) p.fail("x0", "x0" + at + " = " + num(x0(i)) + " is above upper" + at + " = " + num(hi(i)) + defaulted);
    }
    limited_ = (lo.array() > -kNoLimit).any() || (hi.array() < kNoLimit).any();
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where(), "u", "y", "x0/lower/upper give width " + std::to_string(fixed_),
              rounds_.settled());
    if (w.in(0) >= 0) n_ = w.in(0);
  }

  void initialize(const InitContext&) override {
    lower_ = broadcast(lower_in_, n_);
    upper_ = broadcast(upper_in_, n_);
    x() = broadcast(x0_in_, n_);
    limited_steps_ = 0;
  }

  // y = x, clamped when limited.
  template <class L>
  void outputLaw(L& l) {
    if (limited_)
      l.call(SUPERBLOCK_KERNEL(sbstd::integratorLimited), l.states(), lower(l), upper(l), l.outputs(0), l.constant(n_));
    else
      l.call(SUPERBLOCK_KERNEL(sbstd::copy), l.states(), l.outputs(0), l.constant(n_));
  }
  template <class L>
  void derivativesLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::integratorDerivatives), l.states(), l.inputs(0), lower(l), upper(l), l.derivatives(),
           l.constant(n_));
  }
  template <class L>
  void updateLaw(L& l) {
    if (limited_)
      l.call(SUPERBLOCK_KERNEL(sbstd::integratorClamp), l.states(), lower(l), upper(l), l.constant(n_), l.field(limited_steps_));
  }
  bool writeCode(Method m, CodeWriter& w) override {
    switch (m) {
      case Method::Output: outputLaw(w); return true;
      case Method::Derivatives: derivativesLaw(w); return true;
      case Method::Update: updateLaw(w); return true;
    }
    return false;
  }
  void output(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    outputLaw(l);
  }
  void derivatives(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    derivativesLaw(l);
  }
  void update(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    updateLaw(l);
  }

 private:
  template <class L>
  auto lower(L& l) {
    return l.numbers(lower_.data(), n_);
  }
  template <class L>
  auto upper(L& l) {
    return l.numbers(upper_.data(), n_);
  }

  Eigen::VectorXd x0_in_, lower_in_, upper_in_, lower_, upper_;
  InferRounds rounds_;
  int fixed_ = -1;  // width fixed by x0/lower/upper, or -1
  int n_ = 0;
  bool limited_ = false;
  long limited_steps_ = 0;
};
SUPERBLOCK_BLOCK(Integrator);

}  // namespace
}  // namespace superblock::stdblocks
