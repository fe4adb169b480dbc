// Discrete blocks: UnitDelay at several rates, DiscreteStateSpace against closed forms, ZOH.
#include <cmath>

#include "blocks_support.hpp"

namespace blocks_test {
namespace {

// Ramp u = t (as a continuous Table) into delays at 0.1 s, 0.25 s, [0.1, 0.05] and two 0.1 s in series.
TEST(Discrete, UnitDelayAtSeveralRatesDelaysByOneOwnPeriod) {
  const json blocks = json::parse(R"([
    {"id": "ramp", "type": "Table", "params": {"points": [[0, 0], [10, 10]]}},
    {"id": "d1", "type": "UnitDelay", "sample_time": 0.1, "params": {"x0": -1}},
    {"id": "d2", "type": "UnitDelay", "sample_time": 0.25, "params": {"x0": -2}},
    {"id": "d3", "type": "UnitDelay", "sample_time": [0.1, 0.05], "params": {"x0": -3}},
    {"id": "d4", "type": "UnitDelay", "sample_time": 0.1, "params": {"x0": -4}}])");
  const json conns = json::parse(R"([["ramp.y", "d1.u"], ["ramp.y", "d2.u"], ["ramp.y", "d3.u"], ["d1.y", "d4.u"]])");
  const SimRun r = run(diagram(blocks, conns, json::array({"d1.y", "d2.y", "d3.y", "d4.y"}), 2.0, 0.01));
  ASSERT_EQ(r.rows(), 201u);
  for (std::size_t n = 0; n < r.rows(); ++n) {
    const std::string at = "tick " + std::to_string(n);
    const long k1 = n / 10, k2 = n / 25;  // index of the latest hit
    EXPECT_NEAR(r.value(n, "d1.y"), k1 == 0 ? -1.0 : 0.1 * (k1 - 1), 1e-12) << at;
    EXPECT_NEAR(r.value(n, "d2.y"), k2 == 0 ? -2.0 : 0.25 * (k2 - 1), 1e-12) << at;
    // Hits at 0.05 + 0.1 k; before the first hit (and at it) the output is x0.
    const long k3 = n < 5 ? -1 : (n - 5) / 10;
    EXPECT_NEAR(r.value(n, "d3.y"), k3 <= 0 ? -3.0 : 0.05 + 0.1 * (k3 - 1), 1e-12) << at;
    // Two delays in series: u(k-2), with the first delay's x0 coming through at k = 1.
    EXPECT_NEAR(r.value(n, "d4.y"), k1 == 0 ? -4.0 : k1 == 1 ? -1.0 : 0.1 * (k1 - 2), 1e-12) << at;
  }
}

TEST(Discrete, DiscreteStateSpaceAccumulatorAndDoubleIntegrator) {
  // x(k+1) = x(k) + T u, u = 1, x0 = 2 -> y(k) = 2 + kT.
  // Double integrator exact for a held unit input: A = [[1, T], [0, 1]], B = [[T^2/2], [T]] -> y(k) = (kT)^2/2.
  // With D = 1 (direct feedthrough): y(k) = (kT)^2/2 + 1.
  const json blocks = json::parse(R"([
    {"id": "one", "type": "Constant", "params": {"value": 1}},
    {"id": "acc", "type": "DiscreteStateSpace", "sample_time": 0.1, "params": {"A": 1, "B": 0.1, "C": 1, "x0": 2}},
    {"id": "dbl", "type": "DiscreteStateSpace", "sample_time": 0.2,
     "params": {"A": [[1, 0.2], [0, 1]], "B": [[0.02], [0.2]], "C": [[1, 0]]}},
    {"id": "dblD", "type": "DiscreteStateSpace", "sample_time": 0.2,
     "params": {"A": [[1, 0.2], [0, 1]], "B": [[0.02], [0.2]], "C": [[1, 0]], "D": 1}}])");
  const json conns = json::parse(R"([["one.y", "acc.u"], ["one.y", "dbl.u"], ["one.y", "dblD.u"]])");
  const SimRun r = run(diagram(blocks, conns, json::array({"acc.y", "dbl.y", "dblD.y"}), 3.0, 0.05));
  ASSERT_EQ(r.rows(), 61u);
  for (std::size_t n = 0; n < r.rows(); ++n) {
    const long k1 = n / 2, k2 = n / 4;
    EXPECT_NEAR(r.value(n, "acc.y"), 2 + 0.1 * k1, 1e-12) << "tick " << n;
    const double tk = 0.2 * k2;
    EXPECT_NEAR(r.value(n, "dbl.y"), tk * tk / 2, 1e-12) << "tick " << n;
    EXPECT_NEAR(r.value(n, "dblD.y"), tk * tk / 2 + 1, 1e-12) << "tick " << n;
  }
}

TEST(Discrete, ZeroOrderHoldStaircase) {
  const json blocks = json::parse(R"([
    {"id": "w", "type": "Sine", "params": {"frequency": 2}},
    {"id": "zoh", "type": "ZeroOrderHold", "sample_time": 0.25}])");
  const SimRun r = run(diagram(blocks, json::parse(R"([["w.y", "zoh.u"]])"), json::array({"zoh.y", "w.y"}), 3.0, 0.01));
  for (std::size_t n = 0; n < r.rows(); ++n) {
    const double tk = 0.25 * static_cast<double>(n / 25);
    EXPECT_NEAR(r.value(n, "zoh.y"), std::sin(2 * tk), 1e-12) << "tick " << n;
  }
  // At the hits the hold passes its input through at once (direct feedthrough).
  EXPECT_EQ(r.at("zoh.y", 1.5), r.at("w.y", 1.5));
}

TEST(Discrete, ZeroOrderHoldWidthIsInherited) {
  const json blocks = json::parse(R"([
    {"id": "c", "type": "Sine", "params": {"amplitude": [1, 2]}},
    {"id": "zoh", "type": "ZeroOrderHold", "sample_time": 0.5}])");
  const SimRun r = run(diagram(blocks, json::parse(R"([["c.y", "zoh.u"]])"), json::array({"zoh.y"}), 1.0, 0.1));
  EXPECT_NEAR(r.at("zoh.y[1]", 0.9), 2 * std::sin(0.5), 1e-12);
}

}  // namespace
}  // namespace blocks_test
