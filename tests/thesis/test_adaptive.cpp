// Section 5.3: the parameter-adaptive law (ADAPT2 identifying B1 = H(T), CTRL recomputing its
// gains from the estimate). What holds is asserted as the thesis states it; where our run
// differs, the test asserts the difference documented in docs/reproduction.md (so the document
// cannot silently go stale), named DiffersFromThesis...
#include <gtest/gtest.h>

#include <cmath>

#include "thesis_runs.hpp"

namespace {

using thesis_test::kCriterionFrom;
using thesis_test::performanceIndex;
using thesis_test::scenario;

constexpr double kR0 = 0.5;  // fault detector threshold, Table 4-3

double firstAbove(const thesis_test::Result& r, const std::string& col, double level, double t0) {
  const auto& t = r.column("time");
  const auto& v = r.column(col);
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && v[k] > level) return t[k];
  return 1e300;
}

// B1 = H(T) as printed in Tables A-2 (Mach 0.9) and A-3 (Mach 0.3), row-major.
const double kH[2][4] = {{.00206579, .00365134, -.3178785, -.0992575},
                         {.000768645, .00068963, -.03246486, .00324069}};

void expectBothCriteria(const thesis_test::Result& r) {
  for (int i = 0; i < 2; ++i)
    EXPECT_LT(performanceIndex(r, i).worstExcess(kCriterionFrom), 0.0) << "output " << i;
}

// ---- 5.3.1 fixed plant dynamics ----

TEST(Adaptive, NoChangeTracksAsNominal) {
  const auto& r = scenario("adaptive_no_change");
  ASSERT_TRUE(r.complete());
  expectBothCriteria(r);
  // "Their average values remain close to the actual parameters" (Figures 5-34..5-40).
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(r.series("H_estimate[" + std::to_string(k) + "]").window(2.0, 10.0).mean(), kH[0][k],
                0.15 * std::abs(kH[0][k])) << "h element " << k;
}

TEST(Adaptive, DiffersFromThesisNoChangeFaultDetectorCrossesR0) {
  // Figure 5-33: r(kT) "remains at all times below the selected threshold". Ours crosses r0
  // after the abrupt reversals of our command (first near 3 s) although nothing changed.
  const auto& r = scenario("adaptive_no_change");
  EXPECT_GT(r.series("fault_r").window(0.0, 10.0).max(), kR0);
  EXPECT_LT(r.series("fault_r").window(2.0, 10.0).mean(), kR0) << "but not persistently";
}

// ---- 5.3.3 plant parameter change ----

TEST(Adaptive, ParameterChangeKeepsBothCriteria) {
  const auto& r = scenario("adaptive_parameter_change");
  ASSERT_TRUE(r.complete());
  expectBothCriteria(r);
  // "The tracking performance improves dramatically" over the fixed gain (Figures 5-3/5-4).
  EXPECT_LT(performanceIndex(r, 1).finalErr(),
            0.5 * performanceIndex(scenario("fixed_gain_parameter_change"), 1).finalErr());
}

TEST(Adaptive, ParameterChangeIsDetectedShortlyAfterSixSeconds) {
  const auto& r = scenario("adaptive_parameter_change");
  const double alarm = firstAbove(r, "fault_r", kR0, 6.0);
  // Figure 5-67: r exceeds r0 shortly after the change; Section 4.4.3: gamma2 = 0.95 "only
  // introduces a detection delay between 20 and 30 samples" (T = 0.01 s).
  EXPECT_GE(alarm, 6.0 + 0.01);
  EXPECT_LE(alarm, 6.0 + 30 * 0.01 + 1e-9) << "detected more than 30 samples after the change";
}

TEST(Adaptive, ParameterChangeEstimateMovesToMachThreeValues) {
  const auto& r = scenario("adaptive_parameter_change");
  // The estimate over the last second, not at one instant: perturbing the anti-aliasing pole by
  // 1e-12..1e-10 (relative) moves h21 at t = 10 s between -0.0263 and -0.0298 (true -0.0325) but
  // its mean over 9..10 s only between -0.0307 and -0.0322 (the loop amplifies round-off).
  for (int k = 0; k < 4; ++k) {
    const std::string col = "H_estimate[" + std::to_string(k) + "]";
    EXPECT_NEAR(r.series(col).nearest(5.99), kH[0][k], 0.05 * std::abs(kH[0][k])) << col << " before";
    const double late = r.series(col).window(9.0, 10.0).mean();
    EXPECT_LT(std::abs(late - kH[1][k]), 0.1 * std::abs(late - kH[0][k])) << col << " after";
    EXPECT_GT(late * kH[1][k], 0.0) << col << ": h22 changes sign at Mach 0.3";
  }
  for (int k : {0, 1, 2})  // to within 15 % (h22 is ten times smaller than its noise-free jitter)
    EXPECT_NEAR(r.series("H_estimate[" + std::to_string(k) + "]").window(9.0, 10.0).mean(), kH[1][k], 0.15 * std::abs(kH[1][k]));
}

TEST(Adaptive, ParameterChangeFlaperonRateLimitingIsBrief) {
  const auto& r = scenario("adaptive_parameter_change");
  const double t = r.metrics("ac/flaperon/monitor").at("time_at_rate_limit").get<double>();
  EXPECT_GT(t, 0.0) << "the flaperon does reach its rate limit after the change";
  EXPECT_LT(t, 0.5) << "but only briefly";
  EXPECT_EQ(r.metrics("ac/elevator/monitor").at("time_at_rate_limit").get<double>(), 0.0);
}

// ---- 5.3.2 / 5.3.4 sensor noise ----

TEST(AdaptiveNoise, NoChangeWithNoiseKeepsTrackingAndBiasesTheFaultSignal) {
  const auto& r = scenario("adaptive_no_change_noise_0.00181");
  ASSERT_TRUE(r.complete());
  expectBothCriteria(r);
  // Figure 5-50: the mean of r(kT) shifts from about zero to about -0.5 (colored noise bias).
  EXPECT_LT(r.series("fault_r").window(3.0, 10.0).mean(), -0.2);
  EXPECT_GT(scenario("adaptive_no_change").series("fault_r").window(3.0, 10.0).mean(), 0.0);
}

TEST(AdaptiveNoise, DiffersFromThesisUnscaledHoldsAndScaledDegrades) {
  // Thesis 5.3.4: unscaled -> instability in the last seconds; scaled (SF = 100) -> stable, both
  // criteria met. Ours is the other way round: the unscaled run keeps both criteria, the scaled
  // estimator hardly moves after the change (its P stays near a I until ~7 s) and the
  // pitch-rate criterion fails from about 7.7 s.
  const auto& unscaled = scenario("adaptive_parameter_change_noise_0.00181_unscaled");
  const auto& scaled = scenario("adaptive_parameter_change_noise_0.00181_scaled");
  ASSERT_TRUE(unscaled.complete() && scaled.complete());
  expectBothCriteria(unscaled);
  EXPECT_LT(performanceIndex(scaled, 0).worstExcess(kCriterionFrom), 0.0);
  EXPECT_GT(performanceIndex(scaled, 1).worstExcess(kCriterionFrom), 0.0);
  EXPECT_GT(performanceIndex(scaled, 1).firstViolation(kCriterionFrom), 7.0);
}

TEST(AdaptiveNoise, DiffersFromThesisScaledAtHigherNoise) {
  // Thesis: still satisfactory at 0.00573 with SF = 100. Ours: gamma holds, pitch rate fails late.
  const auto& r = scenario("adaptive_parameter_change_noise_0.00573_scaled");
  ASSERT_TRUE(r.complete());
  EXPECT_LT(performanceIndex(r, 0).worstExcess(kCriterionFrom), 0.0);
  EXPECT_GT(performanceIndex(r, 1).firstViolation(kCriterionFrom), 7.0);
  EXPECT_LT(performanceIndex(r, 1).firstViolation(kCriterionFrom), 10.0);
}

}  // namespace
