// Hagglund's identifier with the covariance matrix P propagated directly (eqs (3-65), (C-2),
// (C-3)): the reference the U-D form is checked against, and a benchmark baseline.
#pragma once

#include "adaptive/hagglund_estimator.hpp"

namespace adaptive {

class CovarianceHagglundEstimator final : public HagglundBase {
 public:
  CovarianceHagglundEstimator(int parameters, int outputs, const HagglundConfig& config,
                              const Eigen::Ref<const Eigen::VectorXd>& theta0);

  Eigen::MatrixXd covariance() const override { return P_; }
  void covarianceDiagonal(Eigen::Ref<Eigen::VectorXd> out) const override { out = P_.diagonal(); }

 private:
  void quadratics(double& eta, double& mu, double& lambda) override;
  bool measurementUpdate(double v, double zeta, double beta_bar) override;
  bool addDiagonal(double beta) override;

  Eigen::MatrixXd P_;
  Eigen::VectorXd ppphi_;
};

}  // namespace adaptive
