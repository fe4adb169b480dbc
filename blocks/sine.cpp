// Sine: y = amplitude sin(frequency t + phase) + bias.
#include <cmath>

#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Sine final : public Block, public Memoryless {
 public:
  explicit Sine(const Params& p) {
    const int n = std::max(1, commonLength(p, {"amplitude", "frequency", "phase", "bias"}));
    amplitude_ = broadcast(p.vector("amplitude"), n);
    frequency_ = broadcast(p.vector("frequency"), n);
    phase_ = broadcast(p.vector("phase"), n);
    bias_ = broadcast(p.vector("bias"), n);
    addOutput("y", n);
  }
  void output(const StepContext& ctx) override {
    double* y = outData(0);
    for (Eigen::Index i = 0; i < amplitude_.size(); ++i)
      y[i] = amplitude_(i) * std::sin(frequency_(i) * ctx.t + phase_(i)) + bias_(i);
  }

 private:
  Eigen::VectorXd amplitude_, frequency_, phase_, bias_;
};

}  // namespace

void registerSine(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Sine";
  info.category = "sources";
  info.doc = "A sine wave y = amplitude sin(frequency t + phase) + bias. Each parameter is a "
             "scalar or one value per element (scalars are repeated); the output width is the "
             "common length. Continuous unless a sample_time is given.";
  info.params = {
      param("amplitude", ParamKind::Vector, 1.0, "", "peak amplitude"),
      param("frequency", ParamKind::Vector, 1.0, "rad/s", "angular frequency"),
      param("phase", ParamKind::Vector, 0.0, "rad", "phase at t = 0"),
      param("bias", ParamKind::Vector, 0.0, "", "offset added to the sine"),
  };
  info.outputs = {{"y", -1, "the sine (width = common length of the parameters)"}};
  info.sample_time = SampleTimeRule::Source;
  info.feedthrough = "none (no inputs)";
  info.states = "none";
  info.example = {{"id", "wave"}, {"type", "Sine"}, {"params", {{"amplitude", 2.0}, {"frequency", 6.283185307179586}}}};
  info.create = [](const Params& p) { return std::make_unique<Sine>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
