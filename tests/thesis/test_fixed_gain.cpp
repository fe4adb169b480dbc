// Section 5.2: the fixed-gain law of Table 4-2 (Sigma = diag(0.3, 0.7), rho = 0.8, H(T) of
// Mach 0.9) with the plant switched to Mach 0.3 at 6 s.
//   5.2.1: the flight-path criterion of eq (4-10) holds, the pitch-rate criterion is violated
//          after the change, the surfaces stay well within their position and rate limits.
//   5.2.2: sensor noise (0.0573 and 0.314 deg, deg/s) raises the surface rate activity, "the
//          effect on tracking performance, however, is hardly noticeable".
#include <gtest/gtest.h>

#include <cmath>

#include "thesis_fixture.hpp"

namespace {

using thesis_test::performanceIndex;
using thesis_test::scenario;

double rms(const thesis_test::Run& r, const std::string& col, double t0, double t1) {
  const auto& t = r.col("time");
  const auto& v = r.col(col);
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) {
      s += v[k] * v[k];
      ++n;
    }
  return std::sqrt(s / n);
}

TEST(FixedGain, ParameterChangeKeepsGammaButViolatesPitchRate) {
  const auto& r = scenario("fixed_gain_parameter_change");
  ASSERT_TRUE(r.complete()) << r.dir;
  const auto gamma = performanceIndex(r, 0), q = performanceIndex(r, 1);
  EXPECT_LT(gamma.worstExcess(1.0), 0.0) << "gamma criterion (Figure 5-2)";
  EXPECT_LT(gamma.finalErr(), 0.5 * gamma.finalLim());
  EXPECT_LT(q.worstExcess(1.0) , 1.0) << "no divergence";
  EXPECT_LT(q.firstViolation(1.0), 1e9) << "pitch-rate criterion violated (Figure 5-4)";
  EXPECT_GT(q.firstViolation(1.0), 6.0) << "only after the change";
  EXPECT_GT(q.finalErr(), q.finalLim());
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

TEST_P(FixedGainNoise, RaisesSurfaceRatesButBarelyChangesTracking) {
  const auto& clean = scenario("fixed_gain_parameter_change");
  const auto& noisy = scenario(GetParam());
  ASSERT_TRUE(noisy.complete()) << noisy.dir;
  for (int i = 0; i < 2; ++i) {
    const std::string col = "surface_rates[" + std::to_string(i) + "]";
    EXPECT_GT(rms(noisy, col, 0.5, 10.0), 1.5 * rms(clean, col, 0.5, 10.0)) << col;
  }
  // Tracking: the gamma criterion still holds and both indices move by a small fraction of
  // their limits.
  for (int i = 0; i < 2; ++i) {
    const auto a = performanceIndex(clean, i), b = performanceIndex(noisy, i);
    EXPECT_LT(std::abs(b.finalErr() - a.finalErr()), 0.5 * a.finalLim()) << "output " << i;
  }
  EXPECT_LT(performanceIndex(noisy, 0).worstExcess(1.0), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Section522, FixedGainNoise,
                         ::testing::Values("fixed_gain_parameter_change_noise_0.0573",
                                           "fixed_gain_parameter_change_noise_0.314"));

}  // namespace
