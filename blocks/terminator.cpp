// Terminator: consumes a signal that nothing else uses.
#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Terminator final : public Block, public NoUpdate {
 public:
  explicit Terminator(const Params&) { addInput("u"); }
  bool feedthrough(int, int) const override { return false; }
  void output(const StepContext&) override {}
};

}  // namespace

void registerTerminator(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Terminator";
  info.category = "routing";
  info.doc = "Ends a signal that is not used elsewhere, so that an unconnected output is explicit. "
             "Accepts any width.";
  info.params = {};
  info.inputs = {{"u", -1, "any signal"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "none (no outputs)";
  info.states = "none";
  info.example = {{"id", "unused"}, {"type", "Terminator"}};
  info.create = [](const Params& p) { return std::make_unique<Terminator>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
