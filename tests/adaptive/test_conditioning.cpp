// Section 4.4.5 filters: (4-13)..(4-15) perturbation filter, (4-16)..(4-21) parameter filter.
#include <gtest/gtest.h>

#include <cmath>

#include "adaptive/data_conditioning.hpp"

namespace {

using adaptive::ConditioningConfig;
using adaptive::ParameterFilter;
using adaptive::PerturbationFilter;
using adaptive::TustinLowPass;
using Eigen::VectorXd;

VectorXd v1(double x) { return VectorXd::Constant(1, x); }

TEST(TustinLowPass, UnitDcGainAndFirstOrderStepResponse) {
  const double omega = 2.25, T = 0.01;
  const TustinLowPass lp = TustinLowPass::design(omega, T);
  EXPECT_NEAR(lp.c1 + 2.0 * lp.c2, 1.0, 1e-15);  // DC gain c2 * 2 / (1 - c1) = 1
  EXPECT_NEAR(lp.c1, (2.0 - omega * T) / (2.0 + omega * T), 1e-15);
  // Step (0 before k = 1, 1 from k = 1): the trapezoid sees a ramp over the first interval, so
  // the response matches the continuous one of a step at t = T/2, 1 - exp(-omega (t - T/2)),
  // to O((omega T)^2).
  double y = 0.0, x_prev = 0.0, worst = 0.0;
  for (int k = 1; k <= 400; ++k) {
    y = lp.c1 * y + lp.c2 * (1.0 + x_prev);
    x_prev = 1.0;
    worst = std::max(worst, std::abs(y - (1.0 - std::exp(-omega * (k * T - T / 2)))));
  }
  EXPECT_LT(worst, (omega * T) * (omega * T));
  EXPECT_NEAR(y, 1.0 - std::exp(-omega * 3.995), 1e-4);
}

TEST(ParameterFilter, ConstantEstimateIsPassedUnchanged) {
  ConditioningConfig cfg;
  ParameterFilter f(2, cfg, 0.01);
  VectorXd theta(2);
  theta << -0.3178785, 0.00365134;
  f.reset(theta);
  for (int k = 0; k < 1000; ++k) f.step(theta);
  EXPECT_NEAR(f.value()(0), theta(0), 1e-13);
  EXPECT_NEAR(f.value()(1), theta(1), 1e-15);
}

TEST(ParameterFilter, RateLimiterAllowsXiPercentOfTheLastInput) {
  // (4-21b, c): each step the rate-limited estimate moves at most Xi = 25 % of |last input|.
  ConditioningConfig cfg;
  ParameterFilter f(1, cfg, 0.01);
  f.reset(v1(1.0));
  f.step(v1(2.0));
  EXPECT_DOUBLE_EQ(f.rateLimited()(0), 1.25);  // limit from the last input 1.0
  f.step(v1(2.0));
  EXPECT_DOUBLE_EQ(f.rateLimited()(0), 1.75);  // limit from the last input 2.0
  f.step(v1(2.0));
  EXPECT_DOUBLE_EQ(f.rateLimited()(0), 2.0);
  // Through zero: from 1 to -1 the limit follows |last input| = 1 after the first step.
  f.reset(v1(1.0));
  double expected = 1.0;
  for (int k = 0; k < 10; ++k) {
    f.step(v1(-1.0));
    expected = std::max(-1.0, expected - 0.25);
    EXPECT_DOUBLE_EQ(f.rateLimited()(0), expected) << "k = " << k;
  }
}

TEST(ParameterFilter, BypassNearZeroPreventsLockOn) {
  // (4-21a, d): with |last input| <= Lambda the limiter is bypassed; otherwise a zero last input
  // would give a zero rate limit and the filter would lock on to 0.
  ConditioningConfig cfg;
  ParameterFilter f(1, cfg, 0.01);
  f.reset(v1(0.0));
  f.step(v1(0.02));
  EXPECT_EQ(f.rateLimited()(0), 0.02);
  f.reset(v1(5e-7));
  f.step(v1(-0.3));
  EXPECT_EQ(f.rateLimited()(0), -0.3);
  f.reset(v1(2e-6));  // just outside the band: limited to 25 % of 2e-6
  f.step(v1(-0.3));
  EXPECT_DOUBLE_EQ(f.rateLimited()(0), 2e-6 - 0.5e-6);
  // The low-pass then follows (4-21e).
  const TustinLowPass lp = f.lowPass();
  EXPECT_DOUBLE_EQ(f.value()(0), lp.c1 * 2e-6 + lp.c2 * ((2e-6 - 0.5e-6) + 2e-6));
}

TEST(PerturbationFilter, DifferenceThenFirstOrderLowPass) {
  // Delta = x(k) - x(k-1) (4-13), Delta_f = (1 - eps) Delta_f + eps Delta (4-15): unit DC gain on
  // the difference, so a ramp of slope c gives Delta_f -> c, and a constant gives 0.
  PerturbationFilter f(2, 0.2);
  VectorXd prev = VectorXd::Zero(2), cur(2);
  for (int k = 1; k <= 200; ++k) {
    cur << 0.5 * k, 7.0;  // ramp and (after the first step) constant
    f.step(cur, prev);
    if (k == 1) {
      EXPECT_DOUBLE_EQ(f.value()(0), 0.2 * 0.5);
      EXPECT_DOUBLE_EQ(f.value()(1), 0.2 * 7.0);
    }
    prev = cur;
  }
  EXPECT_NEAR(f.value()(0), 0.5, 1e-15);
  EXPECT_NEAR(f.value()(1), 0.0, 1e-15);
}

TEST(PerturbationFilter, FilteringDelayedSamplesEqualsDelayingTheFiltered) {
  // The identifier filters each delayed sample pair with its own filter (DEL U / DEL Y give the
  // raw delayed samples). From zero initial states this is exactly the delayed filtered signal.
  PerturbationFilter f0(1, 0.2), f3(1, 0.2);
  std::vector<double> x(60), f0_out(60);
  for (int k = 0; k < 60; ++k) x[k] = std::sin(0.3 * k) + 0.01 * k * k;
  auto at = [&](int k) { return k < 0 ? 0.0 : x[k]; };
  for (int k = 0; k < 60; ++k) {
    f0_out[k] = f0.step(v1(at(k)), v1(at(k - 1)))(0);
    const double lag3 = f3.step(v1(at(k - 3)), v1(at(k - 4)))(0);
    EXPECT_EQ(lag3, k >= 3 ? f0_out[k - 3] : 0.0) << "k = " << k;
  }
}

TEST(Conditioning, RejectsBadValues) {
  ConditioningConfig cfg;
  cfg.epsilon = 0.0;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
  cfg = ConditioningConfig{};
  cfg.omega = -1.0;
  EXPECT_THROW(ParameterFilter(2, cfg, 0.01), std::invalid_argument);
  EXPECT_THROW(PerturbationFilter(0, 0.2), std::invalid_argument);
}

}  // namespace
