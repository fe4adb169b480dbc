// RateCanceller, the R/CANC block of the limited integrator (Figure 4-6): while the surface
// position is at a limit and the incoming rate pushes it outward, output the negated rate, to be
// added at the summing junction before the integrator, so the surface rate is zero and the
// position stops there until the rate reverses. Otherwise output zero.
#include <string>

#include "kernels/actuator.hpp"
#include "superblock/sdk.hpp"

namespace superblock::aero {
namespace {

class RateCanceller final : public Block, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<RateCanceller>(
               "RateCanceller", "aero",
               "The rate canceller R/CANC of the thesis limited integrator (Figure 4-6). Element by "
               "element: if position >= upper and rate > 0, or position <= lower and rate < 0, cancel = "
               "-rate, else 0. Added to the rate at the summing junction in front of an Integrator, it "
               "zeroes the surface rate and stops the position at the limit until the rate changes "
               "direction -- unlike a limiter after the integrator, which would leave a non-zero computed "
               "rate while the surface is stuck. The limits are inputs so they can be scheduled with the "
               "flight condition (Table 4-1). With a fixed-step solver the position may pass a limit by at "
               "most one step of travel (rate x step) before it stops. Every port has one element per "
               "surface.")
        .input("rate", "incoming surface rate (after the rate limiter)")
        .input("position", "surface position (the limited integrator's output)")
        .input("upper", "upper position limit")
        .input("lower", "lower position limit")
        .output("cancel", "-rate at a limit when the rate pushes outward, else 0")
        // The position arrives from an integrator (no feedthrough there), so no loop forms.
        .feedthrough("cancel", "")
        .metric("cancelling_steps", &RateCanceller::cancelling_, "major steps at which some element was being cancelled")
        .example(R"({"id": "rcanc"})");
  }

  void inferWidths(Widths& w) override {
    int n = -1;
    for (int i = 0; i < 4 && n < 0; ++i) n = w.in(i);
    if (n < 0) n = w.out(0);
    if (n < 0) return;
    for (int i = 0; i < 4; ++i)
      requireIn(w, i, n, where(), inputs()[i].name, "rate, position, limits and cancel have one element per surface");
    if (w.out(0) >= 0 && w.out(0) != n)
      widthError(where(), "output 'cancel' is used with width " + std::to_string(w.out(0)) +
                              " but the inputs have width " + std::to_string(n));
    w.setOut(0, n);
  }

  void initialize(const InitContext&) override {
    cancelling_ = 0;
    n_ = outputWidth(0);
  }

  template <class L>
  void outputLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbaero::rateCancel), l.inputs(0), l.inputs(1), l.inputs(2), l.inputs(3), l.outputs(0),
           l.constant(n_));
  }
  template <class L>
  void updateLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbaero::countCancelling), l.outputs(0), l.constant(n_), l.field(cancelling_));
  }
  bool writeCode(Method m, CodeWriter& w) override {
    if (m == Method::Output) outputLaw(w);
    else if (m == Method::Update) updateLaw(w);
    return m != Method::Derivatives;
  }
  void output(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    outputLaw(l);
  }
  void update(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    updateLaw(l);
  }

 private:
  long n_ = 0;
  long cancelling_ = 0;
};
SUPERBLOCK_BLOCK(RateCanceller);

}  // namespace
}  // namespace superblock::aero
