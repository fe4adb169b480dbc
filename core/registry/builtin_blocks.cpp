// The structural block types of the core: SuperBlock, Inport and Outport. compile() flattens them:
// inside a sub-diagram Inport/Outport are aliases of the superblock's ports and never run; only at
// the root do they become blocks (a zero source and a sink, the ends of a linearization).
#include "superblock/host/limits.hpp"
#include "superblock/host/registry.hpp"

namespace superblock {
namespace {

constexpr const char* kWidthDoc = "signal width; -1 infers it from the connected blocks";

void checkWidth(const Params& p, long width) {
  if (width == 0 || width < -1) p.fail("width", "width must be a positive integer, or -1 to infer it");
  if (width > limits::kMaxWidth)
    p.fail("width", "width " + std::to_string(width) + " is above the limit of " + std::to_string(limits::kMaxWidth) +
                        " elements of one signal");
}

class RootInport final : public Block {
 public:
  static auto declare() {
    return Declaration<RootInport>(
               "Inport", "structure",
               "An input of the enclosing SuperBlock: inside the sub-diagram its output y is the signal "
               "connected to the superblock port named by this block's id (a pure alias, nothing is "
               "copied). At the root of a diagram it is a zero source of its width, the input used by "
               "linearization.")
        .param("width", &RootInport::width_, -1, kWidthDoc)
        .output("y", "the superblock input").width("the width parameter", [](const RootInport& b) { return b.width_; })
        .feedthrough(none)
        .sampleTime(SampleTimeRule::Source)
        .example(R"({"id": "u", "params": {"width": 2}})");
  }
  void setup(const Params& p) { checkWidth(p, width_); }
  // Storage is zeroed by Model::initialize(); writing nothing keeps the value a linearization
  // may have placed in the signal.
  void output(const StepContext&) override {}

 private:
  int width_ = -1;
};

class RootOutport final : public Block {
 public:
  static auto declare() {
    return Declaration<RootOutport>(
               "Outport", "structure",
               "An output of the enclosing SuperBlock: the superblock port named by this block's id is "
               "the signal connected to input u (a pure alias). At the root of a diagram it is a sink, "
               "the output used by linearization.")
        .param("width", &RootOutport::width_, -1, kWidthDoc)
        .param("initial", &RootOutport::initial_, 0.0,
               "inside an enabled or triggered superblock: the output before its first run (scalar or per element)")
        .param("when_disabled", &RootOutport::when_disabled_, "held",
               "inside an enabled superblock: \"held\" keeps the last value while disabled, \"reset\" outputs initial")
        .choices({"held", "reset"})
        .input("u", "the value leaving the sub-diagram").width("the width parameter", [](const RootOutport& b) { return b.width_; })
        .feedthrough(none)
        .example(R"({"id": "y", "params": {"width": 1}})");
  }
  void setup(const Params& p) { checkWidth(p, width_); }
  void output(const StepContext&) override {}

 private:
  int width_ = -1;
  Eigen::VectorXd initial_;
  std::string when_disabled_;
};

// Documentation only: compile() flattens a SuperBlock before any block is created.
class SuperBlock final : public Block {
 public:
  static auto declare() {
    return Declaration<SuperBlock>(
               "SuperBlock", "structure",
               "A block made of a sub-diagram (written inline or in its own file), flattened by the "
               "compiler. Its ports are the Inport and Outport blocks of the sub-diagram, named by their "
               "ids and ordered as they are written; the parent connects them as \"id.port\". Its params "
               "override the sub-diagram's variables, and its sample_time applies to the Discrete, "
               "Inherited and Source blocks inside that have none of their own.")
        .inputsFrom("<Inport ids>", "one input per Inport block of the sub-diagram", {})
        .outputsFrom("<Outport ids>", "one output per Outport block of the sub-diagram", {})
        .example(R"({"id": "ctrl", "diagram": "controller.json", "params": {"K": 2.0}, "sample_time": 0.01})");
  }
  void output(const StepContext&) override {}
};

}  // namespace

void registerBuiltinBlocks(Registry& registry) {
  registry.add<RootInport>();
  registry.add<RootOutport>();
  BlockTypeInfo super = describe(detail::declareType<SuperBlock>());
  super.feedthrough = "as the blocks inside (the loop check sees through it)";
  super.states = "those of the blocks inside";
  super.create = [](const Params&) -> std::unique_ptr<Block> {
    throw Error(ErrorCode::Internal, {}, "SuperBlock is structural; compile() flattens it");
  };
  registry.add(std::move(super));
}

}  // namespace superblock
