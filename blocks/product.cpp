// Product: elementwise product and quotient of the inputs, ops like "*/".
#include "elementwise.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Product final : public Block, public Memoryless {
 public:
  explicit Product(const Params& p) : where_(p.blockLocation()) {
    const std::string& ops = p.string("ops");
    if (ops.empty()) p.fail("ops", "ops is empty; give one '*' or '/' per input, e.g. \"*/\"");
    for (std::size_t k = 0; k < ops.size(); ++k) {
      if (ops[k] != '*' && ops[k] != '/')
        p.fail("ops", "ops \"" + ops + "\": character '" + std::string(1, ops[k]) + "' at position " +
                          std::to_string(k + 1) + " is not '*' or '/'");
      divide_.push_back(ops[k] == '/');
      addInput("u" + std::to_string(k + 1));
    }
    addOutput("y");
  }

  void inferWidths(Widths& w) override { broadcastWidths(w, where_); }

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
  Location where_;
  std::vector<char> divide_;
};

}  // namespace

void registerProduct(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Product";
  info.category = "math";
  info.doc = "Multiplies and divides its inputs elementwise: one input u1..un per character of ops "
             "('*' multiplies, '/' divides; a leading '/' gives the reciprocal). Inputs have one "
             "common width, or width 1 (broadcast). Division by zero gives Inf, which stops the run "
             "as a numerical error.";
  info.params = {param("ops", ParamKind::String, "**", "", "one '*' or '/' per input, e.g. \"*/\"")};
  info.inputs = {{"u1..un", -1, "one input per op"}};
  info.outputs = {{"y", -1, "elementwise product/quotient (width of the widest input)"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "y from every input";
  info.states = "none";
  info.example = {{"id", "ratio"}, {"type", "Product"}, {"params", {{"ops", "*/"}}}};
  info.create = [](const Params& p) { return std::make_unique<Product>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
