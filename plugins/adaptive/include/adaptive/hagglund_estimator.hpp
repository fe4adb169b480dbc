// Hagglund's recursive identifier (thesis Section 3.4, Appendix C): least squares with
// constant-information discounting, a fault detector that inflates the covariance after abrupt
// parameter changes, and a delayed prediction-error variance estimator. Outputs are processed one
// at a time (scalar measurement updates, m per step).
//
// Measurement model of output i, eq (3-12): y_i = phi_i^T theta + omega_i + e_i, where omega_i
// collects the fixed (not identified) part of the difference equation. Plain C++ (Eigen only) so
// it can be embedded in flight code; nothing in step() allocates.
#pragma once

#include <cstdint>
#include <limits>

#include <Eigen/Dense>

namespace adaptive {

// Design values of Table 4-3 and the initial conditions of Section 5.3.1.
struct HagglundConfig {
  double a = 5e-5;       // desired parameter variance: P -> a I under stationary information
  double gamma1 = 0.85;  // fault detector: direction filter w (3-67)
  double gamma2 = 0.95;  // fault detector: smoothing of the sign test r (3-69)
  double r0 = 0.5;       // fault threshold (3-64)
  double gamma3 = 0.95;  // variance estimator weighting (3-60)
  int tau = 20;          // variance estimator delay, samples (3-60)
  double r1 = 0.2;       // variance estimator holds while r >= r1 (3-60)
  double v0 = 1e-10;     // initial prediction-error variance (5.3.1)
  double p0 = 0.0;       // initial P = p0 I; 0 means p0 = a (5.3.1)
  double v_min = 1e-30;  // floor on the variance estimate, so 1/v stays finite
  double d_max = std::numeric_limits<double>::infinity();  // CREG of the listing: cap on D
  // Throws std::invalid_argument naming the offending field.
  void validate() const;
};

// Counters for a run; the estimator never throws in step().
struct EstimatorHealth {
  std::int64_t updates = 0;          // scalar measurement updates applied
  std::int64_t skipped_updates = 0;  // refused: P would lose positive definiteness / finiteness
  std::int64_t no_information = 0;   // phi = 0: nothing to learn, nothing changed
  std::int64_t fault_additions = 0;  // beta I added (3-64)
  std::int64_t skipped_fault_additions = 0;
  std::int64_t d_clamped = 0;        // D entries capped at d_max
  double min_d = std::numeric_limits<double>::infinity();  // smallest D (or P diagonal) seen
  double max_d = 0.0;
};

// The discounting factor for one scalar update, eqs (3-58), (3-61), (3-62), (C-4), (C-5).
struct Discounting {
  double delta_d = 0.0;   // (3-58) desired covariance gain delta
  double alpha_d = 0.0;   // (3-61) desired discounting
  double alpha = 0.0;     // (3-62) bounded to [0, 1/eta]
  double zeta = 1.0;      // (C-4) 1 - alpha v: the net information fraction kept
  double beta_bar = 0.0;  // (C-5) v + zeta eta, the update denominator (> 0 by (3-62))
};
// eta = phi'P phi, mu = phi'P^2 phi, lambda = phi'P^3 phi (all > 0), v > 0, a > 0.
Discounting discounting(double eta, double mu, double lambda, double v, double a);

// Fault-detector weight beta of (3-64), with the eigenvalue choice of Figure 3-4.
double faultCovarianceAddition(double r_prev, double r0, double v, double eta, double beta_bar,
                               double phi_norm2);

// Everything but the covariance representation: residuals, variance estimator, discounting,
// parameter update and fault detector, in the order of the algorithm summary (3-51)..(3-69).
class HagglundBase {
 public:
  virtual ~HagglundBase() = default;

  int parameters() const { return n_; }
  int outputs() const { return m_; }

  // One sample: Phi (m x n) holds phi_i^T in row i, y and omega have m entries. With adapt false
  // only the residuals and the variance estimator run (the identifier before switch-on).
  void step(const Eigen::Ref<const Eigen::MatrixXd>& Phi, const Eigen::Ref<const Eigen::VectorXd>& y,
            const Eigen::Ref<const Eigen::VectorXd>& omega, bool adapt);

  const Eigen::VectorXd& theta() const { return theta_; }
  void setTheta(const Eigen::Ref<const Eigen::VectorXd>& theta) { theta_ = theta; }
  double faultStatistic() const { return r_; }     // r after the last scalar update
  double variance(int i) const { return v_(i); }   // prediction-error variance of output i
  double residual(int i) const { return eps_(i); } // last prediction error of output i
  double alpha(int i) const { return alpha_(i); }  // last discounting factor of output i
  bool faultThisStep() const { return fault_step_; }
  const EstimatorHealth& health() const { return health_; }

  virtual Eigen::MatrixXd covariance() const = 0;  // allocates; not for the step loop
  // 2-norm condition number of P (eigenvalues); allocates, for end-of-run reports.
  double covarianceCondition() const;
  virtual void covarianceDiagonal(Eigen::Ref<Eigen::VectorXd> out) const = 0;

 protected:
  HagglundBase(int parameters, int outputs, const HagglundConfig& config,
               const Eigen::Ref<const Eigen::VectorXd>& theta0);

  // eta, mu, lambda of phi_ under the current P; leaves P phi in pphi_.
  virtual void quadratics(double& eta, double& mu, double& lambda) = 0;
  // P <- P - zeta P phi phi' P / (v + zeta eta) (3-65 with C-3..C-5). False: refused, P unchanged.
  virtual bool measurementUpdate(double v, double zeta, double beta_bar) = 0;
  // P <- P + beta I. False: refused, P unchanged.
  virtual bool addDiagonal(double beta) = 0;

  void noteD(double d) {
    if (d < health_.min_d) health_.min_d = d;
    if (d > health_.max_d) health_.max_d = d;
  }

  const int n_, m_;
  const HagglundConfig cfg_;
  Eigen::VectorXd phi_, pphi_;  // current regressor and P_{i-1} phi
  EstimatorHealth health_;

 private:
  Eigen::VectorXd theta_, dtheta_, w_;
  Eigen::VectorXd v_, eps_, alpha_;
  Eigen::MatrixXd eps_ring_;  // (tau + 1) x m residual history for (3-60)
  std::int64_t samples_ = 0;
  double r_ = 0.0;
  bool fault_step_ = false;
};

// U-D factorised form, P = U D U^T (Appendix C listing): Bierman's scalar update and the modified
// weighted Gram-Schmidt (MWGS) re-factorisation for the fault detector's beta I.
class HagglundEstimator final : public HagglundBase {
 public:
  HagglundEstimator(int parameters, int outputs, const HagglundConfig& config,
                    const Eigen::Ref<const Eigen::VectorXd>& theta0);

  Eigen::MatrixXd covariance() const override;
  void covarianceDiagonal(Eigen::Ref<Eigen::VectorXd> out) const override;
  const Eigen::MatrixXd& U() const { return U_; }
  const Eigen::VectorXd& D() const { return D_; }

 private:
  void quadratics(double& eta, double& mu, double& lambda) override;
  bool measurementUpdate(double v, double zeta, double beta_bar) override;
  bool addDiagonal(double beta) override;

  Eigen::MatrixXd U_;
  Eigen::VectorXd D_;
  Eigen::VectorXd f_, g_, h_, b_, beta_;  // Bierman workspaces
  Eigen::MatrixXd W_, U_new_;             // MWGS workspaces
  Eigen::VectorXd Dw_, D_new_;
};

}  // namespace adaptive
