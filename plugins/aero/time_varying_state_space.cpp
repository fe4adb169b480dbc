// TimeVaryingStateSpace (the A/C of Figure 4-2, eq 4-1 and 4-3): dx/dt = A(t) x + B(t) u,
// y = C x, with A and B arriving as signals (row-major) from a gain scheduler and C constant.
#include <string>

#include "kernels/airframe.hpp"
#include "superblock/sdk.hpp"

namespace superblock::aero {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class TimeVaryingStateSpace final : public Block, public NoUpdate, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<TimeVaryingStateSpace>(
               "TimeVaryingStateSpace", "aero",
               "Linear state-space system whose A and B matrices are input signals (row-major, for "
               "instance from a GainScheduler): dx/dt = A(t) x + B(t) u, y = C x, x(0) = x0. This is the "
               "thesis A/C (Figure 4-2, eq 4-1) with state (theta, u, alpha, q) in (deg, ft/s, deg, deg/s), "
               "inputs (elevator, flaperon) in deg and C = [[1,0,-1,0],[0,0,0,1]] giving gamma = theta - "
               "alpha and q (eq 4-3). The number of states n is the number of columns of C; m follows from "
               "u or B.")
        .param("C", &TimeVaryingStateSpace::C_, required, "constant output matrix (outputs x states)")
        .param("x0", &TimeVaryingStateSpace::x0_, 0.0, "initial state (scalar or one per state)")
        .input("u", "inputs (m)")
        .input("A", "state matrix, row-major (n*n)")
        .width("n*n, n = columns of C", [](const TimeVaryingStateSpace& b) { return b.n_ * b.n_; })
        .input("B", "input matrix, row-major (n*m)")
        .output("y", "C x (rows of C)")
        .width("rows of C", [](const TimeVaryingStateSpace& b) { return b.C_.rows(); })
        .output("x", "the state vector (n)")
        .width("n = columns of C", [](const TimeVaryingStateSpace& b) { return b.n_; })
        .feedthrough(none)
        .continuousStates("n = columns of C", [](const TimeVaryingStateSpace& b) { return b.n_; })
        .sampleTime(SampleTimeRule::Continuous)
        .example(R"({"id": "airframe", "params": {"C": [[1, 0, -1, 0], [0, 0, 0, 1]]}})");
  }

  void setup(const Params& p) {
    n_ = static_cast<int>(C_.cols());
    if (C_.size() == 0) p.fail("C", "C is empty; give the output matrix (rows = outputs, columns = states)");
    if (!C_.allFinite()) p.fail("C", "C must be finite");
    if (x0_.size() != 1 && x0_.size() != n_)
      p.fail("x0", "x0 has " + std::to_string(x0_.size()) + " elements; C has " + std::to_string(n_) +
                       " columns (states): give a scalar or one value per state");
    x0_ = broadcast(x0_, n_);
  }

  void inferWidths(Widths& w) override {
    Block::inferWidths(w);
    if (w.in(0) >= 0) {
      m_ = w.in(0);
      requireIn(w, 2, n_ * m_, where(), "B",
                "B is n x m row-major with n = " + std::to_string(n_) + " states and m = " + std::to_string(m_) +
                    " inputs");
    } else if (w.in(2) >= 0) {
      if (w.in(2) % n_ != 0)
        widthError(where(),
                   "input 'B' has width " + std::to_string(w.in(2)) + ", not a multiple of the " + std::to_string(n_) +
                       " states",
                   2);
      m_ = w.in(2) / n_;
      requireIn(w, 0, m_, where(), "u", "B has " + std::to_string(m_) + " columns");
    }
  }

  void initialize(const InitContext&) override {
    x() = x0_;
    // The thesis A/C (4 states, 2 surfaces, 2 outputs) has kernels of its size (kernels/airframe.hpp);
    // other sizes use Eigen's dynamic products, with the same sums in the same order.
    fixed_ = n_ == 4 && m_ == 2 && C_.rows() == 2;
  }

  template <class L>
  void outputLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbaero::airframeOutput42), l.numbers(C_.data(), 8), l.states(), l.outputs(0), l.outputs(1));
  }
  template <class L>
  void derivativesLaw(L& l) {
    l.call(SUPERBLOCK_KERNEL(sbaero::airframeDerivatives42), l.inputs(1), l.inputs(2), l.inputs(0), l.states(),
           l.derivatives());
  }
  bool writeCode(Method m, CodeWriter& w) override {
    if (!fixed_ || m == Method::Update) return false;
    if (m == Method::Output) outputLaw(w);
    else derivativesLaw(w);
    return true;
  }

  void output(const StepContext& ctx) override {
    if (fixed_) {
      Interpreter l(*this, ctx);
      return outputLaw(l);
    }
    multiply(out(0), C_, x());
    out(1) = x();
  }

  void derivatives(const StepContext& ctx) override {
    if (fixed_) {
      Interpreter l(*this, ctx);
      return derivativesLaw(l);
    }
    const Eigen::Map<const RowMajor> A(inData(1), n_, n_);
    const Eigen::Map<const RowMajor> B(inData(2), n_, m_);
    multiply(dx(), A, x());
    multiplyAdd(dx(), B, in(0));
  }

 private:
  Eigen::MatrixXd C_;
  Eigen::VectorXd x0_;  // as given, then one value per state
  int n_ = 0, m_ = 0;
  bool fixed_ = false;
};
SUPERBLOCK_BLOCK(TimeVaryingStateSpace);

}  // namespace
}  // namespace superblock::aero
