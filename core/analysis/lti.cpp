#include "superblock/host/analysis/lti.hpp"

#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "superblock/sdk/error.hpp"

namespace superblock::lti {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(ErrorCode::ParamValue, {}, "lti: " + what);
}

std::string shape(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void checkAB(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  if (A.rows() == 0 || A.rows() != A.cols())
    fail("A must be square and non-empty, got " + shape(A));
  if (B.rows() != A.rows())
    fail("B must have " + std::to_string(A.rows()) + " rows like A, got " + shape(B));
  if (!A.allFinite() || !B.allFinite()) fail("A and B must be finite");
}

void checkT(double T) {
  if (!(T > 0.0) || !std::isfinite(T)) fail("sample period T must be > 0, got " + std::to_string(T));
}

void checkC(const Eigen::MatrixXd& C, Eigen::Index n) {
  if (C.cols() != n) fail("C must have " + std::to_string(n) + " columns like A, got " + shape(C));
  if (!C.allFinite()) fail("C must be finite");
}

// exp([[A B][0 0]] T) into Phi, Psi. `aug` and `e` are (n+m) square scratch matrices.
template <class M, class DA, class DB>
void zoh(const DA& A, const DB& B, double T, M& aug, M& e, M& Phi, M& Psi) {
  const Eigen::Index n = A.rows(), m = B.cols();
  aug.setZero(n + m, n + m);
  aug.topLeftCorner(n, n) = A * T;
  aug.topRightCorner(n, m) = B * T;
  e = aug.exp();
  Phi = e.topLeftCorner(n, n);
  Psi = e.topRightCorner(n, m);
}

// Faddeev-LeVerrier on Phi: a[0..n] and B_i = C N_{i-1} Psi, i = 1..n. N and tmp are scratch.
template <class M, class DC, class Out>
void faddeev(const M& Phi, const M& Psi, const DC& C, M& N, M& tmp, double* a, Out&& storeB) {
  const Eigen::Index n = Phi.rows();
  a[0] = 1.0;
  N.setIdentity(n, n);  // N_0
  for (Eigen::Index k = 1; k <= n; ++k) {
    storeB(k, N);                          // B_k = C N_{k-1} Psi
    tmp.noalias() = Phi * N;               // Phi N_{k-1}
    a[k] = -tmp.trace() / double(k);
    N = tmp;
    N.diagonal().array() += a[k];          // N_k
  }
  (void)Psi;
  (void)C;
}

}  // namespace

Discrete c2d(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
  checkAB(A, B);
  checkT(T);
  Eigen::MatrixXd aug, e, Phi, Psi;
  zoh(A, B, T, aug, e, Phi, Psi);
  return {Phi, Psi};
}

Eigen::MatrixXd stepResponseMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& C, double T) {
  checkC(C, A.rows());
  return C * c2d(A, B, T).Psi;
}

Eigen::VectorXd characteristicPolynomial(const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols()) fail("characteristic polynomial of a non-square " + shape(M) + " matrix");
  const Eigen::Index n = M.rows();
  Eigen::VectorXd a(n + 1);
  Eigen::MatrixXd N, tmp;
  faddeev(M, M, M, N, tmp, a.data(), [](Eigen::Index, const Eigen::MatrixXd&) {});
  return a;
}

DifferenceEquation differenceEquation(const Discrete& d, const Eigen::MatrixXd& C) {
  const Eigen::Index n = d.Phi.rows();
  if (d.Phi.cols() != n || d.Psi.rows() != n) fail("Phi must be square with as many rows as Psi");
  checkC(C, n);
  const Eigen::Index p = C.rows();
  DifferenceEquation de;
  std::vector<double> a(n + 1);
  Eigen::MatrixXd N, tmp;
  faddeev(d.Phi, d.Psi, C, N, tmp, a.data(),
          [&](Eigen::Index, const Eigen::MatrixXd& Nk) { de.B.push_back(C * Nk * d.Psi); });
  for (Eigen::Index i = 1; i <= n; ++i) de.A.push_back(a[i] * Eigen::MatrixXd::Identity(p, p));
  return de;
}

DifferenceEquation differenceEquation(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      const Eigen::MatrixXd& C, double T) {
  checkC(C, A.rows());
  return differenceEquation(c2d(A, B, T), C);
}

DifferenceEquationWorkspace::DifferenceEquationWorkspace(int states, int inputs, int outputs)
    : n_(states), m_(inputs), p_(outputs) {
  if (states < 1 || inputs < 1 || outputs < 1 || states + inputs > kMaxDim || outputs > kMaxDim)
    fail("difference-equation workspace supports states + inputs <= " + std::to_string(kMaxDim) +
         " and outputs <= " + std::to_string(kMaxDim) + ", got " + std::to_string(states) +
         " states, " + std::to_string(inputs) + " inputs, " + std::to_string(outputs) + " outputs");
  aug_.setZero(n_ + m_, n_ + m_);
  exp_.setZero(n_ + m_, n_ + m_);
  Phi_.setZero(n_, n_);
  Psi_.setZero(n_, m_);
  N_.setZero(n_, n_);
  tmp_.setZero(n_, n_);
  for (int i = 0; i < n_; ++i) Bi_[i].setZero(p_, m_);
}

bool DifferenceEquationWorkspace::compute(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& B,
                                          const Eigen::Ref<const Eigen::MatrixXd>& C, double T) {
  if (!A.allFinite() || !B.allFinite() || !C.allFinite() || !(T > 0.0) || !std::isfinite(T)) return false;
  zoh(A, B, T, aug_, exp_, Phi_, Psi_);
  faddeev(Phi_, Psi_, C, N_, tmp_, a_, [&](Eigen::Index k, const Mat& Nk) {
    tmp_.noalias() = Nk * Psi_;  // n x m, then C (p x n) times it
    Bi_[k - 1].noalias() = C * tmp_.topLeftCorner(n_, m_);
  });
  return true;
}

}  // namespace superblock::lti
