// RateLimiter: the output follows u but changes at most `rising` per second upward and `falling`
// per second downward, relative to the output at the previous major step.
#include <algorithm>

#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class RateLimiter final : public Block {
 public:
  explicit RateLimiter(const Params& p) : rising_in_(p.vector("rising")), falling_in_(p.vector("falling")), where_(p.blockLocation()) {
    fixed_ = commonLength(p, {"rising", "falling"});
    for (const char* name : {"rising", "falling"}) {
      const Eigen::VectorXd v = p.vector(name);
      for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!(v(i) >= 0.0))
          p.fail(name, std::string(name) + (v.size() > 1 ? "[" + std::to_string(i) + "]" : "") + " is " + num(v(i)) +
                           "; rates are magnitudes >= 0 (falling limits the decrease: 2 means -2 per second)");
    }
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where_, "u", "y", "rising/falling have " + std::to_string(fixed_) + " elements",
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

  nlohmann::json metrics() const override { return {{"limited_steps", limited_steps_}}; }

 private:
  Eigen::VectorXd rising_in_, falling_in_, rising_, falling_, y_prev_;
  Location where_;
  InferRounds rounds_;
  int fixed_ = -1;
  double t_prev_ = 0.0;
  bool have_prev_ = false, limited_ = false;
  long limited_steps_ = 0;
};

}  // namespace

void registerRateLimiter(Registry& registry) {
  BlockTypeInfo info;
  info.type = "RateLimiter";
  info.category = "nonlinear";
  info.doc = "Follows its input with a bounded slope: the output rises at most `rising` and falls "
             "at most `falling` units per second (both magnitudes >= 0, scalar or per element), "
             "measured from the output at the previous major step. The first output equals u.";
  info.params = {
      param("rising", ParamKind::Vector, nullptr, "1/s", "maximum rate of increase, units of u per second"),
      param("falling", ParamKind::Vector, nullptr, "1/s", "maximum rate of decrease (a magnitude), units of u per second"),
  };
  info.inputs = {{"u", -1, "input"}};
  info.outputs = {{"y", -1, "rate-limited input"}};
  info.sample_time = SampleTimeRule::Continuous;
  info.feedthrough = "y from u";
  info.states = "none (the previous major-step output is kept internally)";
  info.metrics = {{"limited_steps", "major steps at which some element was rate limited"}};
  info.example = {{"id", "slew"}, {"type", "RateLimiter"}, {"params", {{"rising", 60.0}, {"falling", 60.0}}}};
  info.create = [](const Params& p) { return std::make_unique<RateLimiter>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
