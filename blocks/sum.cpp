// Sum: y = sum_k s_k u_k with signs s_k from a string like "+-+".
#include "elementwise.hpp"
#include "kernels/math.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Sum final : public Block, public Memoryless, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<Sum>("Sum", "math",
                            "Adds and subtracts its inputs elementwise: one input u1..un per character of signs "
                            "('+' or '-'). Inputs have one common width, or width 1 (a scalar added to every "
                            "element).")
        .param("signs", &Sum::signs_, "++", "one '+' or '-' per input, e.g. \"+-\"")
        .inputs("u", "one input per sign", [](const Sum& b) { return b.sign_.size(); })
        .output("y", "signed sum (width of the widest input)")
        .feedthrough("y", "u")
        .example(R"({"id": "err", "params": {"signs": "+-"}})");
  }

  void setup(const Params& p) {
    if (signs_.empty()) p.fail("signs", "signs is empty; give one '+' or '-' per input, e.g. \"+-\"");
    for (std::size_t k = 0; k < signs_.size(); ++k) {
      if (signs_[k] != '+' && signs_[k] != '-')
        p.fail("signs", "signs \"" + signs_ + "\": character '" + std::string(1, signs_[k]) + "' at position " +
                            std::to_string(k + 1) + " is not '+' or '-'");
      sign_.push_back(signs_[k] == '+' ? 1.0 : -1.0);
    }
  }

  void inferWidths(Widths& w) override { broadcastWidths(w, where()); }

  void initialize(const InitContext&) override {
    width_.clear();
    for (int k = 0; k < static_cast<int>(sign_.size()); ++k) width_.push_back(inputWidth(k));
    n_ = outputWidth(0);
  }

  template <class L>
  void law(L& l) {
    const int m = static_cast<int>(sign_.size());
    l.call(SUPERBLOCK_KERNEL(sbstd::sum), l.numbers(sign_.data(), m), l.inputPointers(), l.constants(width_.data(), m),
           l.constant(m), l.outputs(0), l.constant(n_));
  }
  bool writeCode(Method m, CodeWriter& w) override { return m == Method::Output && (law(w), true); }
  void output(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    law(l);
  }

 private:
  std::string signs_;
  std::vector<double> sign_;
  std::vector<long> width_;
  long n_ = 0;
};
SUPERBLOCK_BLOCK(Sum);

}  // namespace
}  // namespace superblock::stdblocks
