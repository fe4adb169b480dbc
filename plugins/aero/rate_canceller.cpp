// RateCanceller, the R/CANC block of the limited integrator (Figure 4-6): while the surface
// position is at a limit and the incoming rate pushes it outward, output the negated rate, to be
// added at the summing junction before the integrator, so the surface rate is zero and the
// position stops there until the rate reverses. Otherwise output zero.
#include <string>

#include "aero_blocks.hpp"
#include "aero_util.hpp"

namespace superblock::aero {
namespace {

class RateCanceller final : public Block, public GeneratesCode {
 public:
  explicit RateCanceller(const Params& p) : where_(p.blockLocation()) {
    addInput("rate", -1, "incoming surface rate");
    addInput("position", -1, "surface position (the limited integrator's output)");
    addInput("upper", -1, "upper position limit");
    addInput("lower", -1, "lower position limit");
    addOutput("cancel", -1, "-rate at a limit when the rate pushes outward, else 0");
  }

  void inferWidths(Widths& w) override {
    int n = -1;
    for (int i = 0; i < 4 && n < 0; ++i) n = w.in(i);
    if (n < 0) n = w.out(0);
    if (n < 0) return;
    const char* names[] = {"rate", "position", "upper", "lower"};
    for (int i = 0; i < 4; ++i)
      requireIn(w, i, n, where_, names[i], "rate, position, limits and cancel have one element per surface");
    if (w.out(0) >= 0 && w.out(0) != n)
      throw Error(ErrorCode::Width, where_,
                  "output 'cancel' is used with width " + std::to_string(w.out(0)) +
                      " but the inputs have width " + std::to_string(n));
    w.setOut(0, n);
  }

  // The position arrives from an integrator (no feedthrough there), so no loop forms.
  bool feedthrough(int, int) const override { return true; }

  void initialize(const InitContext&) override {
    cancelling_ = 0;
    rate_ = inData(0), pos_ = inData(1), up_ = inData(2), lo_ = inData(3);
    c_ = outData(0);
    n_ = outputWidth(0);
  }

  void output(const StepContext&) override {
    const double *rate = rate_, *pos = pos_, *up = up_, *lo = lo_;
    double* c = c_;
    const int n = n_;
    for (int i = 0; i < n; ++i) {
      const bool stop = (pos[i] >= up[i] && rate[i] > 0.0) || (pos[i] <= lo[i] && rate[i] < 0.0);
      c[i] = stop ? -rate[i] : 0.0;
    }
  }

  bool writeCode(Method m, CodeWriter& w) override {
    if (m == Method::Output) {
      for (int i = 0; i < n_; ++i) {
        const std::string rate = w.in(0, i), pos = w.in(1, i);
        w.line(w.out(0, i) + " = ((" + pos + " >= " + w.in(2, i) + " && " + rate + " > 0.0) || (" + pos +
               " <= " + w.in(3, i) + " && " + rate + " < 0.0)) ? -" + rate + " : 0.0;");
      }
      return true;
    }
    if (m != Method::Update) return false;
    std::string any = "false";
    for (int i = 0; i < n_; ++i) any += " || " + w.out(0, i) + " != 0.0";
    w.line("if (" + any + ") ++" + w.field(&cancelling_, "long") + ";");
    return true;
  }

  void update(const StepContext&) override {
    const double* c = outData(0);
    for (int i = 0; i < outputWidth(0); ++i)
      if (c[i] != 0.0) {
        ++cancelling_;
        break;
      }
  }

  nlohmann::json metrics() const override { return {{"cancelling_steps", cancelling_}}; }

 private:
  const double *rate_ = nullptr, *pos_ = nullptr, *up_ = nullptr, *lo_ = nullptr;  // cached before t=0
  double* c_ = nullptr;
  int n_ = 0;
  Location where_;
  long cancelling_ = 0;
};

}  // namespace

void registerRateCanceller(Registry& registry) {
  BlockTypeInfo info;
  info.type = "RateCanceller";
  info.category = "aero";
  info.doc =
      "The rate canceller R/CANC of the thesis limited integrator (Figure 4-6). Element by "
      "element: if position >= upper and rate > 0, or position <= lower and rate < 0, cancel = "
      "-rate, else 0. Added to the rate at the summing junction in front of an Integrator, it "
      "zeroes the surface rate and stops the position at the limit until the rate changes "
      "direction -- unlike a limiter after the integrator, which would leave a non-zero computed "
      "rate while the surface is stuck. The limits are inputs so they can be scheduled with the "
      "flight condition (Table 4-1). With a fixed-step solver the position may pass a limit by at "
      "most one step of travel (rate x step) before it stops.";
  info.inputs = {{"rate", -1, "incoming surface rate (after the rate limiter)"},
                 {"position", -1, "surface position"},
                 {"upper", -1, "upper position limit"},
                 {"lower", -1, "lower position limit"}};
  info.outputs = {{"cancel", -1, "rate correction, same width as the inputs"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "cancel from every input";
  info.states = "none";
  info.metrics = {{"cancelling_steps", "major steps at which some element was being cancelled"}};
  info.example = {{"id", "rcanc"}, {"type", "RateCanceller"}};
  info.create = [](const Params& p) { return std::make_unique<RateCanceller>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::aero
