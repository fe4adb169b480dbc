// Saturation: y = min(max(u, lower), upper).
#include "kernels/nonlinear.hpp"
#include "law_block.hpp"

namespace superblock::stdblocks {
namespace {

class Saturation final : public LawBlock<Saturation> {
 public:
  static auto declare() {
    return Declaration<Saturation>("Saturation", "nonlinear",
                                   "Limits its input to [lower, upper], elementwise. Limits are scalars or one value "
                                   "per element; lower <= upper.")
        .param("lower", &Saturation::lower_in_, required, "lower limit (scalar or per element)")
        .param("upper", &Saturation::upper_in_, required, "upper limit (scalar or per element)")
        .input("u", "input")
        .output("y", "u clamped to the limits")
        .feedthrough("y", "u")
        .metric("saturated_steps", &Saturation::saturated_steps_, "major steps (or hits) at which some element was clipped")
        .metric("saturated_fraction", "saturated_steps / number of major steps (or hits)",
                [](const Saturation& b) { return b.steps_ > 0 ? static_cast<double>(b.saturated_steps_) / b.steps_ : 0.0; })
        .example(R"({"id": "lim", "params": {"lower": -25.0, "upper": 25.0}})");
  }

  void setup(const Params& p) {
    fixed_ = commonLength(p, {"lower", "upper"});
    const int n = fixed_ > 0 ? fixed_ : 1;
    const Eigen::VectorXd lo = broadcast(lower_in_, n), hi = broadcast(upper_in_, n);
    for (int i = 0; i < n; ++i)
      if (!(lo(i) <= hi(i))) {
        const std::string at = n > 1 ? "[" + std::to_string(i) + "]" : "";
        p.fail("lower", "lower" + at + " = " + num(lo(i)) + " is above upper" + at + " = " + num(hi(i)));
      }
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where(), "u", "y", "lower/upper have " + std::to_string(fixed_) + " elements",
              rounds_.settled());
  }

  void initialize(const InitContext&) override {
    n_ = outputWidth(0);
    lower_ = broadcast(lower_in_, n_);
    upper_ = broadcast(upper_in_, n_);
    saturated_steps_ = 0;
    steps_ = 0;
  }

  template <class L>
  void outputLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::saturation), l.inputs(0), l.numbers(lower_.data(), n_), l.numbers(upper_.data(), n_),
           l.outputs(0), l.constant(n_), l.field(clipped_));
  }
  template <class L>
  void updateLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::saturationCount), l.field(clipped_), l.field(steps_), l.field(saturated_steps_));
  }

 private:
  Eigen::VectorXd lower_in_, upper_in_, lower_, upper_;
  InferRounds rounds_;
  int fixed_ = -1;
  int n_ = 0;
  bool clipped_ = false;
  long saturated_steps_ = 0, steps_ = 0;
};
SUPERBLOCK_BLOCK(Saturation);

}  // namespace
}  // namespace superblock::stdblocks
