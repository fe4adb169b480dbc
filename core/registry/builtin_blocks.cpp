// The structural block types of the core: SuperBlock, Inport and Outport. compile() flattens them:
// inside a sub-diagram Inport/Outport are aliases of the superblock's ports and never run; only at
// the root do they become blocks (a zero source and a sink, the ends of a linearization).
#include "superblock/host/registry.hpp"

namespace superblock {
namespace {

class RootInport final : public Block {
 public:
  explicit RootInport(const Params& p) {
    const long w = p.integer("width");
    if (w == 0 || w < -1) p.fail("width", "width must be a positive integer, or -1 to infer it");
    addOutput("y", static_cast<int>(w), "the superblock input (zero at the root)");
  }
  // Storage is zeroed by Model::initialize(); writing nothing keeps the value a linearization
  // may have placed in the signal.
  void output(const StepContext&) override {}
};

class RootOutport final : public Block {
 public:
  explicit RootOutport(const Params& p) {
    const long w = p.integer("width");
    if (w == 0 || w < -1) p.fail("width", "width must be a positive integer, or -1 to infer it");
    addInput("u", static_cast<int>(w), "the value leaving the diagram");
  }
  void output(const StepContext&) override {}
};

ParamSpec widthParam() {
  return {"width", ParamKind::Integer, -1, "",
          "signal width; -1 infers it from the connected blocks", {}};
}

}  // namespace

void registerBuiltinBlocks(Registry& registry) {
  {
    BlockTypeInfo info;
    info.type = "SuperBlock";
    info.category = "structure";
    info.doc =
        "A block made of a sub-diagram (written inline or in its own file), flattened by the "
        "compiler. Its ports are the Inport and Outport blocks of the sub-diagram, named by their "
        "ids and ordered as they are written; the parent connects them as \"id.port\". Its params "
        "override the sub-diagram's variables, and its sample_time applies to the Discrete, "
        "Inherited and Source blocks inside that have none of their own.";
    info.inputs = {{"<Inport ids>", -1, "one input per Inport block of the sub-diagram"}};
    info.outputs = {{"<Outport ids>", -1, "one output per Outport block of the sub-diagram"}};
    info.sample_time = SampleTimeRule::Inherited;
    info.feedthrough = "as the blocks inside (the loop check sees through it)";
    info.states = "those of the blocks inside";
    info.example = {{"id", "ctrl"},
                    {"type", "SuperBlock"},
                    {"diagram", "controller.json"},
                    {"params", {{"K", 2.0}}},
                    {"sample_time", 0.01}};
    info.create = [](const Params&) -> std::unique_ptr<Block> {
      throw Error(ErrorCode::Internal, {}, "SuperBlock is structural; compile() flattens it");
    };
    registry.add(std::move(info));
  }
  {
    BlockTypeInfo info;
    info.type = "Inport";
    info.category = "structure";
    info.doc =
        "An input of the enclosing SuperBlock: inside the sub-diagram its output y is the signal "
        "connected to the superblock port named by this block's id (a pure alias, nothing is "
        "copied). At the root of a diagram it is a zero source of its width, the input used by "
        "linearization.";
    info.params = {widthParam()};
    info.outputs = {{"y", -1, "the superblock input"}};
    info.sample_time = SampleTimeRule::Source;
    info.feedthrough = "none (no inputs)";
    info.states = "none";
    info.example = {{"id", "u"}, {"type", "Inport"}, {"params", {{"width", 2}}}};
    info.create = [](const Params& p) { return std::make_unique<RootInport>(p); };
    registry.add(std::move(info));
  }
  {
    BlockTypeInfo info;
    info.type = "Outport";
    info.category = "structure";
    info.doc =
        "An output of the enclosing SuperBlock: the superblock port named by this block's id is "
        "the signal connected to input u (a pure alias). At the root of a diagram it is a sink, "
        "the output used by linearization.";
    info.params = {widthParam()};
    info.inputs = {{"u", -1, "the value leaving the sub-diagram"}};
    info.sample_time = SampleTimeRule::Inherited;
    info.feedthrough = "none (no outputs)";
    info.states = "none";
    info.example = {{"id", "y"}, {"type", "Outport"}, {"params", {{"width", 1}}}};
    info.create = [](const Params& p) { return std::make_unique<RootOutport>(p); };
    registry.add(std::move(info));
  }
}

}  // namespace superblock
