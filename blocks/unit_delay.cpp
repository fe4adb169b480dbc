// UnitDelay: y(k) = x(k), x(k+1) = u(k).
#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class UnitDelay final : public Block, public GeneratesCode {
 public:
  explicit UnitDelay(const Params& p) : x0_(p.vector("x0")), where_(p.blockLocation()) {
    if (x0_.size() == 0) p.fail("x0", "x0 is empty; give a scalar or one value per element");
    // A written x0 fixes the width; the default 0 takes the width of u.
    fixed_ = p.given("x0") || x0_.size() > 1 ? static_cast<int>(x0_.size()) : -1;
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where_, "u", "y", "x0 has " + std::to_string(fixed_) + (fixed_ == 1 ? " element" : " elements"),
              rounds_.settled());
    if (w.in(0) >= 0) n_ = w.in(0);
  }
  bool feedthrough(int, int) const override { return false; }
  int discreteStates() const override { return n_; }
  void initialize(const InitContext&) override {
    xd() = broadcast(x0_, n_);
    out(0) = xd();  // held until the first hit (a sample offset delays it)
  }
  void output(const StepContext&) override { out(0) = xd(); }
  bool writeCode(Method m, CodeWriter& w) override {
    if (m == Method::Derivatives) return false;
    for (int i = 0; i < n_; ++i) w.line(m == Method::Output ? w.out(0, i) + " = " + w.xd(i) + ";" : w.xd(i) + " = " + w.in(0, i) + ";");
    return true;
  }
  void update(const StepContext&) override { xd() = in(0); }

 private:
  Eigen::VectorXd x0_;
  Location where_;
  InferRounds rounds_;
  int fixed_ = -1;
  int n_ = 0;
};

}  // namespace

void registerUnitDelay(Registry& registry) {
  BlockTypeInfo info;
  info.type = "UnitDelay";
  info.category = "discrete";
  info.doc = "Delays its input by one sample period: y(k) = u(k-1), y(0) = x0. The width is the "
             "length of x0 when x0 is written, else the width of u.";
  info.params = {param("x0", ParamKind::Vector, 0.0, "", "output until the first sample has passed; when omitted, zeros of the width of u")};
  info.inputs = {{"u", -1, "input"}};
  info.outputs = {{"y", -1, "input of the previous hit"}};
  info.sample_time = SampleTimeRule::Discrete;
  info.feedthrough = "none";
  info.states = "discrete: one per element";
  info.example = {{"id", "z1"}, {"type", "UnitDelay"}, {"sample_time", 0.01}, {"params", {{"x0", 0.0}}}};
  info.create = [](const Params& p) { return std::make_unique<UnitDelay>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
