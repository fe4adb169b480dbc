// RateLimiter: the output follows u but changes at most `rising` per second upward and `falling`
// per second downward, relative to the output at the previous major step.
#include <algorithm>

#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class RateLimiter final : public Block {
 public:
  static auto declare() {
    return Declaration<RateLimiter>(
               "RateLimiter", "nonlinear",
               "Follows its input with a bounded slope: the output rises at most `rising` and falls "
               "at most `falling` units per second (both magnitudes >= 0, scalar or per element), "
               "measured from the output at the previous major step (kept internally). The first output equals u.")
        .param("rising", &RateLimiter::rising_in_, required, "maximum rate of increase, units of u per second")
        .param("falling", &RateLimiter::falling_in_, required, "maximum rate of decrease (a magnitude), units of u per second")
        .input("u", "input")
        .output("y", "rate-limited input")
        .feedthrough("y", "u")
        .metric("limited_steps", &RateLimiter::limited_steps_, "major steps at which some element was rate limited")
        .sampleTime(SampleTimeRule::Continuous)
        .example(R"({"id": "slew", "params": {"rising": 60.0, "falling": 60.0}})");
  }

  void setup(const Params& p) {
    fixed_ = commonLength(p, {"rising", "falling"});
    auto check = [&p](const char* name, const Eigen::VectorXd& v) {
      for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!(v(i) >= 0.0))
          p.fail(name, std::string(name) + (v.size() > 1 ? "[" + std::to_string(i) + "]" : "") + " is " + num(v(i)) +
                           "; rates are magnitudes >= 0 (falling limits the decrease: 2 means -2 per second)");
    };
    check("rising", rising_in_);
    check("falling", falling_in_);
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where(), "u", "y", "rising/falling have " + std::to_string(fixed_) + " elements",
              rounds_.settled());
  }

  void initialize(const InitContext&) override {
    const int n = outputWidth(0);
    rising_ = broadcast(rising_in_, n);
    falling_ = broadcast(falling_in_, n);
    y_prev_ = Eigen::VectorXd::Zero(n);
    have_prev_ = false;
    limited_steps_ = 0;
  }

  void output(const StepContext& ctx) override {
    const double* u = inData(0);
    double* y = outData(0);
    limited_ = false;
    if (!have_prev_) {  // the first output passes u through
      for (Eigen::Index i = 0; i < y_prev_.size(); ++i) y[i] = u[i];
      return;
    }
    const double dt = ctx.t - t_prev_;
    for (Eigen::Index i = 0; i < y_prev_.size(); ++i) {
      y[i] = std::clamp(u[i], y_prev_(i) - falling_(i) * dt, y_prev_(i) + rising_(i) * dt);
      limited_ = limited_ || y[i] != u[i];
    }
  }

  // Major-step memory: later outputs are limited relative to this one.
  void update(const StepContext& ctx) override {
    y_prev_ = out(0);
    t_prev_ = ctx.t;
    have_prev_ = true;
    limited_steps_ += limited_;
  }

 private:
  Eigen::VectorXd rising_in_, falling_in_, rising_, falling_, y_prev_;
  InferRounds rounds_;
  int fixed_ = -1;
  double t_prev_ = 0.0;
  bool have_prev_ = false, limited_ = false;
  long limited_steps_ = 0;
};
SUPERBLOCK_BLOCK(RateLimiter);

}  // namespace
}  // namespace superblock::stdblocks
