// Step: y = before for t < time, after for t >= time.
#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Step final : public Block, public Memoryless {
 public:
  explicit Step(const Params& p) : time_(p.scalar("time")) {
    const int n = std::max(1, commonLength(p, {"before", "after"}));
    before_ = broadcast(p.vector("before"), n);
    after_ = broadcast(p.vector("after"), n);
    addOutput("y", n);
  }
  // Evaluated at major steps only and held through the solver stages, so that a step on the grid
  // switches exactly between two steps instead of leaking into the stages of the step before it.
  void output(const StepContext& ctx) override {
    if (ctx.major) out(0) = ctx.t >= time_ ? after_ : before_;
  }

 private:
  double time_;
  Eigen::VectorXd before_, after_;
};

}  // namespace

void registerStep(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Step";
  info.category = "sources";
  info.doc = "A step from `before` to `after` at t = `time`. before and after are scalars or "
             "vectors of one length (a scalar is repeated); the output width is that length. "
             "Continuous unless a sample_time is given. The output changes at major steps only (held "
             "through the solver stages), so a `time` on the base-step grid switches exactly; off "
             "the grid the switch happens at the next major step.";
  info.params = {
      param("time", ParamKind::Scalar, 1.0, "s", "switching time"),
      param("before", ParamKind::Vector, 0.0, "", "output for t < time (scalar or per element)"),
      param("after", ParamKind::Vector, 1.0, "", "output for t >= time (scalar or per element)"),
  };
  info.outputs = {{"y", -1, "before, then after (width = length of before/after)"}};
  info.sample_time = SampleTimeRule::Source;
  info.feedthrough = "none (no inputs)";
  info.states = "none";
  info.example = {{"id", "cmd"}, {"type", "Step"}, {"params", {{"time", 0.5}, {"after", 2.0}}}};
  info.create = [](const Params& p) { return std::make_unique<Step>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
