#include "adaptive/performance_index.hpp"

#include <cmath>
#include <stdexcept>

namespace adaptive {

PerformanceIndex::PerformanceIndex(int outputs, double start, double fraction)
    : start_(start), fraction_(fraction) {
  if (outputs < 1) throw std::invalid_argument("outputs: must be >= 1");
  if (!(start > 0.0) || !std::isfinite(start)) throw std::invalid_argument("start: must be > 0");
  if (!(fraction > 0.0) || !std::isfinite(fraction)) throw std::invalid_argument("fraction: must be > 0");
  e_prev_.setZero(outputs);
  l_prev_.setZero(outputs);
  e_int_.setZero(outputs);
  l_int_.setZero(outputs);
  error_.setZero(outputs);
  limit_.setZero(outputs);
}

void PerformanceIndex::step(double t, const Eigen::Ref<const Eigen::VectorXd>& y_model,
                            const Eigen::Ref<const Eigen::VectorXd>& y_host) {
  // A small tolerance so t = 0.01 on a 0.01 grid (0.01 * 1 computed as 0.010000000000000002 or
  // 0.009999999999999998) counts as the first sample.
  if (t < start_ - 1e-9 * start_) return;
  const Eigen::Index m = error_.size();
  if (!started_) {
    started_ = true;
    t_prev_ = t;
    for (Eigen::Index i = 0; i < m; ++i) {
      e_prev_(i) = std::abs(y_model(i) - y_host(i));
      l_prev_(i) = std::abs(fraction_ * y_model(i));
    }
    return;  // zero-length interval: the averages stay 0
  }
  const double dt = t - t_prev_;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double e = std::abs(y_model(i) - y_host(i));
    const double l = std::abs(fraction_ * y_model(i));
    e_int_(i) += 0.5 * dt * (e + e_prev_(i));
    l_int_(i) += 0.5 * dt * (l + l_prev_(i));
    e_prev_(i) = e;
    l_prev_(i) = l;
    error_(i) = e_int_(i) / t;
    limit_(i) = l_int_(i) / t;
  }
  t_prev_ = t;
}

}  // namespace adaptive
