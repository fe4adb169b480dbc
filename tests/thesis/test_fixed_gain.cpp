// Section 5.2: the fixed-gain law of Table 4-2 (Sigma = diag(0.3, 0.7), rho = 0.8, H(T) of
// Mach 0.9) with the plant switched to Mach 0.3 at 6 s.
//   5.2.1: the flight-path criterion of eq (4-10) holds, the pitch-rate criterion is violated
//          after the change, the surfaces stay well within their position and rate limits.
//   5.2.2: sensor noise (0.0573 and 0.314 deg, deg/s) raises the surface rate activity; "the
//          effect on tracking performance, however, is hardly noticeable" and the rates stay
//          below their limits. DIFFERS here (docs/reproduction.md): K1 = H^-1 Sigma maps a gamma
//          error into the flaperon with about 100 deg/deg, so 0.0573 deg of noise at 100 Hz asks
//          for ~6 deg of flaperon jitter every 10 ms, which the 44 rad/s actuator follows only at
//          its 78 deg/s rate limit; the pitch-rate index roughly doubles, and at 0.314 deg both
//          criteria fail.
#include <gtest/gtest.h>

#include <cmath>

#include "thesis_runs.hpp"

namespace {

using thesis_test::kCriterionFrom;
using thesis_test::performanceIndex;
using thesis_test::scenario;


TEST(FixedGain, ParameterChangeKeepsGammaButViolatesPitchRate) {
  const auto& r = scenario("fixed_gain_parameter_change");
  ASSERT_TRUE(r.complete());
  const auto gamma = performanceIndex(r, 0), q = performanceIndex(r, 1);
  EXPECT_LT(gamma.worstExcess(kCriterionFrom), 0.0) << "gamma criterion (Figure 5-2)";
  EXPECT_LT(gamma.finalErr(), 0.5 * gamma.finalLim());
  const double violated = q.firstViolation(kCriterionFrom);
  EXPECT_GT(violated, 6.0) << "pitch rate tracks while at Mach 0.9";
  EXPECT_LT(violated, 10.0) << "pitch-rate criterion violated after the change (Figure 5-4)";
  EXPECT_GT(q.finalErr(), 1.5 * q.finalLim());
}

TEST(FixedGain, ParameterChangeSurfacesWithinLimits) {
  const auto& r = scenario("fixed_gain_parameter_change");
  for (const char* s : {"ac/elevator/monitor", "ac/flaperon/monitor"}) {
    const auto& m = r.metrics(s);
    EXPECT_EQ(m.at("time_at_position_limit").get<double>(), 0.0) << s;
    EXPECT_EQ(m.at("time_at_rate_limit").get<double>(), 0.0) << s;
  }
  EXPECT_LT(r.metrics("ac/elevator/monitor").at("max_abs_rate").get<double>(), 0.75 * 90.0);
  EXPECT_LT(r.metrics("ac/flaperon/monitor").at("max_abs_rate").get<double>(), 0.75 * 78.0);
}

class FixedGainNoise : public ::testing::TestWithParam<const char*> {};

TEST_P(FixedGainNoise, RaisesSurfaceRateActivity) {
  const auto& clean = scenario("fixed_gain_parameter_change");
  const auto& noisy = scenario(GetParam());
  ASSERT_TRUE(noisy.complete());
  for (int i = 0; i < 2; ++i) {
    const std::string col = "surface_rates[" + std::to_string(i) + "]";
    EXPECT_GT(noisy.series(col).window(0.5, 10.0).rms(), 4.0 * clean.series(col).window(0.5, 10.0).rms()) << col;
  }
}

TEST_P(FixedGainNoise, DiffersFromThesisTheRatesSaturate) {
  const auto& noisy = scenario(GetParam());
  EXPECT_GT(noisy.metrics("ac/flaperon/monitor").at("time_at_rate_limit").get<double>(), 5.0);
  EXPECT_GT(noisy.metrics("ac/elevator/monitor").at("time_at_rate_limit").get<double>(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Section522, FixedGainNoise,
                         ::testing::Values("fixed_gain_parameter_change_noise_0.0573",
                                           "fixed_gain_parameter_change_noise_0.314"));

TEST(FixedGainNoise, AtTheLowerLevelGammaTrackingBarelyChanges) {
  const auto& clean = scenario("fixed_gain_parameter_change");
  const auto& noisy = scenario("fixed_gain_parameter_change_noise_0.0573");
  const auto a = performanceIndex(clean, 0), b = performanceIndex(noisy, 0);
  EXPECT_LT(b.worstExcess(kCriterionFrom), 0.0) << "gamma criterion still holds";
  EXPECT_LT(b.finalErr() - a.finalErr(), 0.2 * a.finalLim());
  // DIFFERS: the pitch-rate index at least doubles (the thesis: hardly noticeable).
  EXPECT_GT(performanceIndex(noisy, 1).finalErr(), 1.8 * performanceIndex(clean, 1).finalErr());
}

TEST(FixedGainNoise, DiffersFromThesisAtTheHigherLevelTrackingFails) {
  const auto& noisy = scenario("fixed_gain_parameter_change_noise_0.314");
  EXPECT_GT(performanceIndex(noisy, 0).finalErr(), performanceIndex(noisy, 0).finalLim());
  EXPECT_GT(performanceIndex(noisy, 1).finalErr(), 10 * performanceIndex(noisy, 1).finalLim());
}

}  // namespace
