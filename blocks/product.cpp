// Product: elementwise product and quotient of the inputs, ops like "*/".
#include "elementwise.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class Product final : public Block, public Memoryless {
 public:
  static auto declare() {
    return Declaration<Product>("Product", "math",
                                "Multiplies and divides its inputs elementwise: one input u1..un per character of ops "
                                "('*' multiplies, '/' divides; a leading '/' gives the reciprocal). Inputs have one "
                                "common width, or width 1 (broadcast). Division by zero gives Inf, which stops the run "
                                "as a numerical error.")
        .param("ops", &Product::ops_, "**", "one '*' or '/' per input, e.g. \"*/\"")
        .inputs("u", "one input per op", [](const Product& b) { return b.divide_.size(); })
        .output("y", "elementwise product/quotient (width of the widest input)")
        .feedthrough("y", "u")
        .example(R"({"id": "ratio", "params": {"ops": "*/"}})");
  }

  void setup(const Params& p) {
    if (ops_.empty()) p.fail("ops", "ops is empty; give one '*' or '/' per input, e.g. \"*/\"");
    for (std::size_t k = 0; k < ops_.size(); ++k) {
      if (ops_[k] != '*' && ops_[k] != '/')
        p.fail("ops", "ops \"" + ops_ + "\": character '" + std::string(1, ops_[k]) + "' at position " +
                          std::to_string(k + 1) + " is not '*' or '/'");
      divide_.push_back(ops_[k] == '/');
    }
  }

  void inferWidths(Widths& w) override { broadcastWidths(w, where()); }

  void output(const StepContext&) override {
    double* y = outData(0);
    const int n = outputWidth(0), m = static_cast<int>(divide_.size());
    for (int i = 0; i < n; ++i) {
      double acc = 1.0;
      for (int k = 0; k < m; ++k) {
        const double u = inData(k)[inputWidth(k) == 1 ? 0 : i];
        acc = divide_[k] ? acc / u : acc * u;
      }
      y[i] = acc;
    }
  }

 private:
  std::string ops_;
  std::vector<char> divide_;
};
SUPERBLOCK_BLOCK(Product);

}  // namespace
}  // namespace superblock::stdblocks
