#include "state_space_model.hpp"

namespace superblock::stdblocks {

void LinearSystem::checkSystem(const Params& p) {
  StateSpaceModel m{std::move(A_), std::move(B_), std::move(C_), std::move(D_), std::move(x0_)};
  const Eigen::Index n = m.A.rows();
  if (n == 0 || m.A.cols() != n) p.fail("A", "A is " + shape(m.A) + "; it must be square");
  if (m.B.rows() != n)
    p.fail("B", "A is " + shape(m.A) + " but B has " + std::to_string(m.B.rows()) + " rows (B is " + shape(m.B) + ")");
  if (m.C.cols() != n)
    p.fail("C", "A is " + shape(m.A) + " but C has " + std::to_string(m.C.cols()) + " columns (C is " + shape(m.C) + ")");
  const Eigen::Index outs = m.C.rows(), ins = m.B.cols();
  if (m.D.size() == 1 && m.D(0, 0) == 0.0) {
    m.D = Eigen::MatrixXd::Zero(outs, ins);
  } else {
    if (m.D.rows() != outs)
      p.fail("D", "C is " + shape(m.C) + " but D has " + std::to_string(m.D.rows()) + " rows (D is " + shape(m.D) + ")");
    if (m.D.cols() != ins)
      p.fail("D", "B is " + shape(m.B) + " but D has " + std::to_string(m.D.cols()) + " columns (D is " + shape(m.D) + ")");
  }
  if (m.x0.size() == 1 && m.x0(0) == 0.0) {
    m.x0 = Eigen::VectorXd::Zero(n);
  } else if (m.x0.size() != n) {
    p.fail("x0", "A is " + shape(m.A) + " but x0 has " + std::to_string(m.x0.size()) + " elements; give " +
                     std::to_string(n) + " values (or 0)");
  }
  useSystem(std::move(m));
}

void LinearSystem::systemWidths(Widths& w, const Location& where) {
  requireIn(w, 0, static_cast<int>(m_.B.cols()), where, "u", "B is " + shape(m_.B) + " and D is " + shape(m_.D),
            rounds_.settled());
  requireOut(w, 0, static_cast<int>(m_.C.rows()), where, "y", "C is " + shape(m_.C) + " and D is " + shape(m_.D));
}

}  // namespace superblock::stdblocks
