// TimeVaryingStateSpace (the A/C of Figure 4-2, eq 4-1 and 4-3): dx/dt = A(t) x + B(t) u,
// y = C x, with A and B arriving as signals (row-major) from a gain scheduler and C constant.
#include <string>

#include "aero_blocks.hpp"
#include "aero_util.hpp"
#include "superblock/sdk/small_product.hpp"
#include "superblock/sdk/codegen.hpp"
#include "superblock/sdk/step_hints.hpp"

namespace superblock::aero {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class TimeVaryingStateSpace final : public Block, public StepHints, public GeneratesCode {
 public:
  explicit TimeVaryingStateSpace(const Params& p)
      : C_(p.matrix("C")), where_(p.blockLocation()) {
    n_ = static_cast<int>(C_.cols());
    if (C_.size() == 0) p.fail("C", "C is empty; give the output matrix (rows = outputs, columns = states)");
    if (!C_.allFinite()) p.fail("C", "C must be finite");
    const Eigen::VectorXd x0 = p.vector("x0");
    if (x0.size() != 1 && x0.size() != n_)
      p.fail("x0", "x0 has " + std::to_string(x0.size()) + " elements; C has " + std::to_string(n_) +
                       " columns (states): give a scalar or one value per state");
    x0_ = x0.size() == 1 ? Eigen::VectorXd::Constant(n_, x0(0)) : x0;
    addInput("u", -1, "inputs (m)");
    addInput("A", n_ * n_, "state matrix, row-major (n*n)");
    addInput("B", -1, "input matrix, row-major (n*m)");
    addOutput("y", static_cast<int>(C_.rows()), "outputs C x");
    addOutput("x", n_, "states");
  }

  void inferWidths(Widths& w) override {
    Block::inferWidths(w);
    if (w.in(0) >= 0) {
      m_ = w.in(0);
      requireIn(w, 2, n_ * m_, where_, "B",
                "B is n x m row-major with n = " + std::to_string(n_) + " states and m = " +
                    std::to_string(m_) + " inputs");
    } else if (w.in(2) >= 0) {
      if (w.in(2) % n_ != 0)
        throw Error(ErrorCode::Width, where_,
                    "input 'B' has width " + std::to_string(w.in(2)) + ", not a multiple of the " +
                        std::to_string(n_) + " states");
      m_ = w.in(2) / n_;
      requireIn(w, 0, m_, where_, "u", "B has " + std::to_string(m_) + " columns");
    }
  }

  bool feedthrough(int, int) const override { return false; }
  int continuousStates() const override { return n_; }

  void initialize(const InitContext&) override {
    x() = x0_;
    // The thesis A/C (4 states, 2 surfaces, 2 outputs) gets a fixed-size kernel: the product
    // unrolls, with the same sums in the same order as the dynamic one.
    fixed_ = n_ == 4 && m_ == 2 && C_.rows() == 2;
  }

  bool needsUpdate() const override { return false; }

  // The 4x2 kernels, in the order Eigen's fixed-size lazy products sum (SSE2, no FMA): y_i =
  // ((C_i0 x0 + C_i1 x1) + C_i2 x2) + C_i3 x3 (column-major C, vectorised over rows); dx_i =
  // (A_i0 x0 + A_i2 x2) + (A_i1 x1 + A_i3 x3) (row-major A, pairwise over two lanes), then
  // dx_i + (B_i0 u0 + B_i1 u1). tests/perf checks the accelerated flagship bit for bit.
  bool writeCode(Method m, CodeWriter& w) override {
    if (!fixed_) return false;
    if (m == Method::Output) {
      for (int i = 0; i < 2; ++i) {
        std::string s = "(" + w.number(C_(i, 0)) + " * " + w.x(0) + ")";
        for (int j = 1; j < 4; ++j) s = "(" + s + " + " + w.number(C_(i, j)) + " * " + w.x(j) + ")";
        w.line(w.out(0, i) + " = " + s + ";");
      }
      for (int k = 0; k < 4; ++k) w.line(w.out(1, k) + " = " + w.x(k) + ";");
      return true;
    }
    if (m != Method::Derivatives) return false;
    auto a = [&](int i, int j) { return "(" + w.in(1, 4 * i + j) + " * " + w.x(j) + ")"; };
    auto b = [&](int i, int j) { return "(" + w.in(2, 2 * i + j) + " * " + w.in(0, j) + ")"; };
    for (int i = 0; i < 4; ++i)
      w.line(w.dx(i) + " = ((" + a(i, 0) + " + " + a(i, 2) + ") + (" + a(i, 1) + " + " + a(i, 3) + ")) + (" +
             b(i, 0) + " + " + b(i, 1) + ");");
    return true;
  }

  void output(const StepContext&) override {
    if (fixed_) return outputFixed<4, 2>();
    multiply(out(0), C_, x());
    out(1) = x();
  }

  void derivatives(const StepContext&) override {
    if (fixed_) return derivativesFixed<4, 2>();
    const Eigen::Map<const RowMajor> A(inData(1), n_, n_);
    const Eigen::Map<const RowMajor> B(inData(2), n_, m_);
    multiply(dx(), A, x());
    multiplyAdd(dx(), B, in(0));
  }

 private:
  template <int N, int P>
  void outputFixed() {
    const Eigen::Map<const Eigen::Matrix<double, N, 1>> xs(x().data());
    Eigen::Map<Eigen::Matrix<double, P, 1>>(outData(0)).noalias() =
        C_.topLeftCorner<P, N>().lazyProduct(xs);
    Eigen::Map<Eigen::Matrix<double, N, 1>>(outData(1)) = xs;
  }

  template <int N, int M>
  void derivativesFixed() {
    const Eigen::Map<const Eigen::Matrix<double, N, N, Eigen::RowMajor>> A(inData(1));
    const Eigen::Map<const Eigen::Matrix<double, N, M, Eigen::RowMajor>> B(inData(2));
    const Eigen::Map<const Eigen::Matrix<double, N, 1>> xs(x().data());
    const Eigen::Map<const Eigen::Matrix<double, M, 1>> u(inData(0));
    Eigen::Map<Eigen::Matrix<double, N, 1>> d(dx().data());
    d.noalias() = A.lazyProduct(xs);
    d.noalias() += B.lazyProduct(u);
  }

  Eigen::MatrixXd C_;
  Eigen::VectorXd x0_;
  Location where_;
  int n_ = 0, m_ = 0;
  bool fixed_ = false;
};

}  // namespace

void registerTimeVaryingStateSpace(Registry& registry) {
  BlockTypeInfo info;
  info.type = "TimeVaryingStateSpace";
  info.category = "aero";
  info.doc =
      "Linear state-space system whose A and B matrices are input signals (row-major, for "
      "instance from a GainScheduler): dx/dt = A(t) x + B(t) u, y = C x, x(0) = x0. This is the "
      "thesis A/C "
      "(Figure 4-2, eq 4-1) with state (theta, u, alpha, q) in (deg, ft/s, deg, deg/s), inputs "
      "(elevator, flaperon) in deg and C = [[1,0,-1,0],[0,0,0,1]] giving gamma = theta - alpha and "
      "q (eq 4-3). The number of states n is the number of columns of C; m follows from u or B.";
  info.params = {
      param("C", ParamKind::Matrix, nullptr, "", "constant output matrix (outputs x states)"),
      param("x0", ParamKind::Vector, 0.0, "", "initial state (scalar or one per state)"),
  };
  info.inputs = {{"u", -1, "inputs (m)"},
                 {"A", -1, "state matrix, row-major (n*n)"},
                 {"B", -1, "input matrix, row-major (n*m)"}};
  info.outputs = {{"y", -1, "C x (rows of C)"}, {"x", -1, "the state vector (n)"}};
  info.sample_time = SampleTimeRule::Continuous;
  info.feedthrough = "none (y = C x)";
  info.states = "continuous: n = columns of C";
  info.example = {{"id", "airframe"},
                  {"type", "TimeVaryingStateSpace"},
                  {"params", {{"C", nlohmann::json::parse("[[1, 0, -1, 0], [0, 0, 0, 1]]")}}}};
  info.create = [](const Params& p) { return std::make_unique<TimeVaryingStateSpace>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::aero
