// StateSpace: dx/dt = A x + B u, y = C x + D u.
#include <string>
#include <vector>

#include "state_space_model.hpp"
#include "std_blocks.hpp"
#include "superblock/sdk/small_product.hpp"

namespace superblock::stdblocks {
namespace {

class StateSpace final : public Block, public NoUpdate, public GeneratesCode {
 public:
  StateSpace(StateSpaceModel m, const Location& where) : m_(std::move(m)), where_(where) {
    feedthrough_ = m_.hasFeedthrough();
    addInput("u");
    addOutput("y");
  }

  void inferWidths(Widths& w) override {
    requireIn(w, 0, static_cast<int>(m_.B.cols()), where_, "u", "B is " + shape(m_.B) + " and D is " + shape(m_.D),
              rounds_.settled());
    requireOut(w, 0, static_cast<int>(m_.C.rows()), where_, "y", "C is " + shape(m_.C) + " and D is " + shape(m_.D));
  }
  bool feedthrough(int, int) const override { return feedthrough_; }
  int continuousStates() const override { return static_cast<int>(m_.A.rows()); }
  void initialize(const InitContext&) override {
    x() = m_.x0;
    xs_ = m_.A.rows() > 0 ? x().data() : nullptr;
    dxs_ = m_.A.rows() > 0 ? dx().data() : nullptr;
    const int n = static_cast<int>(m_.A.rows()), mi = static_cast<int>(m_.B.cols());
    const int p = static_cast<int>(m_.C.rows());
    kernels_ = pick(n, mi, p);
    if (n == 1 && mi == 1 && p == 1)
      a_ = m_.A(0, 0), b_ = m_.B(0, 0), c_ = m_.C(0, 0), d_ = feedthrough_ ? m_.D(0, 0) : 0.0;
    Ar_ = m_.A, Br_ = m_.B, Cr_ = m_.C;
    if (feedthrough_) Dr_ = m_.D;
  }

  // The scalar and fixed-size kernels as statements, with their sums in their order; the dynamic
  // ones are called. Each element of a product is one row's sum (rowDot), then dx = (A x) + (B u)
  // and y = (C x) + (D u) element by element, as the kernels assign and then add (first-order
  // SISO: a x + b u and c x + d u). Every term is kept, zeros too (0 * inf is NaN).
  bool writeCode(Method m, CodeWriter& w) override {
    if (kernels_.output == &StateSpace::outputDynamic) return false;
    const int n = static_cast<int>(Ar_.rows()), mi = static_cast<int>(Br_.cols()), p = static_cast<int>(Cr_.rows());
    auto row = [&](const RowMajor& M, int i, int width, auto&& operand) {
      std::vector<std::string> terms;
      for (int j = 0; j < width; ++j) terms.push_back("(" + w.number(M(i, j)) + " * " + operand(j) + ")");
      return rowDot(terms);
    };
    auto state = [&](int j) { return w.x(j); };
    auto input = [&](int j) { return w.in(0, j); };
    if (m == Method::Output) {
      for (int i = 0; i < p; ++i) {
        const std::string cx = row(Cr_, i, n, state);
        w.line(w.out(0, i) + " = " + (feedthrough_ ? "(" + cx + ") + (" + row(Dr_, i, mi, input) + ")" : cx) + ";");
      }
      return true;
    }
    if (m != Method::Derivatives) return false;
    for (int i = 0; i < n; ++i)
      w.line(w.dx(i) + " = (" + row(Ar_, i, n, state) + ") + (" + row(Br_, i, mi, input) + ");");
    return true;
  }

  void output(const StepContext&) override { (this->*kernels_.output)(); }
  void derivatives(const StepContext&) override { (this->*kernels_.derivatives)(); }

 private:
  // Kernels chosen once by size: first-order SISO (actuator lags, anti-aliasing filters) as
  // scalars; n <= 4 with m, p <= 2 (the thesis airframe, the peer plant) with fixed-size Eigen
  // maps that unroll; anything else with dynamic maps. Row-major copies of A, B, C, D keep the
  // same sums in the same order in the fixed and the dynamic kernels.
  struct Kernels {
    void (StateSpace::*output)();
    void (StateSpace::*derivatives)();
  };
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // R x C row-major (a column vector is stored the same either way; Eigen wants it ColMajor).
  template <int R, int C>
  using Fixed = Eigen::Matrix<double, R, C, (C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor>;

  template <int N, int M, int P>
  static constexpr Kernels fixedKernels() {
    return {&StateSpace::outputFixed<N, M, P>, &StateSpace::derivativesFixed<N, M, P>};
  }
  template <int N>
  static Kernels pickN(int m, int p) {
    if (m == 1) return p == 1 ? fixedKernels<N, 1, 1>() : fixedKernels<N, 1, 2>();
    return p == 1 ? fixedKernels<N, 2, 1>() : fixedKernels<N, 2, 2>();
  }
  static Kernels pick(int n, int m, int p) {
    if (n == 1 && m == 1 && p == 1) return {&StateSpace::outputScalar, &StateSpace::derivativesScalar};
    if (m <= 2 && p <= 2) {
      switch (n) {
        case 2: return pickN<2>(m, p);
        case 3: return pickN<3>(m, p);
        case 4: return pickN<4>(m, p);
        default: break;
      }
    }
    return {&StateSpace::outputDynamic, &StateSpace::derivativesDynamic};
  }

  // One element of a fixed-size row-major lazy product, summed as Eigen 3.4 reduces a row of 1 to 4
  // products with SSE2 (two lanes, no FMA): t0; t0 + t1; (t0 + t1) + t2 (a packet, then the
  // rest); (t0 + t2) + (t1 + t3) (two packets added lane-wise, then the lanes). The bit-for-bit
  // test of every size (tests/engine/test_accelerate.cpp) fails if Eigen sums otherwise.
  static std::string rowDot(const std::vector<std::string>& t) {
    switch (t.size()) {
      case 1: return t[0];
      case 2: return t[0] + " + " + t[1];
      case 3: return "(" + t[0] + " + " + t[1] + ") + " + t[2];
      default: return "(" + t[0] + " + " + t[2] + ") + (" + t[1] + " + " + t[3] + ")";
    }
  }

  void outputScalar() { *outData(0) = feedthrough_ ? c_ * *xs_ + d_ * *inData(0) : c_ * *xs_; }
  void derivativesScalar() { *dxs_ = a_ * *xs_ + b_ * *inData(0); }

  template <int N, int M, int P>
  void outputFixed() {
    Eigen::Map<Eigen::Matrix<double, P, 1>> y(outData(0));
    y.noalias() = Eigen::Map<const Fixed<P, N>>(Cr_.data())
                      .lazyProduct(Eigen::Map<const Eigen::Matrix<double, N, 1>>(xs_));
    if (feedthrough_)
      y.noalias() += Eigen::Map<const Fixed<P, M>>(Dr_.data())
                         .lazyProduct(Eigen::Map<const Eigen::Matrix<double, M, 1>>(inData(0)));
  }
  template <int N, int M, int P>
  void derivativesFixed() {
    Eigen::Map<Eigen::Matrix<double, N, 1>> d(dxs_);
    d.noalias() = Eigen::Map<const Fixed<N, N>>(Ar_.data())
                      .lazyProduct(Eigen::Map<const Eigen::Matrix<double, N, 1>>(xs_));
    d.noalias() += Eigen::Map<const Fixed<N, M>>(Br_.data())
                       .lazyProduct(Eigen::Map<const Eigen::Matrix<double, M, 1>>(inData(0)));
  }

  void outputDynamic() {
    Eigen::Map<Eigen::VectorXd> y = out(0);
    if (m_.A.rows() > 0) multiply(y, Cr_, x());
    else y.setZero();
    if (feedthrough_) multiplyAdd(y, Dr_, in(0));
  }
  void derivativesDynamic() {
    multiply(dx(), Ar_, x());
    multiplyAdd(dx(), Br_, in(0));
  }

  StateSpaceModel m_;
  Location where_;
  InferRounds rounds_;
  bool feedthrough_ = false;
  Kernels kernels_{};
  RowMajor Ar_, Br_, Cr_, Dr_;
  double a_ = 0, b_ = 0, c_ = 0, d_ = 0;
  double* xs_ = nullptr;
  double* dxs_ = nullptr;
};

}  // namespace

std::unique_ptr<Block> makeContinuousStateSpace(StateSpaceModel m, const Location& where) {
  return std::make_unique<StateSpace>(std::move(m), where);
}

void registerStateSpace(Registry& registry) {
  BlockTypeInfo info;
  info.type = "StateSpace";
  info.category = "continuous";
  info.doc = "A continuous linear system dx/dt = A x + B u, y = C x + D u, x(0) = x0. A is n x n, "
             "B n x m, C p x n, D p x m (or 0); u has width m, y width p. Direct feedthrough only "
             "when D has a nonzero element.";
  info.params = {
      param("A", ParamKind::Matrix, nullptr, "", "state matrix, n x n"),
      param("B", ParamKind::Matrix, nullptr, "", "input matrix, n x m"),
      param("C", ParamKind::Matrix, nullptr, "", "output matrix, p x n"),
      param("D", ParamKind::Matrix, 0.0, "", "feedthrough matrix, p x m; 0 = zeros"),
      param("x0", ParamKind::Vector, 0.0, "", "initial state, n values; 0 = zeros"),
  };
  info.inputs = {{"u", -1, "input (width m = columns of B)"}};
  info.outputs = {{"y", -1, "output (width p = rows of C)"}};
  info.sample_time = SampleTimeRule::Continuous;
  info.feedthrough = "y from u when D != 0";
  info.states = "continuous: n = rows of A";
  info.example = {{"id", "plant"},
                  {"type", "StateSpace"},
                  {"params", {{"A", nlohmann::json::parse("[[0, 1], [-16, -5.6]]")},
                              {"B", nlohmann::json::parse("[[0], [16]]")},
                              {"C", nlohmann::json::parse("[[1, 0]]")}}}};
  info.create = [](const Params& p) { return makeContinuousStateSpace(readStateSpace(p), p.blockLocation()); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
