// Linear time-invariant mathematics (library superblock_lti): zero-order-hold discretisation, the
// one-period step-response matrix, and the vector difference equation of a discretised MIMO plant.
// Used by `superblock analyze` and by plugins (aero, adaptive); where the thesis uses them is
// documented in those plugins.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace superblock::lti {

// x(k+1) = Phi x(k) + Psi u(k) for a zero-order-held input.
struct Discrete {
  Eigen::MatrixXd Phi, Psi;
};

// ZOH discretisation via the block matrix exponential exp([[A B][0 0]] T) = [[Phi Psi][0 I]].
// Throws superblock::Error(ParamValue) on inconsistent shapes, non-finite entries or T <= 0.
Discrete c2d(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T);

// H(T) = C Psi = C (integral_0^T exp(A s) ds) B: the outputs one period after a unit step held on
// each input; it equals B_1 of the difference equation below.
Eigen::MatrixXd stepResponseMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& C, double T);

// y(k) = sum_{i=1..N} B_i u(k-i) - A_i y(k-i), with N = n (the state dimension).
// A_i = a_i I (p x p), a_i the coefficients of det(zI - Phi) = z^n + a_1 z^{n-1} + ... + a_n;
// B_i = C N_{i-1} Psi where adj(zI - Phi) = sum_k z^{n-1-k} N_k, N_k = sum_{j<=k} a_j Phi^{k-j}
// (Faddeev-LeVerrier: N_0 = I, a_k = -tr(Phi N_{k-1}) / k, N_k = Phi N_{k-1} + a_k I).
struct DifferenceEquation {
  std::vector<Eigen::MatrixXd> A, B;  // A[i-1] = A_i, B[i-1] = B_i
};

DifferenceEquation differenceEquation(const Discrete& d, const Eigen::MatrixXd& C);
DifferenceEquation differenceEquation(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      const Eigen::MatrixXd& C, double T);

// Coefficients [1, a_1, ..., a_n] of det(zI - M) (Faddeev-LeVerrier).
Eigen::VectorXd characteristicPolynomial(const Eigen::MatrixXd& M);

// The same computation for use inside a step loop (an identifier that follows a changing plant):
// all storage is inline (no heap allocation),
// so it is limited to n + inputs <= kMaxDim and outputs <= kMaxDim. Shapes are fixed by the
// constructor (which throws Error(ParamValue) if they are too large); compute() does not check.
class DifferenceEquationWorkspace {
 public:
  static constexpr int kMaxDim = 12;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDim, kMaxDim>;

  DifferenceEquationWorkspace(int states, int inputs, int outputs);

  // Returns false (leaving the previous result) if A, B, C or T are not finite or T <= 0.
  bool compute(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
               const Eigen::Ref<const Eigen::MatrixXd>& C, double T);

  int states() const { return n_; }
  double a(int i) const { return a_[i]; }              // a_i, i = 1..n (a(0) = 1)
  const Mat& B(int i) const { return Bi_[i - 1]; }     // B_i, i = 1..n (outputs x inputs)
  const Mat& Phi() const { return Phi_; }
  const Mat& Psi() const { return Psi_; }

 private:
  int n_, m_, p_;
  Mat aug_, exp_, Phi_, Psi_, N_, tmp_;
  double a_[kMaxDim + 1] = {};
  Mat Bi_[kMaxDim];
};

}  // namespace superblock::lti
