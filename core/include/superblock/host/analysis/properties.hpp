// Structural properties of a linear plant (thesis 4.3.1) and its sampled-data forms (2.3, 3-9).
//
// Ranks: number of singular values (Eigen::JacobiSVD) above tol = max(rows, cols) * eps *
// sigma_max, the usual numerical-rank tolerance (the one MATLAB's rank() uses).
// Transmission zeros: the finite generalized eigenvalues of the Rosenbrock system-matrix pencil
// ([[A, B], [C, D]], [[I, 0], [0, 0]]) (Eigen::GeneralizedEigenSolver, real QZ); a generalized
// eigenvalue is infinite, and dropped, when |beta| <= kInfiniteZeroTol * |alpha|. Computed for
// square plants (inputs = outputs) only.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "superblock/host/analysis/lti.hpp"

namespace superblock::analysis {

inline constexpr double kInfiniteZeroTol = 1e-10;

int numericalRank(const Eigen::MatrixXd& M, double* tol = nullptr);

// (4-5) M_C = [B AB ... A^{n-1}B] and (4-6) M_0 = [C' A'C' ... (A')^{n-1}C'].
Eigen::MatrixXd controllabilityMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
Eigen::MatrixXd observabilityMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

// (4-8): [[B, A], [0, -C]], (n + p) x (m + n); full rank n + m when no zero sits at the origin.
Eigen::MatrixXd augmentedRankMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                    const Eigen::MatrixXd& C);

// Finite transmission zeros of (A, B, C, D), sorted by modulus. Throws Error(Usage) if not square.
std::vector<std::complex<double>> transmissionZeros(const Eigen::MatrixXd& A,
                                                    const Eigen::MatrixXd& B,
                                                    const Eigen::MatrixXd& C,
                                                    const Eigen::MatrixXd& D);

struct PlantProperties {
  std::vector<std::complex<double>> eigenvalues;  // continuous, by modulus
  int n = 0, m = 0, p = 0;
  int controllability_rank = 0, observability_rank = 0;
  double controllability_tol = 0, observability_tol = 0;
  int augmented_rank = 0;  // rank of (4-8); n + m expected for a plant without a zero at s = 0
  double augmented_tol = 0;
  bool square = false;
  std::vector<std::complex<double>> zeros, discrete_zeros;  // empty unless square
  double T = 0.0;
  lti::Discrete discretised;               // ZOH at T: Phi, Psi
  std::vector<std::complex<double>> discrete_eigenvalues;  // of Phi
  Eigen::MatrixXd H;                       // (2-45) C Psi
  lti::DifferenceEquation difference;      // (3-9) A_1..A_n, B_1..B_n
};

PlantProperties analyzePlant(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& C, const Eigen::MatrixXd& D, double T);

}  // namespace superblock::analysis
