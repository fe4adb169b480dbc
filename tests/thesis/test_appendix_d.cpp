// Appendix D, time-response checks with decoupled commands at Mach 0.9, fixed-gain law:
//   D-1..D-8   gamma command clipped at 2 deg: no noticeable tracking degradation.
//   D-9..D-16  gamma command 0, no INTLIM: gamma tracks, the flaperon goes to its position
//              limit and pitch rate suffers a short instability.
//   D-17..D-24 the same with INTLIM: the flaperon spends considerably less time at its limit.
//   D-25..D-32 pitch-rate command 0, INTLIM: good tracking, a brief flaperon saturation.
#include <gtest/gtest.h>

#include "thesis_fixture.hpp"

namespace {

using thesis_test::performanceIndex;
using thesis_test::scenario;

double flaperonAtLimit(const thesis_test::Run& r) {
  return r.metrics("ac/flaperon/monitor").at("time_at_position_limit").get<double>();
}

TEST(AppendixD, ClippedGammaCommandTracksWell) {
  const auto& r = scenario("decoupled_gamma_clipped");
  ASSERT_TRUE(r.complete()) << r.dir;
  EXPECT_LE(r.maxAbs("command[0]"), 2.0 + 1e-12);
  EXPECT_GT(r.maxAbs("command[0]"), 2.0 - 1e-9) << "the clip is active";
  for (int i = 0; i < 2; ++i) EXPECT_LT(performanceIndex(r, i).worstExcess(1.0), 0.0) << "output " << i;
}

TEST(AppendixD, ZeroGammaCommandSaturatesTheFlaperonWithoutIntlim) {
  const auto& r = scenario("decoupled_gamma_zero_no_intlim");
  ASSERT_TRUE(r.complete()) << r.dir;
  EXPECT_EQ(r.maxAbs("command[0]"), 0.0);
  EXPECT_LT(r.maxAbs("response[0]"), 1.0) << "gamma stays near its zero command (D-9)";
  EXPECT_GT(flaperonAtLimit(r), 0.1) << "the flaperon at its position limit (D-15)";
}

TEST(AppendixD, IntlimShortensTheSaturation) {
  const double without = flaperonAtLimit(scenario("decoupled_gamma_zero_no_intlim"));
  const double with = flaperonAtLimit(scenario("decoupled_gamma_zero_intlim"));
  EXPECT_LT(with, 0.7 * without) << "D-23 vs D-15";
  // And the pitch-rate tracking that follows is better.
  EXPECT_LT(performanceIndex(scenario("decoupled_gamma_zero_intlim"), 1).finalErr(),
            performanceIndex(scenario("decoupled_gamma_zero_no_intlim"), 1).finalErr());
}

TEST(AppendixD, ZeroPitchRateCommandTracksWithBriefSaturation) {
  const auto& r = scenario("decoupled_q_zero_intlim");
  ASSERT_TRUE(r.complete()) << r.dir;
  EXPECT_EQ(r.maxAbs("command[1]"), 0.0);
  EXPECT_LT(performanceIndex(r, 0).worstExcess(1.0), 0.0) << "gamma tracking good (D-26)";
  const double t = flaperonAtLimit(r);
  EXPECT_LT(t, 1.0) << "brief";
}

}  // namespace
