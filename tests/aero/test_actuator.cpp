// The actuator superblock (actuator.json, Figures 4-5/4-6, eq 4-4) against the thesis equations:
// in the linear range the surface rate is 44 (cmd - delta) and delta = cmd (1 - exp(-44 t));
// the rate limiter caps the slope; at a position limit R/CANC makes the surface rate exactly zero
// and the position holds until the command reverses; limits follow the schedule; the monitor
// reports the time at the limits.
#include <gtest/gtest.h>

#include <cmath>

#include "aero_fixture.hpp"

namespace {

using nlohmann::json;
constexpr double kH = 0.001;  // base step

// cmd: a held table; upper/lower: constants, or `upper_block` when given.
json diagram(const json& cmd_points, double upper, double lower, double rate_limit, double t_final,
             const json& upper_block = nullptr) {
  json blocks = {
      {{"id", "cmd"}, {"type", "Table"}, {"params", {{"points", cmd_points}, {"interpolation", "hold"}}}},
      {{"id", "upper"}, {"type", "Constant"}, {"params", {{"value", upper}}}},
      {{"id", "lower"}, {"type", "Constant"}, {"params", {{"value", lower}}}},
      {{"id", "act"}, {"type", "SuperBlock"}, {"diagram", "actuator.json"}, {"params", {{"rate_limit", rate_limit}}}},
      {{"id", "t1"}, {"type", "Terminator"}},
      {{"id", "t2"}, {"type", "Terminator"}}};
  if (!upper_block.is_null()) blocks[1] = upper_block;
  return {{"format", "superblock/1"},
          {"simulation", {{"t_final", t_final}, {"step", kH}, {"solver", "rk4"}}},
          {"blocks", blocks},
          {"connections", aero_test::links({{"cmd.y", "act.cmd"}, {"upper.y", "act.upper"}, {"lower.y", "act.lower"},
            {"act.position", "t1.u"}, {"act.rate", "t2.u"}})},
          {"log", json::parse(R"([{"signal": "cmd.y", "name": "cmd"},
                                  {"signal": "act.position", "name": "delta"},
                                  {"signal": "act.rate", "name": "rate"},
                                  {"signal": "act.rate_limiter.y", "name": "limited"}])")}};
}

TEST(Actuator, LinearRangeIsFirstOrderLag44) {
  const aero_test::Run r = aero_test::run(diagram(json::parse("[[0, 1.0]]"), 30, -30, 90, 0.3));
  const auto t = r.column("time"), d = r.column("delta"), rate = r.column("rate");
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(rate[k], 44.0 * (1.0 - d[k]), 1e-12) << "t = " << t[k];  // eq (4-4b)
    EXPECT_NEAR(d[k], 1.0 - std::exp(-44.0 * t[k]), 1e-7) << "t = " << t[k];  // eq (4-4a), RK4 error
  }
  EXPECT_DOUBLE_EQ(rate[0], 44.0);
}

TEST(Actuator, RateLimitCapsTheSlope) {
  const double cmd = 10.0, rl = 90.0;
  const aero_test::Run r = aero_test::run(diagram(json::parse("[[0, 10.0]]"), 30, -30, rl, 0.4));
  const auto t = r.column("time"), d = r.column("delta"), rate = r.column("rate");
  const double t1 = (cmd - rl / 44.0) / rl;  // leaves the rate limit when 44 (cmd - delta) = 90
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t1 - kH) {
      EXPECT_DOUBLE_EQ(rate[k], rl) << "t = " << t[k];
      EXPECT_NEAR(d[k], rl * t[k], 1e-9) << "t = " << t[k];
    } else if (t[k] > t1 + kH) {
      EXPECT_NEAR(rate[k], 44.0 * (cmd - d[k]), 1e-12);
      EXPECT_LT(rate[k], rl);
      EXPECT_NEAR(d[k], cmd - rl / 44.0 * std::exp(-44.0 * (t[k] - t1)), 1e-4) << "t = " << t[k];
    }
  }
}

TEST(Actuator, PositionLimitHoldsWithZeroRateUntilTheCommandReverses) {
  const double up = 5.0, lo = -3.0, rl = 90.0;
  const aero_test::Run r =
      aero_test::run(diagram(json::parse("[[0, 30.0], [0.5, -30.0]]"), up, lo, rl, 1.0));
  const auto t = r.column("time"), d = r.column("delta"), rate = r.column("rate"),
             limited = r.column("limited");
  const double t_up = up / rl, t_lo = 0.5 + (up - lo) / rl;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_LE(d[k], up + rl * kH);  // at most one step of travel past the limit
    EXPECT_GE(d[k], lo - rl * kH);
    if (t[k] > t_up + 2 * kH && t[k] < 0.5) {
      EXPECT_EQ(rate[k], 0.0) << "t = " << t[k];          // R/CANC zeroes the surface rate
      EXPECT_EQ(limited[k], rl) << "t = " << t[k];        // while the demand still pushes up
      EXPECT_EQ(d[k], d[k - 1]) << "t = " << t[k];        // and the position stands still
      EXPECT_GE(d[k], up);
    }
    if (t[k] > 0.5 + kH && t[k] < t_lo - 2 * kH) EXPECT_EQ(rate[k], -rl) << "t = " << t[k];
    if (t[k] > t_lo + 2 * kH) {
      EXPECT_EQ(rate[k], 0.0) << "t = " << t[k];
      EXPECT_EQ(d[k], d[k - 1]);
    }
  }
  EXPECT_NEAR(d[550], up - rl * 0.05, rl * kH);  // leaving the limit at the rate limit

  const json& m = r.result.metrics.at("act/monitor");
  EXPECT_NEAR(m.at("time_at_position_limit").get<double>(), (0.5 - t_up) + (1.0 - t_lo), 3 * kH);
  EXPECT_NEAR(m.at("time_at_rate_limit").get<double>(), t_up + (t_lo - 0.5), 3 * kH);
  EXPECT_EQ(m.at("max_abs_rate").get<double>(), rl);
  EXPECT_NEAR(m.at("max_position").get<double>(), up, rl * kH);
  EXPECT_NEAR(m.at("min_position").get<double>(), lo, rl * kH);
  EXPECT_GT(r.result.metrics.at("act/limint/rcanc").at("cancelling_steps").get<long>(), 700);
}

TEST(Actuator, ScheduledLimitReleasesTheSurface) {
  // The upper limit rises from 5 to 8 deg at t = 0.3 s: the surface leaves 5 at the rate limit.
  const json sched = {{"id", "upper"},
                      {"type", "GainScheduler"},
                      {"params", {{"values", json::parse("[[5.0], [8.0]]")}, {"schedule", json::parse("[[0.3, 0.3, 0, 1]]")}}}};
  const aero_test::Run r = aero_test::run(diagram(json::parse("[[0, 30.0]]"), 0, -3, 90, 0.5, sched));
  EXPECT_NEAR(r.at("delta", 290), 5.0, 90 * kH);
  EXPECT_EQ(r.at("rate", 290), 0.0);
  EXPECT_EQ(r.at("rate", 310), 90.0);
  EXPECT_NEAR(r.at("delta", 320), 5.0 + 90 * 0.02, 90 * kH);
  EXPECT_NEAR(r.at("delta", 450), 8.0, 90 * kH);
  EXPECT_EQ(r.at("rate", 450), 0.0);
}

}  // namespace
