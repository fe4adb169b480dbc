// Switch: y = u1 when control >= threshold, else u2.
#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Switch final : public Block, public Memoryless, public GeneratesCode {
 public:
  explicit Switch(const Params& p) : threshold_(p.scalar("threshold")), where_(p.blockLocation()) {
    addInput("u1");
    addInput("control", 1);
    addInput("u2");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    const bool settled = rounds_.settled();
    requireIn(w, 1, 1, where_, "control", "the control input is a scalar", settled);
    const int a = w.in(0), b = w.in(2), y = w.out(0);
    if (a >= 0 && b >= 0 && a != b)
      widthError(where_, "input 'u1' has width " + std::to_string(a) + " but 'u2' has width " + std::to_string(b) +
                             "; they must be equal");
    const int n = a >= 0 ? a : b >= 0 ? b : y;
    if (n < 0) return;
    requireIn(w, 0, n, where_, "u1", "u1, u2 and y have one width");
    requireIn(w, 2, n, where_, "u2", "u1, u2 and y have one width");
    requireOut(w, 0, n, where_, "y", "u1, u2 and y have one width");
  }

  void output(const StepContext&) override { out(0) = inData(1)[0] >= threshold_ ? in(0) : in(2); }
  bool writeCode(Method m, CodeWriter& w) override {
    if (m != Method::Output) return false;
    const std::string on = w.local();
    w.line("const bool " + on + " = " + w.in(1, 0) + " >= " + w.number(threshold_) + ";");
    for (int i = 0; i < outputWidth(0); ++i)
      w.line(w.out(0, i) + " = " + on + " ? " + w.in(0, i) + " : " + w.in(2, i) + ";");
    return true;
  }

 private:
  double threshold_;
  Location where_;
  InferRounds rounds_;
};

}  // namespace

void registerSwitch(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Switch";
  info.category = "routing";
  info.doc = "Passes u1 when the scalar control input is >= threshold, else u2. u1, u2 and y have "
             "one width. The choice is made at every evaluation (no hysteresis).";
  info.params = {param("threshold", ParamKind::Scalar, 0.0, "", "u1 is selected when control >= threshold")};
  info.inputs = {{"u1", -1, "selected when control >= threshold"},
                 {"control", 1, "scalar selector"},
                 {"u2", -1, "selected when control < threshold"}};
  info.outputs = {{"y", -1, "u1 or u2"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "y from u1, control and u2";
  info.states = "none";
  info.example = {{"id", "sel"}, {"type", "Switch"}, {"params", {{"threshold", 0.5}}}};
  info.create = [](const Params& p) { return std::make_unique<Switch>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
