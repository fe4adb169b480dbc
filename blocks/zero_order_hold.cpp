// ZeroOrderHold: y = u sampled at the hits, held in between.
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class ZeroOrderHold final : public Block, public NoUpdate {
 public:
  static auto declare() {
    return Declaration<ZeroOrderHold>("ZeroOrderHold", "discrete",
                                      "Samples its input at each hit and holds the value until the next hit (a "
                                      "staircase).")
        .input("u", "input")
        .output("y", "u at the latest hit").sameWidthAs("u")
        .feedthrough("y", "u")
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "zoh", "sample_time": 0.1})");
  }
  void output(const StepContext&) override { out(0) = in(0); }
};
SUPERBLOCK_BLOCK(ZeroOrderHold);

}  // namespace
}  // namespace superblock::stdblocks
