// Constant: y = value, computed once at t=0.
#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Constant final : public Block, public Memoryless {
 public:
  explicit Constant(const Params& p) : value_(p.vector("value")) {
    if (value_.size() == 0) p.fail("value", "value is empty; give a number or a vector");
    addOutput("y", static_cast<int>(value_.size()));
  }
  void output(const StepContext&) override { out(0) = value_; }

 private:
  Eigen::VectorXd value_;
};

}  // namespace

void registerConstant(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Constant";
  info.category = "sources";
  info.doc = "Outputs a constant scalar or vector. It is evaluated once at t=0 and never changes; "
             "the output width is the length of value.";
  info.params = {param("value", ParamKind::Vector, nullptr, "", "the constant output (scalar or vector)")};
  info.outputs = {{"y", -1, "value (width = length of value)"}};
  info.sample_time = SampleTimeRule::Constant;
  info.feedthrough = "none (no inputs)";
  info.states = "none";
  info.example = {{"id", "ref"}, {"type", "Constant"}, {"params", {{"value", nlohmann::json::array({1.0, 0.0})}}}};
  info.create = [](const Params& p) { return std::make_unique<Constant>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
