// FirstOrderLag: y = K/(tau s + 1) u, one continuous state per element.
// The whole life of a block in a few lines: declare ports in the constructor, relate widths,
// say what feeds through, allocate in initialize(), and compute without allocating in the loop.
#include "superblock/host/block_type.hpp"
#include "superblock/host/registry.hpp"

namespace {

using superblock::Block;
using superblock::Params;

class FirstOrderLag final : public Block {
 public:
  explicit FirstOrderLag(const Params& p) : k_(p.scalar("K")), tau_(p.scalar("tau")), y0_(p.scalar("y0")) {
    if (!(tau_ > 0.0)) p.fail("tau", "expected a positive time constant, got " + std::to_string(tau_));
    addInput("u");
    addOutput("y");
  }

  void inferWidths(superblock::Widths& w) override {  // y has the width of u, either way round
    if (w.in(0) >= 0) w.setOut(0, w.in(0));
    if (w.out(0) >= 0) w.setIn(0, w.out(0));
  }
  bool feedthrough(int, int) const override { return false; }  // y depends on the state only
  int continuousStates() const override { return inputWidth(0); }
  void initialize(const superblock::InitContext&) override { x().setConstant(y0_); }

  void output(const superblock::StepContext&) override { out(0) = x(); }
  void derivatives(const superblock::StepContext&) override {
    dx() = (k_ * in(0) - x()) / tau_;
  }

 private:
  double k_, tau_, y0_;
};

}  // namespace

void registerFirstOrderLag(superblock::Registry& registry) {
  superblock::BlockTypeInfo info;
  info.type = "FirstOrderLag";
  info.category = "continuous";
  info.doc = "First-order lag K/(tau s + 1), elementwise. Example of a user plugin block.";
  info.params = {
      {"K", superblock::ParamKind::Scalar, 1.0, "", "static gain"},
      {"tau", superblock::ParamKind::Scalar, nullptr, "s", "time constant, > 0"},
      {"y0", superblock::ParamKind::Scalar, 0.0, "", "initial output"},
  };
  info.inputs = {{"u", -1, "input"}};
  info.outputs = {{"y", -1, "lagged output, width of u"}};
  info.sample_time = superblock::SampleTimeRule::Continuous;
  info.feedthrough = "none";
  info.states = "continuous: one per element of u";
  info.example = {{"id", "lag"}, {"type", "FirstOrderLag"}, {"params", {{"K", 2.0}, {"tau", 0.5}}}};
  info.create = [](const Params& p) { return std::make_unique<FirstOrderLag>(p); };
  registry.add(std::move(info));
}
