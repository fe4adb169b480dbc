// Section 5.3: the parameter-adaptive law (ADAPT2 identifying B1 = H(T), CTRL recomputing its
// gains from the estimate).
//   5.3.1 no change: tracking as in the nominal design; the fault detector r(kT) stays below
//         r0 = 0.5.
//   5.3.3 change at 6 s: both criteria hold ("the tracking performance improves dramatically"
//         compared to the fixed gain); r exceeds r0 shortly after 6 s; the estimate of H moves
//         to the Mach 0.3 values; flaperon rate limiting only briefly.
//   5.3.2/5.3.4 noise: tracking kept without change; with the change the unscaled estimator
//         degrades late in the run, the scaled one (SF = 100) holds, also at 0.00573.
#include <gtest/gtest.h>

#include <cmath>

#include "superblock/lti.hpp"
#include "thesis_fixture.hpp"

namespace {

using thesis_test::performanceIndex;
using thesis_test::scenario;

constexpr double kR0 = 0.5;

double maxOver(const thesis_test::Run& r, const std::string& col, double t0, double t1) {
  const auto& t = r.col("time");
  const auto& v = r.col(col);
  double m = -1e300;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-9 && t[k] <= t1 + 1e-9) m = std::max(m, v[k]);
  return m;
}

double firstAbove(const thesis_test::Run& r, const std::string& col, double level, double t0) {
  const auto& t = r.col("time");
  const auto& v = r.col(col);
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && v[k] > level) return t[k];
  return 1e300;
}

// The true step-response matrix of a flight condition, from the scheduler's data (row-major).
Eigen::Vector4d trueH(int condition) {
  // Tables, B1 as printed (Appendix B: B1 = H(T)).
  static const double h[2][4] = {{.00206579, .00365134, -.3178785, -.0992575},
                                 {.000768645, .00068963, -.03246486, .00324069}};
  return Eigen::Vector4d(h[condition]);
}

TEST(Adaptive, NoChangeTracksAsNominalAndRaisesNoAlarm) {
  const auto& r = scenario("adaptive_no_change");
  ASSERT_TRUE(r.complete()) << r.dir;
  for (int i = 0; i < 2; ++i) EXPECT_LT(performanceIndex(r, i).worstExcess(1.0), 0.0) << "output " << i;
  EXPECT_LT(maxOver(r, "fault_r", 0.0, 10.0), kR0) << "Figure 5-33";
  // The estimate stays near the true Mach 0.9 H (its average, section 5.3.1).
  for (int k = 0; k < 4; ++k) {
    const auto& t = r.col("time");
    const auto& h = r.col("H_estimate[" + std::to_string(k) + "]");
    double mean = 0;
    int n = 0;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (t[j] >= 2.0) {
        mean += h[j];
        ++n;
      }
    mean /= n;
    EXPECT_NEAR(mean, trueH(0)(k), 0.25 * std::abs(trueH(0)(k))) << "h element " << k;
  }
}

TEST(Adaptive, ParameterChangeKeepsBothCriteria) {
  const auto& r = scenario("adaptive_parameter_change");
  ASSERT_TRUE(r.complete()) << r.dir;
  const auto gamma = performanceIndex(r, 0), q = performanceIndex(r, 1);
  EXPECT_LT(gamma.worstExcess(1.0), 0.0) << "Figure 5-60";
  EXPECT_LT(q.worstExcess(1.0), 0.0) << "Figure 5-62";
  // Dramatic improvement over the fixed gain's pitch-rate index (Figure 5-4).
  EXPECT_LT(q.finalErr(), 0.5 * performanceIndex(scenario("fixed_gain_parameter_change"), 1).finalErr());
}

TEST(Adaptive, ParameterChangeIsDetectedAndIdentified) {
  const auto& r = scenario("adaptive_parameter_change");
  EXPECT_LT(maxOver(r, "fault_r", 0.0, 6.0), kR0) << "no alarm before the change";
  const double alarm = firstAbove(r, "fault_r", kR0, 6.0);
  EXPECT_GT(alarm, 6.0);
  EXPECT_LT(alarm, 7.0) << "Figure 5-67: r exceeds r0 shortly after 6 s";
  // Figures 5-68..5-74: the estimate moves from the Mach 0.9 to the Mach 0.3 values.
  for (int k = 0; k < 4; ++k) {
    const std::string col = "H_estimate[" + std::to_string(k) + "]";
    EXPECT_NEAR(r.valueAt(col, 5.9), trueH(0)(k), 0.25 * std::abs(trueH(0)(k))) << col;
    const double late = r.valueAt(col, 10.0);
    EXPECT_LT(std::abs(late - trueH(1)(k)), std::abs(late - trueH(0)(k))) << col << " closer to Mach 0.3";
  }
  for (int k : {0, 2})  // the two large elements (elevator column) to within 30 %
    EXPECT_NEAR(r.valueAt("H_estimate[" + std::to_string(k) + "]", 10.0), trueH(1)(k),
                0.3 * std::abs(trueH(1)(k)));
}

TEST(Adaptive, ParameterChangeFlaperonRateLimitingIsBrief) {
  const auto& r = scenario("adaptive_parameter_change");
  EXPECT_LT(r.metrics("ac/flaperon/monitor").at("time_at_rate_limit").get<double>(), 0.3);
  EXPECT_EQ(r.metrics("ac/elevator/monitor").at("time_at_position_limit").get<double>(), 0.0);
}

TEST(AdaptiveNoise, NoChangeWithNoiseKeepsTracking) {
  const auto& r = scenario("adaptive_no_change_noise_0.00181");
  ASSERT_TRUE(r.complete()) << r.dir;
  for (int i = 0; i < 2; ++i) EXPECT_LT(performanceIndex(r, i).worstExcess(1.0), 0.0) << "output " << i;
}

TEST(AdaptiveNoise, ScaledEstimatorHoldsWhereUnscaledDegrades) {
  const auto& unscaled = scenario("adaptive_parameter_change_noise_0.00181_unscaled");
  const auto& scaled = scenario("adaptive_parameter_change_noise_0.00181_scaled");
  ASSERT_TRUE(scaled.complete()) << scaled.dir;
  for (int i = 0; i < 2; ++i) EXPECT_LT(performanceIndex(scaled, i).worstExcess(1.0), 0.0) << "output " << i;
  // Unscaled: "very similar until the last few seconds, where the closed-loop system develops an
  // instability": worse late-run pitch-rate tracking and more surface-rate activity than scaled.
  EXPECT_GT(unscaled.maxAbs("surface_rates[1]", 8.0, 10.0), scaled.maxAbs("surface_rates[1]", 8.0, 10.0));
  EXPECT_GT(performanceIndex(unscaled, 1).finalErr(), performanceIndex(scaled, 1).finalErr());
}

TEST(AdaptiveNoise, ScaledEstimatorAtHigherNoiseStillSatisfactory) {
  const auto& r = scenario("adaptive_parameter_change_noise_0.00573_scaled");
  ASSERT_TRUE(r.complete()) << r.dir;
  for (int i = 0; i < 2; ++i) EXPECT_LT(performanceIndex(r, i).worstExcess(1.0), 0.0) << "output " << i;
}

}  // namespace
