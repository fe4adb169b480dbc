// P-INDX, eq (4-10): for each output i, from t = 0.01 s on,
//   error_i(t) = (1/t) int_{0.01}^{t} |y_m,i - y_h,i| dt,   limit_i(t) = (1/t) int_{0.01}^{t} |0.1 y_m,i| dt,
// and the model-following criterion is met when error_i <= limit_i. The integrals use the
// trapezoid rule on the sample grid (exact for signals linear between samples).
#pragma once

#include <Eigen/Dense>

namespace adaptive {

class PerformanceIndex {
 public:
  // start: lower integration limit (0.01 s in the thesis); fraction: 0.1 (ten percent).
  PerformanceIndex(int outputs, double start = 0.01, double fraction = 0.1);

  // One sample at time t (increasing). Samples before `start` are ignored.
  void step(double t, const Eigen::Ref<const Eigen::VectorXd>& y_model,
            const Eigen::Ref<const Eigen::VectorXd>& y_host);

  const Eigen::VectorXd& error() const { return error_; }  // running averages at the last sample
  const Eigen::VectorXd& limit() const { return limit_; }
  bool met(int i) const { return error_(i) <= limit_(i); }

 private:
  double start_, fraction_;
  bool started_ = false;
  double t_prev_ = 0.0;
  Eigen::VectorXd e_prev_, l_prev_, e_int_, l_int_, error_, limit_;
};

}  // namespace adaptive
