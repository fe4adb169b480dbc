// Constant: y = value, computed once at t=0.
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Constant final : public Block, public Memoryless {
 public:
  static auto declare() {
    return Declaration<Constant>("Constant", "sources",
                                 "Outputs a constant scalar or vector. It is evaluated once at t=0 and never changes.")
        .param("value", &Constant::value_, required, "the constant output (scalar or vector)")
        .output("y", "value").width("length of value", [](const Constant& b) { return b.value_.size(); })
        .feedthrough(none)
        .sampleTime(SampleTimeRule::Constant)
        .example(R"({"id": "ref", "params": {"value": [1.0, 0.0]}})");
  }

  void setup(const Params& p) {
    if (value_.size() == 0) p.fail("value", "value is empty; give a number or a vector");
  }
  void output(const StepContext&) override { out(0) = value_; }

 private:
  Eigen::VectorXd value_;
};
SUPERBLOCK_BLOCK(Constant);

}  // namespace
}  // namespace superblock::stdblocks
