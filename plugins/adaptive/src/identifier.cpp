#include "adaptive/identifier.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace adaptive {
namespace {

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + what);
}

int checkedOrder(int states, const IdentifierConfig& c) {
  require(states >= 1, "states", "plant needs at least one state");
  require(c.C.rows() >= 1 && c.C.cols() == states, "C",
          "must be outputs x " + std::to_string(states) + " (states), got " + std::to_string(c.C.rows()) +
              "x" + std::to_string(c.C.cols()));
  require(c.C.allFinite(), "C", "must be finite");
  require(c.H0.rows() == c.C.rows() && c.H0.cols() == c.C.rows(), "H0",
          "must be square with one row per output (" + std::to_string(c.C.rows()) + "x" +
              std::to_string(c.C.rows()) + "), got " + std::to_string(c.H0.rows()) + "x" + std::to_string(c.H0.cols()));
  require(c.H0.allFinite(), "H0", "must be finite");
  if (c.mode == EstimationMode::B1)
    require(c.order == states, "order",
            "B1 mode identifies B_1 of the full-order model, so order must equal the " +
                std::to_string(states) + " plant states, got " + std::to_string(c.order));
  else
    require(c.order >= 1 && c.order <= states, "order",
            "must be 1.." + std::to_string(states) + " (plant states), got " + std::to_string(c.order));
  require(c.scale_factor > 0.0 && std::isfinite(c.scale_factor), "scale_factor", "must be > 0");
  require(std::isfinite(c.switch_on) && c.switch_on >= 0.0, "switch_on", "must be >= 0 s");
  require(c.T > 0.0 && std::isfinite(c.T), "T", "sample period must be > 0");
  c.hagglund.validate();
  c.conditioning.validate();
  return c.order;
}

int parameterCount(const IdentifierConfig& c) {
  const int m = static_cast<int>(c.C.rows());
  return c.mode == EstimationMode::B1 ? m * m : c.order * m * m + c.order;
}

}  // namespace

StepResponseIdentifier::StepResponseIdentifier(int states, const IdentifierConfig& config)
    : n_(states), m_(static_cast<int>(config.C.rows())), N_(checkedOrder(states, config)),
      np_(parameterCount(config)), cfg_(config), scale_{config.scale_factor},
      ws_(states, static_cast<int>(config.C.rows()), static_cast<int>(config.C.rows())),
      est_(parameterCount(config), static_cast<int>(config.C.rows()), config.hagglund,
           Eigen::VectorXd::Zero(parameterCount(config))),
      pfilter_(static_cast<int>(config.C.rows() * config.C.rows()), config.conditioning, config.T) {
  A_.setZero(n_, n_);
  B_.setZero(n_, m_);
  fixed_a_.setZero(n_ + 1);
  fixed_B_.setZero(m_, m_ * n_);
  for (int j = 1; j <= N_; ++j) fu_.emplace_back(m_, cfg_.conditioning.epsilon);
  for (int j = 0; j <= N_; ++j) fy_.emplace_back(m_, cfg_.conditioning.epsilon);
  Phi_.setZero(m_, np_);
  z_.setZero(m_);
  omega_.setZero(m_);
  theta_B1_.setZero(m_ * m_);
  theta_init_.setZero(np_);
  H_ = cfg_.H0;
  raw_B1_ = cfg_.H0;
}

void StepResponseIdentifier::refreshPlant(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& B) {
  if (have_plant_ && (A.array() == A_.array()).all() && (B.array() == B_.array()).all()) return;
  // Nominal: the fixed part is latched at switch-on, later plant changes are not seen.
  if (have_plant_ && cfg_.fixed_part == FixedPart::Nominal && adapting_) return;
  if (!ws_.compute(A, B, cfg_.C, cfg_.T)) {
    ++plant_rejections_;  // keep the last good fixed part
    return;
  }
  A_ = A;
  B_ = B;
  have_plant_ = true;
  for (int i = 0; i <= n_; ++i) fixed_a_(i) = ws_.a(i);
  for (int j = 1; j <= n_; ++j) fixed_B_.middleCols((j - 1) * m_, m_) = ws_.B(j);
}

void StepResponseIdentifier::initialTheta() {
  // Section 5.3.1: start from the parameter vector of the model's transfer matrix, with B_1 = H0.
  Eigen::VectorXd& theta0 = theta_init_;  // preallocated: this runs at the first sample
  theta0.setZero();
  for (int r = 0; r < m_; ++r)
    for (int c = 0; c < m_; ++c) theta0(r * m_ + c) = cfg_.H0(r, c);
  if (cfg_.mode == EstimationMode::Full) {
    for (int j = 2; j <= N_; ++j)
      for (int r = 0; r < m_; ++r)
        for (int c = 0; c < m_; ++c) theta0((j - 1) * m_ * m_ + r * m_ + c) = fixed_B_(r, (j - 1) * m_ + c);
    for (int j = 1; j <= N_; ++j) theta0(N_ * m_ * m_ + j - 1) = fixed_a_(j);
  }
  theta0 *= scale_.sf;
  est_.setTheta(theta0);
}

void StepResponseIdentifier::step(double t, const Eigen::Ref<const Eigen::VectorXd>& u_del,
                                  const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& y_del,
                                  const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& B) {
  refreshPlant(A, B);
  if (!started_) {
    initialTheta();  // needs the first plant for the full-order initial model
    started_ = true;
  }
  const bool adapt = t >= cfg_.switch_on - 1e-9 * (1.0 + cfg_.switch_on);

  // (4-13)..(4-15) on every lag: Delta_f x(k-j) from x(k-j) - x(k-j-1). Identical filters from
  // identical (zero) initial states give exactly the filtered-then-delayed signal.
  for (int j = 1; j <= N_; ++j)
    fu_[j - 1].step(u_del.segment((j - 1) * m_, m_), u_del.segment(j * m_, m_));
  fy_[0].step(y, y_del.head(m_));
  for (int j = 1; j <= N_; ++j)
    fy_[j].step(y_del.segment((j - 1) * m_, m_), y_del.segment(j * m_, m_));

  // Regressor rows phi_i (C-1), scaled by 1/SF (4-23); the estimated vector is SF theta.
  Phi_.setZero();
  omega_.setZero();
  z_ = fy_[0].value();
  const double inv_sf = 1.0 / scale_.sf;
  if (cfg_.mode == EstimationMode::B1) {
    for (int i = 0; i < m_; ++i) {
      Phi_.row(i).segment(i * m_, m_) = fu_[0].value().transpose() * inv_sf;
      // omega_i: the fixed part of (3-9), B_2..B_n and a_1..a_n of the current (or latched) plant.
      double w = 0.0;
      for (int j = 2; j <= N_; ++j) w += fixed_B_.row(i).segment((j - 1) * m_, m_).dot(fu_[j - 1].value());
      for (int j = 1; j <= N_; ++j) w -= fixed_a_(j) * fy_[j].value()(i);
      omega_(i) = w;
    }
  } else {
    for (int i = 0; i < m_; ++i) {
      for (int j = 1; j <= N_; ++j) {
        Phi_.row(i).segment((j - 1) * m_ * m_ + i * m_, m_) = fu_[j - 1].value().transpose() * inv_sf;
        Phi_(i, N_ * m_ * m_ + j - 1) = -fy_[j].value()(i) * inv_sf;
      }
    }
  }

  est_.step(Phi_, z_, omega_, adapt);

  const Eigen::VectorXd& theta = est_.theta();
  for (int r = 0; r < m_; ++r)
    for (int c = 0; c < m_; ++c) raw_B1_(r, c) = scale_.fromEstimator(theta(r * m_ + c));

  if (!adapt) {
    H_ = cfg_.H0;  // held until switch-on (5.3.1)
    return;
  }
  if (!adapting_) {
    adapting_ = true;
    Eigen::Map<Eigen::VectorXd> h0(theta_B1_.data(), m_ * m_);
    for (int r = 0; r < m_; ++r)
      for (int c = 0; c < m_; ++c) h0(r * m_ + c) = cfg_.H0(r, c);
    pfilter_.reset(theta_B1_);
  }
  for (int r = 0; r < m_; ++r)
    for (int c = 0; c < m_; ++c) theta_B1_(r * m_ + c) = raw_B1_(r, c);
  const Eigen::VectorXd& hf = pfilter_.step(theta_B1_);
  if (!hf.allFinite()) {
    ++filter_holds_;
    return;
  }
  for (int r = 0; r < m_; ++r)
    for (int c = 0; c < m_; ++c) H_(r, c) = hf(r * m_ + c);
}

}  // namespace adaptive
