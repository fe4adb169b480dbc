// Saturation: y = min(max(u, lower), upper).
#include <algorithm>

#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Saturation final : public Block, public GeneratesCode {
 public:
  explicit Saturation(const Params& p) : lower_in_(p.vector("lower")), upper_in_(p.vector("upper")), where_(p.blockLocation()) {
    fixed_ = commonLength(p, {"lower", "upper"});
    const int n = fixed_ > 0 ? fixed_ : 1;
    const Eigen::VectorXd lo = broadcast(lower_in_, n), hi = broadcast(upper_in_, n);
    for (int i = 0; i < n; ++i)
      if (!(lo(i) <= hi(i))) {
        const std::string at = n > 1 ? "[" + std::to_string(i) + "]" : "";
        p.fail("lower", "lower" + at + " = " + num(lo(i)) + " is above upper" + at + " = " + num(hi(i)));
      }
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where_, "u", "y", "lower/upper have " + std::to_string(fixed_) + " elements",
              rounds_.settled());
  }

  void initialize(const InitContext&) override {
    const int n = outputWidth(0);
    lower_ = broadcast(lower_in_, n);
    upper_ = broadcast(upper_in_, n);
    saturated_steps_ = 0;
    steps_ = 0;
    u_ = inData(0), y_ = outData(0);
    scalar_ = n == 1;
    lo0_ = lower_(0), hi0_ = upper_(0);
  }

  void output(const StepContext&) override {
    if (scalar_) {  // one element (the rate limiters): pointers and limits cached before t=0
      const double y = std::min(std::max(*u_, lo0_), hi0_);
      *y_ = y;
      clipped_ = y != *u_;
      return;
    }
    const double* u = inData(0);
    double* y = outData(0);
    clipped_ = false;
    // min(max()) is std::clamp's result for every input (NaN and -0 included), without branches:
    // a rate limiter switches between its limits often enough to defeat branch prediction.
    bool clipped = false;
    for (Eigen::Index i = 0; i < lower_.size(); ++i) {
      y[i] = std::min(std::max(u[i], lower_(i)), upper_(i));
      clipped |= y[i] != u[i];
    }
    clipped_ = clipped;
  }

  bool writeCode(Method m, CodeWriter& w) override {
    const std::string clipped = w.field(&clipped_, "bool");
    if (m == Method::Update) {
      w.line("++" + w.field(&steps_, "long") + "; " + w.field(&saturated_steps_, "long") + " += " + clipped + ";");
      return true;
    }
    if (m != Method::Output) return false;
    // y = min(max(u, lower), upper) per element; clipped when some y differs from its u.
    std::string any = "false";
    for (int i = 0; i < outputWidth(0); ++i) {
      const std::string u = w.in(0, i), y = w.out(0, i);
      w.line(y + " = std::min(std::max(" + u + ", " + w.number(lower_(i)) + "), " + w.number(upper_(i)) + ");");
      any += " | (" + y + " != " + u + ")";
    }
    w.line(clipped + " = " + any + ";");
    return true;
  }

  void update(const StepContext&) override {
    ++steps_;
    saturated_steps_ += clipped_;
  }

  nlohmann::json metrics() const override {
    return {{"saturated_steps", saturated_steps_},
            {"saturated_fraction", steps_ > 0 ? static_cast<double>(saturated_steps_) / steps_ : 0.0}};
  }

 private:
  Eigen::VectorXd lower_in_, upper_in_, lower_, upper_;
  const double* u_ = nullptr;
  double* y_ = nullptr;
  double lo0_ = 0.0, hi0_ = 0.0;
  bool scalar_ = false;
  Location where_;
  InferRounds rounds_;
  int fixed_ = -1;
  bool clipped_ = false;
  long saturated_steps_ = 0, steps_ = 0;
};

}  // namespace

void registerSaturation(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Saturation";
  info.category = "nonlinear";
  info.doc = "Limits its input to [lower, upper], elementwise. Limits are scalars or one value per "
             "element; lower <= upper.";
  info.params = {
      param("lower", ParamKind::Vector, nullptr, "", "lower limit (scalar or per element)"),
      param("upper", ParamKind::Vector, nullptr, "", "upper limit (scalar or per element)"),
  };
  info.inputs = {{"u", -1, "input"}};
  info.outputs = {{"y", -1, "u clamped to the limits"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "y from u";
  info.states = "none";
  info.metrics = {{"saturated_steps", "major steps (or hits) at which some element was clipped"},
                  {"saturated_fraction", "saturated_steps / number of major steps (or hits)"}};
  info.example = {{"id", "lim"}, {"type", "Saturation"}, {"params", {{"lower", -25.0}, {"upper", 25.0}}}};
  info.create = [](const Params& p) { return std::make_unique<Saturation>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
