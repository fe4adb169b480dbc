#include "adaptive/porter_pi.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace adaptive {

void PorterPIConfig::validate() const {
  if (sigma.size() < 1 || sigma.size() > PorterPI::kMaxOutputs)
    throw std::invalid_argument("sigma: needs 1.." + std::to_string(PorterPI::kMaxOutputs) + " entries");
  if (!sigma.allFinite()) throw std::invalid_argument("sigma: must be finite");
  if (!std::isfinite(rho)) throw std::invalid_argument("rho: must be finite");
  if (!(T > 0.0 && std::isfinite(T))) throw std::invalid_argument("T: sample period must be > 0");
  if (!(min_rcond >= 0.0 && min_rcond < 1.0)) throw std::invalid_argument("min_rcond: must be in [0, 1)");
}

PorterPI::PorterPI(const PorterPIConfig& config, const Eigen::Ref<const Eigen::MatrixXd>& H0)
    : cfg_(config), m_(static_cast<int>(config.sigma.size())),
      svd_(config.sigma.size(), config.sigma.size()),
      lu_(config.sigma.size(), config.sigma.size()) {
  cfg_.validate();
  if (H0.rows() != m_ || H0.cols() != m_)
    throw std::invalid_argument("H0: must be " + std::to_string(m_) + "x" + std::to_string(m_) +
                                " like sigma, got " + std::to_string(H0.rows()) + "x" + std::to_string(H0.cols()));
  K1_.setZero(m_, m_);
  K2_.setZero(m_, m_);
  Z_.setZero(m_);
  h_.setZero(m_, m_);
  k_.setZero(m_, m_);
  sigma_ = cfg_.sigma.asDiagonal();
  last_H_ = H0;
  last_ok_ = accept(H0);
  if (!last_ok_)
    throw std::invalid_argument("H0: step-response matrix is singular or ill-conditioned (rcond " +
                                std::to_string(last_rcond_) + " < " + std::to_string(cfg_.min_rcond) + ")");
}

bool PorterPI::accept(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  if (!H.allFinite()) {
    last_rcond_ = 0.0;
    return false;
  }
  h_ = H;
  svd_.compute(h_);  // singular values only
  const auto& s = svd_.singularValues();
  last_rcond_ = s(0) > 0.0 ? s(m_ - 1) / s(0) : 0.0;
  if (!(last_rcond_ >= cfg_.min_rcond) || last_rcond_ == 0.0) return false;
  // (2-47), (2-48): K1 = H^{-1} Sigma, K2 = rho K1.
  lu_.compute(h_);
  k_ = lu_.solve(sigma_);
  if (!k_.allFinite()) return false;
  K1_ = k_;
  K2_ = cfg_.rho * K1_;
  return true;
}

bool PorterPI::setStepResponse(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  if (H.rows() != m_ || H.cols() != m_) {
    ++rejections_;
    return false;
  }
  if (H == last_H_) return last_ok_;  // unchanged: nothing to recompute, nothing new to count
  last_H_ = H;
  last_ok_ = accept(H);
  if (!last_ok_) ++rejections_;
  return last_ok_;
}

void PorterPI::output(const Eigen::Ref<const Eigen::VectorXd>& e, Eigen::Ref<Eigen::VectorXd> u) const {
  // m is a handful of surfaces: the coefficient-wise product, not Eigen's GEMV kernel (whose
  // dispatch costs more than the 2x2 arithmetic); the same sums in the same order.
  u.noalias() = K1_.lazyProduct(e);
  u.noalias() += K2_.lazyProduct(Z_);
}

bool PorterPI::update(const Eigen::Ref<const Eigen::VectorXd>& e, const Eigen::Ref<const Eigen::VectorXd>& u,
                      const Eigen::Ref<const Eigen::VectorXd>& upper,
                      const Eigen::Ref<const Eigen::VectorXd>& lower) {
  if (cfg_.intlim) {
    for (int i = 0; i < m_; ++i) {
      if (u(i) >= upper(i) || u(i) <= lower(i)) {
        ++held_steps_;
        return false;
      }
    }
  }
  Z_ += cfg_.T * e;
  return true;
}

}  // namespace adaptive
