// Sum: y = sum_k s_k u_k with signs s_k from a string like "+-+".
#include "elementwise.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class Sum final : public Block, public Memoryless, public GeneratesCode {
 public:
  explicit Sum(const Params& p) : where_(p.blockLocation()) {
    const std::string& signs = p.string("signs");
    if (signs.empty()) p.fail("signs", "signs is empty; give one '+' or '-' per input, e.g. \"+-\"");
    for (std::size_t k = 0; k < signs.size(); ++k) {
      if (signs[k] != '+' && signs[k] != '-')
        p.fail("signs", "signs \"" + signs + "\": character '" + std::string(1, signs[k]) + "' at position " +
                            std::to_string(k + 1) + " is not '+' or '-'");
      sign_.push_back(signs[k] == '+' ? 1.0 : -1.0);
      addInput("u" + std::to_string(k + 1));
    }
    addOutput("y");
  }

  void inferWidths(Widths& w) override { broadcastWidths(w, where_); }

  void initialize(const InitContext&) override {
    two_ = scalar2_ = false;
    if (sign_.size() != 2) return;
    two_ = true;
    sign0_ = sign_[0], sign1_ = sign_[1];
    u0_ = inData(0), u1_ = inData(1);
    y_ = outData(0);
    n_ = outputWidth(0);
    scalar2_ = n_ == 1;
    step0_ = inputWidth(0) == 1 ? 0 : 1, step1_ = inputWidth(1) == 1 ? 0 : 1;
  }

  // Every path of output() is acc = 0.0, then acc += sign_k u_k in input order, per element.
  bool writeCode(Method m, CodeWriter& w) override {
    if (m != Method::Output) return false;
    for (int i = 0; i < outputWidth(0); ++i) {
      std::string s = "{ double a = 0.0;";
      for (std::size_t k = 0; k < sign_.size(); ++k) {
        const int in = static_cast<int>(k);
        s += " a += " + w.number(sign_[k]) + " * " + w.in(in, inputWidth(in) == 1 ? 0 : i) + ";";
      }
      w.line(s + " " + w.out(0, i) + " = a; }");
    }
    return true;
  }

  void output(const StepContext&) override {
    if (scalar2_) {  // two scalar inputs (the error junctions): pointers cached before t=0
      double acc = 0.0;
      acc += sign0_ * *u0_;
      acc += sign1_ * *u1_;
      *y_ = acc;
      return;
    }
    if (two_) {  // two vector inputs (a scalar one is added to every element): cached pointers
      for (int i = 0; i < n_; ++i) {
        double acc = 0.0;
        acc += sign0_ * u0_[i * step0_];
        acc += sign1_ * u1_[i * step1_];
        y_[i] = acc;
      }
      return;
    }
    double* y = outData(0);
    const int n = outputWidth(0), m = static_cast<int>(sign_.size());
    if (n == 1) {  // scalar signals (one or three and more inputs): no width test per input
      double acc = 0.0;  // summed from 0.0 in input order, as below (same rounding, same -0)
      for (int k = 0; k < m; ++k) acc += sign_[k] * *inData(k);
      *y = acc;
      return;
    }
    for (int i = 0; i < n; ++i) {
      double acc = 0.0;
      for (int k = 0; k < m; ++k) acc += sign_[k] * inData(k)[inputWidth(k) == 1 ? 0 : i];
      y[i] = acc;
    }
  }

 private:
  Location where_;
  std::vector<double> sign_;
  double sign0_ = 0, sign1_ = 0;  // two inputs (error junctions): cached before t=0
  const double* u0_ = nullptr;
  const double* u1_ = nullptr;
  double* y_ = nullptr;
  int n_ = 0, step0_ = 0, step1_ = 0;
  bool two_ = false, scalar2_ = false;
};

}  // namespace

void registerSum(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Sum";
  info.category = "math";
  info.doc = "Adds and subtracts its inputs elementwise: one input u1..un per character of signs "
             "('+' or '-'). Inputs have one common width, or width 1 (a scalar added to every "
             "element).";
  info.params = {param("signs", ParamKind::String, "++", "", "one '+' or '-' per input, e.g. \"+-\"")};
  info.inputs = {{"u1..un", -1, "one input per sign"}};
  info.outputs = {{"y", -1, "signed sum (width of the widest input)"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "y from every input";
  info.states = "none";
  info.example = {{"id", "err"}, {"type", "Sum"}, {"params", {{"signs", "+-"}}}};
  info.create = [](const Params& p) { return std::make_unique<Sum>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
