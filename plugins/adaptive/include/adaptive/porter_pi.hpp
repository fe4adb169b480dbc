// Porter's discrete PI model-following law with the step-response matrix (2-46)..(2-48):
//   u(k) = K1 e(k) + K2 Z(k),  Z(k+1) = Z(k) + T e(k),  K1 = H^{-1} Sigma,  K2 = rho K1,
// plus INTLIM (4.3.2): Z is not integrated while any surface is commanded to a position limit.
#pragma once

#include <cstdint>

#include <Eigen/Dense>

namespace adaptive {

struct PorterPIConfig {
  Eigen::VectorXd sigma;    // diagonal of Sigma (Table 4-2: 0.3, 0.7)
  double rho = 0.8;         // integral-to-proportional ratio (Table 4-2)
  double T = 0.01;          // sample period, s
  bool intlim = true;       // integration limiter
  // H is refused when its reciprocal 2-norm condition number sigma_min/sigma_max (JacobiSVD) is
  // below this, or when it is not finite (4.4.5: singular estimates are discarded).
  double min_rcond = 1e-8;
  void validate() const;    // throws std::invalid_argument naming the field
};

class PorterPI {
 public:
  static constexpr int kMaxOutputs = 8;

  // H0: the step-response matrix the gains start from. Throws std::invalid_argument if the
  // configuration is invalid or H0 is refused.
  PorterPI(const PorterPIConfig& config, const Eigen::Ref<const Eigen::MatrixXd>& H0);

  // New step-response matrix; gains are recomputed only if it differs from the last one offered.
  // Returns false (and holds the last accepted gains) if it is singular or ill-conditioned.
  bool setStepResponse(const Eigen::Ref<const Eigen::MatrixXd>& H);
  // u = K1 e + K2 Z (2-46).
  void output(const Eigen::Ref<const Eigen::VectorXd>& e, Eigen::Ref<Eigen::VectorXd> u) const;
  // Z(k+1) = Z(k) + T e(k) (2-16), unless INTLIM holds: some u_i >= upper_i or u_i <= lower_i.
  // Returns true when Z was integrated.
  bool update(const Eigen::Ref<const Eigen::VectorXd>& e, const Eigen::Ref<const Eigen::VectorXd>& u,
              const Eigen::Ref<const Eigen::VectorXd>& upper, const Eigen::Ref<const Eigen::VectorXd>& lower);

  // Restore the error integral Z (a host that owns the state storage, or a linearizer perturbing it).
  void setIntegral(const Eigen::Ref<const Eigen::VectorXd>& Z) { Z_ = Z; }

  int outputs() const { return m_; }
  const Eigen::MatrixXd& K1() const { return K1_; }
  const Eigen::MatrixXd& K2() const { return K2_; }
  const Eigen::VectorXd& Z() const { return Z_; }
  std::int64_t rejections() const { return rejections_; }
  std::int64_t heldSteps() const { return held_steps_; }  // steps Z was frozen by INTLIM
  double lastRcond() const { return last_rcond_; }

 private:
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxOutputs, kMaxOutputs>;
  bool accept(const Eigen::Ref<const Eigen::MatrixXd>& H);

  PorterPIConfig cfg_;
  int m_;
  Eigen::MatrixXd K1_, K2_, last_H_;
  Eigen::VectorXd Z_;
  Small h_, k_, sigma_;
  bool last_ok_ = false;
  Eigen::JacobiSVD<Small> svd_;
  Eigen::FullPivLU<Small> lu_;
  std::int64_t rejections_ = 0, held_steps_ = 0;
  double last_rcond_ = 0.0;
};

}  // namespace adaptive
