// ZeroOrderHold: y = u sampled at the hits, held in between.
#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class ZeroOrderHold final : public Block, public NoUpdate {
 public:
  explicit ZeroOrderHold(const Params& p) : where_(p.blockLocation()) {
    addInput("u");
    addOutput("y");
  }
  void inferWidths(Widths& w) override { sameWidth(w, 0, 0, -1, where_, "u", "y", "y is u held"); }
  void output(const StepContext&) override { out(0) = in(0); }

 private:
  Location where_;
};

}  // namespace

void registerZeroOrderHold(Registry& registry) {
  BlockTypeInfo info;
  info.type = "ZeroOrderHold";
  info.category = "discrete";
  info.doc = "Samples its input at each hit and holds the value until the next hit (a staircase).";
  info.params = {};
  info.inputs = {{"u", -1, "input"}};
  info.outputs = {{"y", -1, "u at the latest hit"}};
  info.sample_time = SampleTimeRule::Discrete;
  info.feedthrough = "y from u";
  info.states = "none";
  info.example = {{"id", "zoh"}, {"type", "ZeroOrderHold"}, {"sample_time", 0.1}};
  info.create = [](const Params& p) { return std::make_unique<ZeroOrderHold>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
