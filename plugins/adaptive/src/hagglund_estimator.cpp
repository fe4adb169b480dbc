#include "adaptive/hagglund_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace adaptive {
namespace {

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + what);
}

bool finitePositive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

void HagglundConfig::validate() const {
  require(finitePositive(a), "a", "desired parameter variance must be > 0");
  require(gamma1 >= 0.0 && gamma1 < 1.0, "gamma1", "must be in [0, 1)");
  require(gamma2 >= 0.0 && gamma2 < 1.0, "gamma2", "must be in [0, 1)");
  require(r0 > -1.0 && r0 < 1.0, "r0", "fault threshold must be in (-1, 1)");
  require(gamma3 >= 0.0 && gamma3 < 1.0, "gamma3", "must be in [0, 1)");
  require(tau >= 0 && tau <= 100000, "tau", "delay must be 0..100000 samples");
  require(std::isfinite(r1), "r1", "must be finite");
  require(finitePositive(v0), "v0", "initial variance must be > 0");
  require(std::isfinite(p0) && p0 >= 0.0, "p0", "initial covariance must be >= 0 (0 = a)");
  require(finitePositive(v_min), "v_min", "variance floor must be > 0");
  require(d_max > 0.0 && !std::isnan(d_max), "d_max", "D cap must be > 0");
}

// (3-35)/(3-36) as printed mix up alpha and delta (OCR); the per-output forms (3-58) and (3-61)
// of the algorithm summary are used, re-derived below from (3-31), (3-34) and (3-37) and checked
// in the tests: stationary P = a I is kept, and alpha = alpha_d reproduces (3-34) exactly.
Discounting discounting(double eta, double mu, double lambda, double v, double a) {
  Discounting d;
  // (3-58): delta making phi'P_{i-1} P_i P_{i-1} phi / phi'P_{i-1}^2 phi = a, eq (3-34), with
  // P_i = P_{i-1} - delta P_{i-1} phi phi' P_{i-1} (3-37).
  d.delta_d = (lambda / mu - a) / mu;
  // (3-61): alpha_d = 1/v + delta/(delta eta - 1), i.e. delta = 1/([1/v - alpha]^{-1} + eta) of
  // (3-31) solved for alpha. A zero denominator means alpha_d = +-inf: both cases of (3-62) give 0.
  const double den = d.delta_d * eta - 1.0;
  d.alpha_d = den == 0.0 ? std::numeric_limits<double>::infinity() : 1.0 / v + d.delta_d / den;
  // (3-62): the bounds 0 <= alpha <= 1/eta of (3-33) keep P positive definite. NaN -> 0.
  const double inv_eta = 1.0 / eta;
  if (!(d.alpha_d > 0.0)) d.alpha = 0.0;
  else if (d.alpha_d <= inv_eta) d.alpha = d.alpha_d;
  else if (d.alpha_d <= 1.0 / v + inv_eta) d.alpha = inv_eta;
  else d.alpha = 0.0;
  // (C-4), (C-5): [1/v - alpha]^{-1} + eta = (v + zeta eta) / zeta, so (3-31) becomes
  // P_i = P_{i-1} - zeta P phi phi' P / (v + zeta eta), finite also at zeta = 0 (alpha = 1/v,
  // as much information discounted as brought in: P unchanged). beta_bar >= eta > 0 for alpha <= 1/eta.
  d.zeta = 1.0 - d.alpha * v;
  d.beta_bar = v + d.zeta * eta;
  return d;
}

double faultCovarianceAddition(double r_prev, double r0, double v, double eta, double beta_bar,
                               double phi_norm2) {
  if (!(r_prev >= r0) || !(phi_norm2 > 0.0)) return 0.0;
  // (3-63): nu0 = 1 - eta / beta_bar, the eigenvalue of the parameter-error update along phi.
  const double nu0 = 1.0 - eta / beta_bar;
  // Figure 3-4: desired eigenvalue nu falls linearly from nu0 at r = r0 to 0 at r = 1,
  // nu = nu0 (1 - r)/(1 - r0). (3-46): beta = v (nu0 - nu) / phi'phi, so (3-64) (OCR-damaged,
  // reconstructed this way) reads beta = v nu0 (r - r0) / (phi'phi (1 - r0)).
  const double beta = v * nu0 * (r_prev - r0) / (phi_norm2 * (1.0 - r0));
  return std::isfinite(beta) && beta > 0.0 ? beta : 0.0;
}

HagglundBase::HagglundBase(int parameters, int outputs, const HagglundConfig& config,
                           const Eigen::Ref<const Eigen::VectorXd>& theta0)
    : n_(parameters), m_(outputs), cfg_(config) {
  require(parameters >= 1, "parameters", "need at least one parameter");
  require(outputs >= 1, "outputs", "need at least one output");
  cfg_.validate();
  require(theta0.size() == parameters, "theta0",
          "has " + std::to_string(theta0.size()) + " entries, expected " + std::to_string(parameters));
  require(theta0.allFinite(), "theta0", "must be finite");
  phi_.setZero(n_);
  pphi_.setZero(n_);
  theta_ = theta0;
  dtheta_.setZero(n_);
  w_.setZero(n_);
  v_.setConstant(m_, cfg_.v0);
  eps_.setZero(m_);
  alpha_.setZero(m_);
  eps_ring_.setZero(cfg_.tau + 1, m_);
}

void HagglundBase::step(const Eigen::Ref<const Eigen::MatrixXd>& Phi,
                        const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::Ref<const Eigen::VectorXd>& omega, bool adapt) {
  fault_step_ = false;
  const int tau = cfg_.tau;
  const Eigen::Index slot = samples_ % (tau + 1);
  const bool delayed_ready = samples_ >= tau;
  const Eigen::Index delayed_slot = delayed_ready ? (samples_ - tau) % (tau + 1) : 0;
  for (int i = 0; i < m_; ++i) {
    phi_ = Phi.row(i).transpose();
    // (3-53), sign and placement of omega from (3-12): y = phi'theta' + omega + e.
    const double eps = y(i) - phi_.dot(theta_) - omega(i);
    eps_(i) = eps;
    eps_ring_(slot, i) = eps;
    // (3-60): exponentially weighted mean of the squared residual tau samples back, held while the
    // fault statistic r_{i-1} >= r1 so that adaptation transients do not inflate v.
    if (delayed_ready && r_ < cfg_.r1) {
      const double e_del = eps_ring_(delayed_slot, i);
      const double v = cfg_.gamma3 * v_(i) + (1.0 - cfg_.gamma3) * e_del * e_del;
      if (std::isfinite(v)) v_(i) = v < cfg_.v_min ? cfg_.v_min : v;
    }
    if (!adapt) continue;
    if (!phi_.allFinite() || !std::isfinite(eps)) {
      ++health_.skipped_updates;
      continue;
    }
    double eta = 0.0, mu = 0.0, lambda = 0.0;
    quadratics(eta, mu, lambda);
    if (!(eta > 0.0) || !(mu > 0.0) || !(lambda > 0.0)) {  // phi = 0 (or underflow): no information
      ++health_.no_information;
      continue;
    }
    if (!std::isfinite(eta) || !std::isfinite(mu) || !std::isfinite(lambda)) {
      ++health_.skipped_updates;
      continue;
    }
    const double v = v_(i);
    const Discounting d = discounting(eta, mu, lambda, v, cfg_.a);
    alpha_(i) = d.alpha;
    if (!(d.beta_bar > 0.0) || !std::isfinite(d.beta_bar)) {
      ++health_.skipped_updates;
      continue;
    }
    // (3-64) uses r_{i-1}: evaluate before this update changes r.
    const double beta = faultCovarianceAddition(r_, cfg_.r0, v, eta, d.beta_bar, phi_.squaredNorm());
    // (C-2) (replaces 3-51): theta_i = theta_{i-1} + P_{i-1} phi eps / (v + zeta eta).
    dtheta_ = pphi_ * (eps / d.beta_bar);
    if (!dtheta_.allFinite() || !measurementUpdate(v, d.zeta, d.beta_bar)) {
      ++health_.skipped_updates;
      continue;
    }
    theta_ += dtheta_;
    ++health_.updates;
    // (3-67)-(3-69): sign test of the increment against the filtered direction w_{i-1}.
    // sign(0) = 0, so updates that change nothing do not count as evidence of a fault.
    const double dot = dtheta_.dot(w_);
    const double s = dot > 0.0 ? 1.0 : (dot < 0.0 ? -1.0 : 0.0);
    w_ = cfg_.gamma1 * w_ + dtheta_;
    r_ = cfg_.gamma2 * r_ + (1.0 - cfg_.gamma2) * s;
    // (3-65)'s + beta I, added after the parameter update as the Appendix C listing does.
    if (beta > 0.0) {
      if (addDiagonal(beta)) {
        ++health_.fault_additions;
        fault_step_ = true;
      } else {
        ++health_.skipped_fault_additions;
      }
    }
  }
  ++samples_;
}

double HagglundBase::covarianceCondition() const {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(covariance(), Eigen::EigenvaluesOnly).eigenvalues();
  return ev(0) > 0.0 ? ev(ev.size() - 1) / ev(0) : std::numeric_limits<double>::infinity();
}

// ---------------------------------------------------------------- U-D form

HagglundEstimator::HagglundEstimator(int parameters, int outputs, const HagglundConfig& config,
                                     const Eigen::Ref<const Eigen::VectorXd>& theta0)
    : HagglundBase(parameters, outputs, config, theta0) {
  U_.setIdentity(n_, n_);
  D_.setConstant(n_, cfg_.p0 > 0.0 ? cfg_.p0 : cfg_.a);
  f_.setZero(n_);
  g_.setZero(n_);
  h_.setZero(n_);
  b_.setZero(n_);
  beta_.setZero(n_ + 1);
  W_.setZero(2 * n_, n_);
  U_new_.setIdentity(n_, n_);
  Dw_.setZero(2 * n_);
  D_new_.setZero(n_);
  noteD(D_.minCoeff());
  noteD(D_.maxCoeff());
}

Eigen::MatrixXd HagglundEstimator::covariance() const {
  return U_ * D_.asDiagonal() * U_.transpose();
}

void HagglundEstimator::covarianceDiagonal(Eigen::Ref<Eigen::VectorXd> out) const {
  for (int i = 0; i < n_; ++i) {
    double s = 0.0;
    for (int k = i; k < n_; ++k) s += U_(i, k) * U_(i, k) * D_(k);
    out(i) = s;
  }
}

void HagglundEstimator::quadratics(double& eta, double& mu, double& lambda) {
  // f = U' phi, g = D f (listing loops 35/40): eta = f'g = phi'P phi, P phi = U g.
  f_.noalias() = U_.transpose() * phi_;
  g_ = D_.cwiseProduct(f_);
  eta = f_.dot(g_);
  pphi_.noalias() = U_ * g_;
  mu = pphi_.squaredNorm();  // phi'P^2 phi
  h_.noalias() = U_.transpose() * pphi_;
  lambda = h_.dot(D_.cwiseProduct(h_));  // (P phi)' P (P phi) = phi'P^3 phi
}

bool HagglundEstimator::measurementUpdate(double v, double zeta, double beta_bar) {
  // Bierman's U-D update for the measurement variance v/zeta, with every beta multiplied by zeta
  // (listing loop 45): beta_0 = v, beta_j = beta_{j-1} + zeta f_j g_j, beta_n = v + zeta eta.
  // Validate the whole sequence first so a refused update leaves U and D untouched.
  (void)beta_bar;  // beta_(n) reproduces it
  beta_(0) = v;
  for (int j = 0; j < n_; ++j) {
    beta_(j + 1) = beta_(j) + zeta * f_(j) * g_(j);
    if (!(beta_(j + 1) > 0.0) || !std::isfinite(beta_(j + 1))) return false;
  }
  if (!(beta_(0) > 0.0)) return false;
  for (int j = 0; j < n_; ++j) {
    const double dj = D_(j) * (beta_(j) / beta_(j + 1));
    if (!(dj > 0.0) || !std::isfinite(dj)) return false;
  }
  b_ = g_;
  for (int j = 0; j < n_; ++j) {
    double dj = D_(j) * (beta_(j) / beta_(j + 1));
    if (dj > cfg_.d_max) {
      dj = cfg_.d_max;
      ++health_.d_clamped;
    }
    D_(j) = dj;
    noteD(dj);
    const double mu_j = -f_(j) * zeta / beta_(j);
    for (int i = 0; i < j; ++i) {
      const double u_old = U_(i, j);
      U_(i, j) = u_old + b_(i) * mu_j;
      b_(i) += u_old * b_(j);
    }
  }
  return true;
}

bool HagglundEstimator::addDiagonal(double beta) {
  // P + beta I = W' diag(Dw) W with W = [U'; sqrt(beta) I], Dw = [D; 1]; the modified weighted
  // Gram-Schmidt of the listing's MWGS (Bierman/Thornton) re-factors it as U' D' U'^T.
  W_.topRows(n_) = U_.transpose();
  W_.bottomRows(n_).setZero();
  W_.bottomRows(n_).diagonal().setConstant(std::sqrt(beta));
  Dw_.head(n_) = D_;
  Dw_.tail(n_).setOnes();
  U_new_.setIdentity();
  for (int j = n_ - 1; j >= 0; --j) {
    const double dj = (W_.col(j).array().square() * Dw_.array()).sum();
    if (!(dj > 0.0) || !std::isfinite(dj)) return false;
    D_new_(j) = dj;
    for (int i = 0; i < j; ++i) {
      const double uij = (W_.col(i).array() * Dw_.array() * W_.col(j).array()).sum() / dj;
      U_new_(i, j) = uij;
      W_.col(i) -= uij * W_.col(j);
    }
  }
  for (int j = 0; j < n_; ++j) {
    if (D_new_(j) > cfg_.d_max) {
      D_new_(j) = cfg_.d_max;
      ++health_.d_clamped;
    }
    noteD(D_new_(j));
  }
  U_ = U_new_;
  D_ = D_new_;
  return true;
}

}  // namespace adaptive
