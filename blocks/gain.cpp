// Gain: y = K u, K a scalar (elementwise) or an r x c matrix.
#include "kernels/math.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Gain final : public Block, public Memoryless, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<Gain>("Gain", "math",
                             "Multiplies its input by K. A scalar K scales every element (y has the width of u); "
                             "an r x c matrix K needs an input of width c and gives an output of width r.")
        .param("K", &Gain::K_, required, "gain: a scalar, or a matrix [[row], ...]")
        .input("u", "input (width c for an r x c K)")
        .output("y", "K u (width r for an r x c K)")
        .feedthrough("y", "u")
        .example(R"({"id": "k", "params": {"K": [[1, 0, 2], [0, 1, 0]]}})");
  }

  void setup(const Params& p) {
    if (K_.size() == 0) p.fail("K", "K is empty");
    scalar_ = K_.rows() == 1 && K_.cols() == 1;
  }

  void inferWidths(Widths& w) override {
    if (scalar_) {
      sameWidth(w, 0, 0, -1, where(), "u", "y", "a scalar K keeps the width");
      return;
    }
    const std::string why = "K is " + shape(K_);
    requireIn(w, 0, static_cast<int>(K_.cols()), where(), "u", why + ", so u needs " + std::to_string(K_.cols()) + " elements",
              rounds_.settled());
    requireOut(w, 0, static_cast<int>(K_.rows()), where(), "y", why + ", so y has " + std::to_string(K_.rows()) + " elements");
  }

  void initialize(const InitContext&) override { n_ = outputWidth(0); }

  // A scalar K: y_i = K u_i (a matrix K is called: its products are Eigen's).
  template <class L>
  void law(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbstd::gain), l.number(K_(0, 0)), l.inputs(0), l.outputs(0), l.constant(n_));
  }
  bool writeCode(Method m, CodeWriter& w) override { return m == Method::Output && scalar_ && (law(w), true); }

  void output(const StepContext& ctx) override {
    if (scalar_) {
      Interpreter l(*this, ctx);
      law(l);
    } else {
      multiply(out(0), K_, in(0));
    }
  }

 private:
  Eigen::MatrixXd K_;
  InferRounds rounds_;
  bool scalar_ = true;
  long n_ = 0;
};
SUPERBLOCK_BLOCK(Gain);

}  // namespace
}  // namespace superblock::stdblocks
