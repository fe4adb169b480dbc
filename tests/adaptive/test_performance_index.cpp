// P-INDX, eq (4-10), on analytic signals.
#include <gtest/gtest.h>

#include <cmath>

#include "adaptive/performance_index.hpp"

namespace {

using adaptive::PerformanceIndex;
using Eigen::Vector2d;

// (1/t) int_{0.01}^{t} c |sin s| ds for t <= pi.
double averageAbsSin(double c, double t) { return c * (std::cos(0.01) - std::cos(t)) / t; }

TEST(PerformanceIndex, TenPercentErrorEqualsTheLimit) {
  // y_m = sin t, y_h = 0.9 sin t (output 1) and y_h = 0.8 sin t (output 2): the error is
  // exactly 1 and 2 times the limit 0.1 |y_m|; averages against the closed form.
  PerformanceIndex p(2);
  const double T = 0.01;
  for (int k = 0; k <= 300; ++k) {
    const double t = k * T, s = std::sin(t);
    p.step(t, Vector2d(s, s), Vector2d(0.9 * s, 0.8 * s));
  }
  const double t = 3.0, exact = averageAbsSin(0.1, t);
  EXPECT_NEAR(p.limit()(0), exact, 1e-6);  // trapezoid error ~ T^2/12 * max|f''|
  EXPECT_NEAR(p.error()(0), exact, 1e-6);
  EXPECT_NEAR(p.error()(0) / p.limit()(0), 1.0, 1e-12);
  EXPECT_NEAR(p.error()(1) / p.limit()(1), 2.0, 1e-12);
  EXPECT_FALSE(p.met(1));
}

TEST(PerformanceIndex, StartsAtTenMillisecondsAndDividesByT) {
  // Samples before t = 0.01 are ignored; from there the running integral is divided by t.
  PerformanceIndex p(1);
  Eigen::VectorXd ym(1), yh(1);
  ym << 100.0;
  yh << -100.0;
  p.step(0.0, ym, yh);  // ignored
  ym << 1.0;
  yh << 0.97;
  for (int k = 1; k <= 101; ++k) p.step(k * 0.01, ym, yh);
  // Constant signals: error = 0.03 (t - 0.01)/t, limit = 0.1 (t - 0.01)/t at t = 1.01.
  EXPECT_NEAR(p.error()(0), 0.03 * 1.0 / 1.01, 1e-14);
  EXPECT_NEAR(p.limit()(0), 0.1 * 1.0 / 1.01, 1e-14);
  EXPECT_TRUE(p.met(0));
}

}  // namespace
