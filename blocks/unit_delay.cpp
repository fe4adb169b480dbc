// UnitDelay: y(k) = x(k), x(k+1) = u(k).
#include "kernels/routing.hpp"
#include "law_block.hpp"

namespace superblock::stdblocks {
namespace {

class UnitDelay final : public LawBlock<UnitDelay> {
 public:
  static auto declare() {
    return Declaration<UnitDelay>("UnitDelay", "discrete",
                                  "Delays its input by one sample period: y(k) = u(k-1), y(0) = x0. The width is the "
                                  "length of x0 when x0 is written, else the width of u.")
        .param("x0", &UnitDelay::x0_, 0.0,
               "output until the first sample has passed; when omitted, zeros of the width of u")
        .input("u", "input")
        .output("y", "input of the previous hit")
        .feedthrough(none)
        .discreteStates("one per element", [](const UnitDelay& b) { return b.n_; })
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "z1", "sample_time": 0.01, "params": {"x0": 0.0}})");
  }

  void setup(const Params& p) {
    if (x0_.size() == 0) p.fail("x0", "x0 is empty; give a scalar or one value per element");
    // A written x0 fixes the width; the default 0 takes the width of u.
    fixed_ = p.given("x0") || x0_.size() > 1 ? static_cast<int>(x0_.size()) : -1;
  }

  void inferWidths(Widths& w) override {
    sameWidth(w, 0, 0, fixed_, where(), "u", "y", "x0 has " + std::to_string(fixed_) + (fixed_ == 1 ? " element" : " elements"),
              rounds_.settled());
    if (w.in(0) >= 0) n_ = w.in(0);
  }

  void initialize(const InitContext&) override {
    xd() = broadcast(x0_, n_);
    out(0) = xd();  // held until the first hit (a sample offset delays it)
  }

  template <class L>
  void outputLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::copy), l.dstates(), l.outputs(0), l.constant(n_));
  }
  template <class L>
  void updateLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::copy), l.inputs(0), l.dstates(), l.constant(n_));
  }

 private:
  Eigen::VectorXd x0_;
  InferRounds rounds_;
  int fixed_ = -1;
  int n_ = 0;
};
SUPERBLOCK_BLOCK(UnitDelay);

}  // namespace
}  // namespace superblock::stdblocks
