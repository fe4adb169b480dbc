// Signal conditioning of Section 4.4.5: input/output perturbations by differences (4-13, 4-14),
// the perturbation low-pass (4-15), the parameter-estimate filter (a percentage rate limiter
// followed by a Tustin first-order low-pass, (4-16)..(4-21)), and the scaling (4-22, 4-23).
#pragma once

#include <Eigen/Dense>

namespace adaptive {

struct ConditioningConfig {
  double epsilon = 0.2;   // perturbation filter constant (4-15), Table 4-3
  double omega = 2.25;    // parameter filter pole, rad/s (4-16), Table 4-3
  double xi = 25.0;       // rate limit, percent of the last input (4-21b), Table 4-3
  double lambda = 1e-6;   // rate-limiter bypass band around zero (4-21a)
  void validate() const;  // throws std::invalid_argument naming the field
};

// (4-13)/(4-14) then (4-15), elementwise: Delta = x(k) - x(k-1), Delta_f(k) = (1 - eps)
// Delta_f(k-1) + eps Delta(k). The same epsilon must be used on u and y to keep the plant's
// input-output relation (the filter is applied to both sides of the difference equation).
class PerturbationFilter {
 public:
  PerturbationFilter(int width, double epsilon);
  // Returns Delta_f(k) given x(k) and x(k-1).
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& current,
                              const Eigen::Ref<const Eigen::VectorXd>& previous);
  const Eigen::VectorXd& value() const { return filtered_; }
  void reset() { filtered_.setZero(); }

 private:
  double epsilon_;
  Eigen::VectorXd filtered_;
};

// Tustin (s = (2/T)(z-1)/(z+1)) of omega/(s + omega) (4-16, 4-17): the OCR lost the symbols of
// (4-19), (4-20); from the transform, c1 = (2 - omega T)/(2 + omega T), c2 = omega T/(2 + omega T),
// so c1 + 2 c2 = 1 (unit DC gain).
struct TustinLowPass {
  double c1 = 0.0, c2 = 0.0;
  static TustinLowPass design(double omega, double T);
};

// (4-21a)..(4-21e), elementwise on the parameter estimates.
class ParameterFilter {
 public:
  ParameterFilter(int width, const ConditioningConfig& config, double T);
  // Start from a known estimate: all filter states at theta0 (the output is theta0).
  void reset(const Eigen::Ref<const Eigen::VectorXd>& theta0);
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& theta);
  const Eigen::VectorXd& value() const { return filtered_; }
  const Eigen::VectorXd& rateLimited() const { return limited_; }
  const TustinLowPass& lowPass() const { return lp_; }

 private:
  double xi_, lambda_;
  TustinLowPass lp_;
  Eigen::VectorXd last_input_, limited_, filtered_;
};

// (4-22), (4-23): y = (SF theta)'(phi / SF): estimate SF theta from phi / SF. SF = 1 is the
// unscaled algorithm, SF = 1/T = 100 the thesis' scaled one.
struct Scaling {
  double sf = 1.0;
  double toEstimator(double theta) const { return theta * sf; }
  double fromEstimator(double theta_scaled) const { return theta_scaled / sf; }
  double regressor(double phi) const { return phi / sf; }
};

}  // namespace adaptive
