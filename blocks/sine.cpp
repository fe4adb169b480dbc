// Sine: y = amplitude sin(frequency t + phase) + bias.
#include <cmath>

#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Sine final : public Block, public Memoryless {
 public:
  static auto declare() {
    return Declaration<Sine>("Sine", "sources",
                             "A sine wave y = amplitude sin(frequency t + phase) + bias. Each parameter is a "
                             "scalar or one value per element (scalars are repeated). Continuous unless a "
                             "sample_time is given.")
        .param("amplitude", &Sine::amplitude_, 1.0, "peak amplitude")
        .param("frequency", &Sine::frequency_, 1.0, "angular frequency").unit("rad/s")
        .param("phase", &Sine::phase_, 0.0, "phase at t = 0").unit("rad")
        .param("bias", &Sine::bias_, 0.0, "offset added to the sine")
        .output("y", "the sine").width("common length of the parameters", [](const Sine& b) { return b.amplitude_.size(); })
        .feedthrough(none)
        .sampleTime(SampleTimeRule::Source)
        .example(R"({"id": "wave", "params": {"amplitude": 2.0, "frequency": 6.283185307179586}})");
  }

  void setup(const Params& p) {
    const int n = std::max(1, commonLength(p, {"amplitude", "frequency", "phase", "bias"}));
    for (Eigen::VectorXd* v : {&amplitude_, &frequency_, &phase_, &bias_}) *v = broadcast(*v, n);
  }

  void output(const StepContext& ctx) override {
    double* y = outData(0);
    for (Eigen::Index i = 0; i < amplitude_.size(); ++i)
      y[i] = amplitude_(i) * std::sin(frequency_(i) * ctx.t + phase_(i)) + bias_(i);
  }

 private:
  Eigen::VectorXd amplitude_, frequency_, phase_, bias_;
};
SUPERBLOCK_BLOCK(Sine);

}  // namespace
}  // namespace superblock::stdblocks
