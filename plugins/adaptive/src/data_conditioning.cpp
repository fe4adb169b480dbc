#include "adaptive/data_conditioning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace adaptive {

void ConditioningConfig::validate() const {
  if (!(epsilon > 0.0 && epsilon <= 1.0)) throw std::invalid_argument("epsilon: must be in (0, 1]");
  if (!(omega > 0.0 && std::isfinite(omega))) throw std::invalid_argument("omega: filter pole must be > 0");
  if (!(xi > 0.0 && std::isfinite(xi))) throw std::invalid_argument("xi: rate limit must be > 0 percent");
  if (!(lambda >= 0.0 && std::isfinite(lambda))) throw std::invalid_argument("lambda: bypass band must be >= 0");
}

PerturbationFilter::PerturbationFilter(int width, double epsilon) : epsilon_(epsilon) {
  if (width < 1) throw std::invalid_argument("width: must be >= 1");
  if (!(epsilon > 0.0 && epsilon <= 1.0)) throw std::invalid_argument("epsilon: must be in (0, 1]");
  filtered_.setZero(width);
}

const Eigen::VectorXd& PerturbationFilter::step(const Eigen::Ref<const Eigen::VectorXd>& current,
                                                const Eigen::Ref<const Eigen::VectorXd>& previous) {
  filtered_ = (1.0 - epsilon_) * filtered_ + epsilon_ * (current - previous);
  return filtered_;
}

TustinLowPass TustinLowPass::design(double omega, double T) {
  if (!(omega > 0.0) || !(T > 0.0)) throw std::invalid_argument("omega, T: must be > 0");
  const double wt = omega * T;
  return {(2.0 - wt) / (2.0 + wt), wt / (2.0 + wt)};
}

ParameterFilter::ParameterFilter(int width, const ConditioningConfig& config, double T)
    : xi_(config.xi), lambda_(config.lambda) {
  if (width < 1) throw std::invalid_argument("width: must be >= 1");
  config.validate();
  lp_ = TustinLowPass::design(config.omega, T);
  last_input_.setZero(width);
  limited_.setZero(width);
  filtered_.setZero(width);
}

void ParameterFilter::reset(const Eigen::Ref<const Eigen::VectorXd>& theta0) {
  last_input_ = theta0;
  limited_ = theta0;
  filtered_ = theta0;
}

const Eigen::VectorXd& ParameterFilter::step(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    const double last_rl = limited_(i);
    double rl;
    if (std::abs(last_input_(i)) > lambda_) {  // (4-21a)
      const double step = std::abs(last_input_(i)) * xi_ / 100.0;       // (4-21b)
      rl = last_rl + std::clamp(theta(i) - last_rl, -step, step);       // (4-21c)
    } else {
      rl = theta(i);  // (4-21d): near zero the limiter would lock on to 0
    }
    filtered_(i) = lp_.c1 * filtered_(i) + lp_.c2 * (rl + last_rl);    // (4-21e)
    limited_(i) = rl;
    last_input_(i) = theta(i);
  }
  return filtered_;
}

}  // namespace adaptive
