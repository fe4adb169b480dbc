// Gain: y = K u, K a scalar (elementwise) or an r x c matrix.
#include "block_util.hpp"
#include "std_blocks.hpp"
#include "superblock/sdk/small_product.hpp"

namespace superblock::stdblocks {
namespace {

class Gain final : public Block, public Memoryless, public GeneratesCode {
 public:
  explicit Gain(const Params& p) : K_(p.matrix("K")), where_(p.blockLocation()) {
    scalar_ = K_.rows() == 1 && K_.cols() == 1;
    if (K_.size() == 0) p.fail("K", "K is empty");
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    if (scalar_) {
      sameWidth(w, 0, 0, -1, where_, "u", "y", "a scalar K keeps the width");
      return;
    }
    const std::string why = "K is " + shape(K_);
    requireIn(w, 0, static_cast<int>(K_.cols()), where_, "u", why + ", so u needs " + std::to_string(K_.cols()) + " elements",
              rounds_.settled());
    requireOut(w, 0, static_cast<int>(K_.rows()), where_, "y", why + ", so y has " + std::to_string(K_.rows()) + " elements");
  }

  void initialize(const InitContext&) override {
    one_ = scalar_ && outputWidth(0) == 1;
    k_ = K_(0, 0), u_ = inData(0), y_ = outData(0);
  }

  // A scalar K: y_i = K u_i (a matrix K is called: its products are Eigen's).
  bool writeCode(Method m, CodeWriter& w) override {
    if (m != Method::Output || !scalar_) return false;
    const std::string k = w.number(K_(0, 0));
    for (int i = 0; i < outputWidth(0); ++i) w.line(w.out(0, i) + " = " + k + " * " + w.in(0, i) + ";");
    return true;
  }

  void output(const StepContext&) override {
    if (one_) {  // the common case: no Eigen expression for one element, pointers cached
      *y_ = k_ * *u_;
      return;
    }
    Eigen::Map<Eigen::VectorXd> y = out(0);
    if (scalar_) y = K_(0, 0) * in(0);
    else multiply(y, K_, in(0));
  }

 private:
  Eigen::MatrixXd K_;
  Location where_;
  InferRounds rounds_;
  bool scalar_ = true;
  bool one_ = false;
  double k_ = 0.0;
  const double* u_ = nullptr;
  double* y_ = nullptr;
};

}  // namespace

void registerGain(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Gain";
  info.category = "math";
  info.doc = "Multiplies its input by K. A scalar K scales every element (y has the width of u); "
             "an r x c matrix K needs an input of width c and gives an output of width r.";
  info.params = {param("K", ParamKind::Matrix, nullptr, "", "gain: a scalar, or a matrix [[row], ...]")};
  info.inputs = {{"u", -1, "input (width c for an r x c K)"}};
  info.outputs = {{"y", -1, "K u (width r for an r x c K)"}};
  info.sample_time = SampleTimeRule::Inherited;
  info.feedthrough = "y from u";
  info.states = "none";
  info.example = {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", nlohmann::json::parse("[[1, 0, 2], [0, 1, 0]]")}}}};
  info.create = [](const Params& p) { return std::make_unique<Gain>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
