// Plant properties for the Porter design checks of thesis 4.3.1 and the models of Appendix A.
#include "superblock/host/analysis/properties.hpp"

#include <algorithm>
#include <limits>

#include "superblock/host/analysis/linearize.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::analysis {

namespace {

std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  sortByModulus(v);
  return v;
}

}  // namespace

int numericalRank(const Eigen::MatrixXd& M, double* tol_out) {
  if (M.size() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  const Eigen::VectorXd& s = svd.singularValues();
  const double tol = static_cast<double>(std::max(M.rows(), M.cols())) *
                     std::numeric_limits<double>::epsilon() * s[0];
  if (tol_out) *tol_out = tol;
  return static_cast<int>((s.array() > tol).count());
}

Eigen::MatrixXd controllabilityMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd Mc(n, n * m);
  Eigen::MatrixXd blk = B;
  for (Eigen::Index k = 0; k < n; ++k) {
    Mc.middleCols(k * m, m) = blk;
    blk = A * blk;
  }
  return Mc;
}

Eigen::MatrixXd observabilityMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  return controllabilityMatrix(A.transpose(), C.transpose());
}

Eigen::MatrixXd augmentedRankMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                    const Eigen::MatrixXd& C) {
  const Eigen::Index n = A.rows(), m = B.cols(), p = C.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + p, m + n);
  M.topLeftCorner(n, m) = B;
  M.topRightCorner(n, n) = A;
  M.bottomRightCorner(p, n) = -C;
  return M;
}

std::vector<std::complex<double>> transmissionZeros(const Eigen::MatrixXd& A,
                                                    const Eigen::MatrixXd& B,
                                                    const Eigen::MatrixXd& C,
                                                    const Eigen::MatrixXd& D) {
  const Eigen::Index n = A.rows(), m = B.cols(), p = C.rows();
  if (m != p)
    throw Error(ErrorCode::Usage, {},
                "transmission zeros need a square plant; this one has " + std::to_string(m) +
                    " inputs and " + std::to_string(p) + " outputs");
  Eigen::MatrixXd S(n + m, n + m), E = Eigen::MatrixXd::Zero(n + m, n + m);
  S << A, B, C, D;
  E.topLeftCorner(n, n).setIdentity();
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz(S, E, false);
  if (qz.info() != Eigen::Success)
    throw Error(ErrorCode::Numerical, {}, "the QZ iteration for the transmission zeros did not converge");
  std::vector<std::complex<double>> z;
  for (Eigen::Index i = 0; i < n + m; ++i) {
    const std::complex<double> alpha = qz.alphas()[i];
    const double beta = qz.betas()[i];
    if (std::abs(beta) <= kInfiniteZeroTol * std::abs(alpha) || beta == 0.0) continue;
    z.push_back(alpha / beta);
  }
  return sorted(z);
}

PlantProperties analyzePlant(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& C, const Eigen::MatrixXd& D, double T) {
  PlantProperties r;
  r.n = static_cast<int>(A.rows());
  r.m = static_cast<int>(B.cols());
  r.p = static_cast<int>(C.rows());
  if (r.n == 0) throw Error(ErrorCode::Usage, {}, "the block has no continuous states to analyze");
  r.eigenvalues = eigenvaluesByModulus(A);
  r.controllability_rank = numericalRank(controllabilityMatrix(A, B), &r.controllability_tol);
  r.observability_rank = numericalRank(observabilityMatrix(A, C), &r.observability_tol);
  r.augmented_rank = numericalRank(augmentedRankMatrix(A, B, C), &r.augmented_tol);
  r.T = T;
  r.discretised = lti::c2d(A, B, T);
  r.discrete_eigenvalues = eigenvaluesByModulus(r.discretised.Phi);
  r.H = lti::stepResponseMatrix(A, B, C, T);
  r.difference = lti::differenceEquation(r.discretised, C);
  r.square = r.m == r.p;
  if (r.square) {
    r.zeros = transmissionZeros(A, B, C, D);
    r.discrete_zeros = transmissionZeros(r.discretised.Phi, r.discretised.Psi, C, D);
  }
  return r;
}

}  // namespace superblock::analysis
