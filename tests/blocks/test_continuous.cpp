// Continuous blocks: TransferFunction, StateSpace, Integrator with limits, RateLimiter.
#include <cmath>

#include "blocks_support.hpp"

namespace blocks_test {
namespace {

// Unit step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), 0 < zeta < 1.
double secondOrderStep(double t, double wn, double zeta) {
  const double wd = wn * std::sqrt(1 - zeta * zeta), phi = std::acos(zeta);
  return 1 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi);
}

json systemDiagram(const json& system) {
  json blocks = json::array({{{"id", "u"}, {"type", "Step"}, {"params", {{"time", 0}}}}, system});
  return diagram(blocks, json::parse(R"([["u.y", "sys.u"]])"), json::array({"sys.y"}), 5.0, 1e-3);
}

void expectSecondOrderStep(const SimRun& r) {
  ASSERT_EQ(r.rows(), 5001u);
  double worst = 0;
  for (std::size_t i = 0; i < r.rows(); ++i)
    worst = std::max(worst, std::abs(r.value(i, "sys.y") - secondOrderStep(r.time(i), 4.0, 0.7)));
  EXPECT_LT(worst, 1e-6);
  // The overshoot of zeta = 0.7 is exp(-pi zeta / sqrt(1 - zeta^2)) = 4.6 %: the run really moved.
  double peak = 0;
  for (double y : r.series("sys.y")) peak = std::max(peak, y);
  EXPECT_NEAR(peak, 1 + std::exp(-M_PI * 0.7 / std::sqrt(0.51)), 1e-5);
}

TEST(Continuous, TransferFunctionSecondOrderStepMatchesClosedForm) {
  expectSecondOrderStep(run(systemDiagram(json::parse(
      R"({"id": "sys", "type": "TransferFunction", "params": {"num": [16], "den": [1, 5.6, 16]}})"))));
}

TEST(Continuous, TransferFunctionNormalisesTheLeadingCoefficient) {
  expectSecondOrderStep(run(systemDiagram(json::parse(
      R"({"id": "sys", "type": "TransferFunction", "params": {"num": [0, 0, 32], "den": [2, 11.2, 32]}})"))));
}

TEST(Continuous, StateSpaceSecondOrderStepMatchesClosedForm) {
  expectSecondOrderStep(run(systemDiagram(json::parse(
      R"({"id": "sys", "type": "StateSpace", "params": {"A": [[0, 1], [-16, -5.6]], "B": [[0], [16]], "C": [[1, 0]]}})"))));
}

TEST(Continuous, TransferFunctionWithDirectTermAndPureGain) {
  // (s + 1) / (s + 2): step response 1/2 + e^{-2t}/2, y(0) = 1 through D.
  const SimRun r = run(systemDiagram(json::parse(
      R"({"id": "sys", "type": "TransferFunction", "params": {"num": [1, 1], "den": [1, 2]}})")));
  for (std::size_t i = 0; i < r.rows(); ++i)
    EXPECT_NEAR(r.value(i, "sys.y"), 0.5 + 0.5 * std::exp(-2 * r.time(i)), 1e-9);
  const SimRun g = run(systemDiagram(json::parse(
      R"({"id": "sys", "type": "TransferFunction", "params": {"num": [3], "den": [2]}})")));
  EXPECT_EQ(g.at("sys.y", 1.0), 1.5);
}

TEST(Continuous, StateSpaceMimoWithFeedthroughAndInitialState) {
  // Two decoupled first-order systems x' = -a x + u; y1 = x1 + 2 u2, y2 = x2, x0 = [1, -1].
  const json blocks = json::parse(R"([
    {"id": "u", "type": "Constant", "params": {"value": [1, 0.5]}},
    {"id": "sys", "type": "StateSpace", "params": {"A": [[-1, 0], [0, -3]], "B": [[1, 0], [0, 1]],
       "C": [[1, 0], [0, 1]], "D": [[0, 2], [0, 0]], "x0": [1, -1]}}])");
  const SimRun r = run(diagram(blocks, json::parse(R"([["u.y", "sys.u"]])"), json::array({"sys.y"}), 2.0, 1e-3));
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i);
    EXPECT_NEAR(r.value(i, "sys.y[0]"), 1.0 + 2 * 0.5, 1e-9);  // x1 stays at its equilibrium 1
    const double x2 = 0.5 / 3 + (-1 - 0.5 / 3) * std::exp(-3 * t);
    EXPECT_NEAR(r.value(i, "sys.y[1]"), x2, 1e-9);
  }
}

TEST(Continuous, IntegratorRampClampsAtTheLimitsExactlyAndLeavesWhenTheInputReversesUnderEverySolver) {
  // u = +1 until t = 4.0005, then -1. x: ramp to upper 2.5 (t = 2.5), hold, ramp down to lower -0.5.
  const json blocks = json::parse(R"([
    {"id": "u", "type": "Step", "params": {"time": 4.0005, "before": 1, "after": -1}},
    {"id": "int", "type": "Integrator", "params": {"lower": -0.5, "upper": 2.5}}])");
  for (const char* solver : {"rk4", "euler", "dopri5"}) {
    SCOPED_TRACE(solver);
    const SimRun r = run(diagram(blocks, json::parse(R"([["u.y", "int.u"]])"), json::array({"int.y"}), 9.0, 1e-3, solver));
    ASSERT_EQ(r.rows(), 9001u);
    for (std::size_t i = 0; i < r.rows(); ++i) {
      const double t = r.time(i), y = r.value(i, "int.y");
      if (t <= 2.499) {
        EXPECT_NEAR(y, t, 1e-9) << "t=" << t;
      }
      if (t >= 2.5005 && t <= 4.0) {  // exactly at the limit, rate 0
        EXPECT_EQ(y, 2.5) << "t=" << t;
      }
      if (t >= 7.1) {
        EXPECT_EQ(y, -0.5) << "t=" << t;
      }
      EXPECT_GE(y, -0.5);
      EXPECT_LE(y, 2.5);
    }
    // After the reversal the state leaves the upper limit at once with slope -1.
    EXPECT_NEAR(r.at("int.y", 4.5), 2.5 - 0.4995, 1.5e-3);
    EXPECT_NEAR(r.at("int.y", 5.5) - r.at("int.y", 4.5), -1.0, 1e-9);
    // Steps at a limit: [2.5, 4.0] at the upper one and [7.0005, 9) at the lower one.
    const long limited = r.result.metrics.at("int").at("limited_steps").get<long>();
    EXPECT_NEAR(static_cast<double>(limited), 1501 + 2000, 3);
  }
}

TEST(Continuous, IntegratorWithoutLimitsIntegratesASine) {
  // x' = cos t, x0 = 1: x = 1 + sin t.
  const json blocks = json::parse(R"([
    {"id": "u", "type": "Sine", "params": {"phase": 1.5707963267948966}},
    {"id": "int", "type": "Integrator", "params": {"x0": 1}}])");
  const SimRun r = run(diagram(blocks, json::parse(R"([["u.y", "int.u"]])"), json::array({"int.y"}), 3.0, 1e-3));
  for (std::size_t i = 0; i < r.rows(); ++i) EXPECT_NEAR(r.value(i, "int.y"), 1 + std::sin(r.time(i)), 1e-10);
  EXPECT_TRUE(r.result.metrics.find("int") == r.result.metrics.end());  // no limits, no metrics
}

TEST(Continuous, RateLimiterRampsAtExactlyTheRisingAndFallingRates) {
  // u: 0, 1 from t = 0.5, 0 from t = 2; rising 2/s, falling 4/s.
  const json blocks = json::parse(R"([
    {"id": "u", "type": "Table", "params": {"points": [[0, 0], [0.5, 1], [2, 0]], "interpolation": "hold"}},
    {"id": "rl", "type": "RateLimiter", "params": {"rising": 2, "falling": 4}}])");
  const double h = 1e-3;
  const SimRun r = run(diagram(blocks, json::parse(R"([["u.y", "rl.u"]])"), json::array({"rl.y"}), 3.0, h));
  for (std::size_t i = 1; i < r.rows(); ++i) {
    const double t = r.time(i), dy = r.value(i, "rl.y") - r.value(i - 1, "rl.y");
    const std::string at = "t=" + std::to_string(t);
    if (t < 0.5) {
      EXPECT_EQ(r.value(i, "rl.y"), 0.0) << at;
    } else if (t < 0.999 - 1e-9) {
      EXPECT_NEAR(dy, 2 * h, 1e-12) << at;
    } else if (t < 2.0) {
      EXPECT_NEAR(r.value(i, "rl.y"), 1.0, 1e-12) << at;
    } else if (t < 2.249 - 1e-9) {
      EXPECT_NEAR(dy, -4 * h, 1e-12) << at;
    } else {
      EXPECT_NEAR(r.value(i, "rl.y"), 0.0, 1e-12) << at;
    }
  }
  EXPECT_NEAR(r.at("rl.y", 0.75), 2 * (0.75 - 0.5 + h), 1e-12);
  EXPECT_EQ(r.at("rl.y", 1.5), 1.0);
}

}  // namespace
}  // namespace blocks_test
