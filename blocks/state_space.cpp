// StateSpace: dx/dt = A x + B u, y = C x + D u.
#include "state_space.hpp"

namespace superblock::stdblocks {

Declaration<StateSpace> StateSpace::declare() {
  return declareSystem(Declaration<StateSpace>(
                           "StateSpace", "continuous",
                           "A continuous linear system dx/dt = A x + B u, y = C x + D u, x(0) = x0. A is n x n, B "
                           "n x m, C p x n, D p x m (or 0); u has width m, y width p. Direct feedthrough only "
                           "when D has a nonzero element."),
                       "state matrix, n x n")
      .continuousStates("n = rows of A", [](const StateSpace& b) { return b.states(); })
      .sampleTime(SampleTimeRule::Continuous)
      .example(R"({"id": "plant", "params": {"A": [[0, 1], [-16, -5.6]], "B": [[0], [16]], "C": [[1, 0]]}})");
}

void StateSpace::prepare() {
  n_ = m_.A.rows(), m_in_ = m_.B.cols(), p_out_ = m_.C.rows();
  small_ = (n_ == 1 && m_in_ == 1 && p_out_ == 1) ||
           (n_ >= 2 && n_ <= 4 && m_in_ >= 1 && m_in_ <= 2 && p_out_ >= 1 && p_out_ <= 2);
  Ar_ = m_.A, Br_ = m_.B, Cr_ = m_.C;
  if (feedthrough_) Dr_ = m_.D;
}

void StateSpace::output(const StepContext& ctx) {
  if (small_) return LawBlock::output(ctx);
  Eigen::Map<Eigen::VectorXd> y = out(0);
  if (n_ > 0) multiply(y, Cr_, x());
  else y.setZero();
  if (feedthrough_) multiplyAdd(y, Dr_, in(0));
}

void StateSpace::derivatives(const StepContext& ctx) {
  if (small_) return LawBlock::derivatives(ctx);
  multiply(dx(), Ar_, x());
  multiplyAdd(dx(), Br_, in(0));
}

SUPERBLOCK_BLOCK(StateSpace);

}  // namespace superblock::stdblocks
