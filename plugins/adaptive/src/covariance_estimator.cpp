#include "adaptive/covariance_estimator.hpp"

#include <cmath>

namespace adaptive {

CovarianceHagglundEstimator::CovarianceHagglundEstimator(int parameters, int outputs,
                                                         const HagglundConfig& config,
                                                         const Eigen::Ref<const Eigen::VectorXd>& theta0)
    : HagglundBase(parameters, outputs, config, theta0) {
  P_ = Eigen::MatrixXd::Identity(n_, n_) * (cfg_.p0 > 0.0 ? cfg_.p0 : cfg_.a);
  ppphi_.setZero(n_);
  noteD(P_(0, 0));
}

void CovarianceHagglundEstimator::quadratics(double& eta, double& mu, double& lambda) {
  pphi_.noalias() = P_ * phi_;
  eta = phi_.dot(pphi_);
  mu = pphi_.squaredNorm();
  ppphi_.noalias() = P_ * pphi_;
  lambda = pphi_.dot(ppphi_);
}

bool CovarianceHagglundEstimator::measurementUpdate(double v, double zeta, double beta_bar) {
  // (3-65) with (C-3)..(C-5): P_i = P_{i-1} - zeta P phi phi' P / (v + zeta eta).
  (void)v;
  const double c = zeta / beta_bar;
  for (int i = 0; i < n_; ++i)
    if (!(P_(i, i) - c * pphi_(i) * pphi_(i) > 0.0)) return false;
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) P_(i, j) -= c * pphi_(i) * pphi_(j);
  for (int i = 0; i < n_; ++i) noteD(P_(i, i));
  return P_.allFinite();
}

bool CovarianceHagglundEstimator::addDiagonal(double beta) {
  P_.diagonal().array() += beta;
  return true;
}

}  // namespace adaptive
