// FirstOrderLag: y = K/(tau s + 1) u, elementwise. A whole block: its declaration (ports,
// parameters, feedthrough, states, example), and its two step-loop methods.
#include "superblock/sdk.hpp"

namespace {

using namespace superblock;

class FirstOrderLag final : public Block {
 public:
  static auto declare() {
    return Declaration<FirstOrderLag>("FirstOrderLag", "continuous",
                                      "First-order lag K/(tau s + 1), elementwise. Example of a user plugin block.")
        .param("K", &FirstOrderLag::k_, 1.0, "static gain")
        .param("tau", &FirstOrderLag::tau_, required, "time constant").unit("s").above(0.0)
        .param("y0", &FirstOrderLag::y0_, 0.0, "initial output")
        .input("u", "input")
        .output("y", "lagged output").sameWidthAs("u")
        .feedthrough(none)
        .continuousStates("one per element of u", [](const FirstOrderLag& b) { return b.inputWidth(0); })
        .sampleTime(SampleTimeRule::Continuous)
        .example(R"({"id": "lag", "params": {"K": 2.0, "tau": 0.5}})");
  }

  void initialize(const InitContext&) override { x().setConstant(y0_); }
  void output(const StepContext&) override { out(0) = x(); }
  void derivatives(const StepContext&) override { dx() = (k_ * in(0) - x()) / tau_; }

 private:
  double k_ = 1.0, tau_ = 1.0, y0_ = 0.0;
};
SUPERBLOCK_BLOCK(FirstOrderLag);

}  // namespace
