// Appendix D, time-response checks with decoupled commands at Mach 0.9, fixed-gain law:
//   D-1..D-8   gamma command clipped at 2 deg: no noticeable tracking degradation.
//   D-9..D-16  gamma command 0, no INTLIM: gamma stays near zero, the flaperon goes to its
//              position limit and pitch rate suffers a short instability.
//   D-17..D-24 the same with INTLIM: less time at the limit, better tracking afterwards.
//   D-25..D-32 pitch-rate command 0, INTLIM: good flight-path tracking, brief flaperon
//              saturation.
#include <gtest/gtest.h>

#include "thesis_runs.hpp"

namespace {

using thesis_test::kCriterionFrom;
using thesis_test::performanceIndex;
using thesis_test::scenario;

double flaperonAtLimit(const thesis_test::Result& r) {
  return r.metrics("ac/flaperon/monitor").at("time_at_position_limit").get<double>();
}

TEST(AppendixD, ClippedGammaCommandTracksWell) {
  const auto& r = scenario("decoupled_gamma_clipped");
  ASSERT_TRUE(r.complete());
  EXPECT_DOUBLE_EQ(r.series("command[0]").maxAbs(), 2.0) << "the clip is active";
  for (int i = 0; i < 2; ++i)
    EXPECT_LT(performanceIndex(r, i).worstExcess(kCriterionFrom), 0.0) << "output " << i;
  EXPECT_EQ(flaperonAtLimit(r), 0.0);
}

TEST(AppendixD, ZeroGammaCommandSaturatesTheFlaperonWithoutIntlim) {
  const auto& r = scenario("decoupled_gamma_zero_no_intlim");
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(r.series("command[0]").maxAbs(), 0.0);
  // Gamma stays near its zero command (D-9): within 15 % of the original command's peak.
  EXPECT_LT(r.series("response[0]").maxAbs(), 0.15 * scenario("fixed_gain_parameter_change").series("command[0]").maxAbs());
  EXPECT_GT(flaperonAtLimit(r), 0.5) << "the flaperon at its position limit (D-15)";
  // The pitch-rate "short period of instability" while it is there (D-11, D-12).
  EXPECT_GT(performanceIndex(r, 1).worstExcess(kCriterionFrom), 0.0);
}

TEST(AppendixD, IntlimShortensTheSaturationAndImprovesTracking) {
  const auto& without = scenario("decoupled_gamma_zero_no_intlim");
  const auto& with = scenario("decoupled_gamma_zero_intlim");
  EXPECT_LT(flaperonAtLimit(with), flaperonAtLimit(without)) << "D-23 vs D-15";
  EXPECT_LT(performanceIndex(with, 1).finalErr(), 0.8 * performanceIndex(without, 1).finalErr());
  EXPECT_GT(with.metrics("ctrl/law").at("intlim_time").get<double>(), 0.0) << "INTLIM acted";
  EXPECT_EQ(without.metrics("ctrl/law").at("intlim_time").get<double>(), 0.0);
}

TEST(AppendixD, ZeroPitchRateCommandTracksWithBriefSaturation) {
  const auto& r = scenario("decoupled_q_zero_intlim");
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(r.series("command[1]").maxAbs(), 0.0);
  const auto gamma = performanceIndex(r, 0);
  EXPECT_LT(gamma.finalErr(), 0.6 * gamma.finalLim()) << "gamma tracking good (D-26)";
  const double t = flaperonAtLimit(r);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1.0) << "brief";
}

}  // namespace
