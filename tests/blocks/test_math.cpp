// Math and routing: Sum, Product, Gain, Mux, Demux, Switch, Saturation values.
#include <algorithm>
#include <cmath>

#include "blocks_support.hpp"

namespace blocks_test {
namespace {

TEST(Math, ValuesOfSumProductGainMuxDemuxSwitchSaturation) {
  const json blocks = json::parse(R"([
    {"id": "c1", "type": "Constant", "params": {"value": [1, 2, 3]}},
    {"id": "w", "type": "Sine"},
    {"id": "bias", "type": "Sine", "params": {"bias": 2}},
    {"id": "sum", "type": "Sum", "params": {"signs": "+-"}},
    {"id": "sum3", "type": "Sum", "params": {"signs": "-+-"}},
    {"id": "prod", "type": "Product", "params": {"ops": "*/"}},
    {"id": "prod3", "type": "Product", "params": {"ops": "/**"}},
    {"id": "gm", "type": "Gain", "params": {"K": [[1, 0, 2], [0, 1, 0]]}},
    {"id": "gs", "type": "Gain", "params": {"K": 3}},
    {"id": "mux", "type": "Mux", "params": {"widths": [1, -1]}},
    {"id": "demux", "type": "Demux", "params": {"widths": [2, -1]}},
    {"id": "sw", "type": "Switch", "params": {"threshold": 0.5}},
    {"id": "sat", "type": "Saturation", "params": {"lower": [-0.5, 0, -10], "upper": [0.5, 1, 1.5]}},
    {"id": "sat2", "type": "Saturation", "params": {"lower": -0.3, "upper": 0.4}}
  ])");
  const json conns = json::parse(R"([
    ["c1.y", "sum.u1"], ["w.y", "sum.u2"],
    ["w.y", "sum3.u1"], ["c1.y", "sum3.u2"], ["bias.y", "sum3.u3"],
    ["c1.y", "prod.u1"], ["bias.y", "prod.u2"],
    ["bias.y", "prod3.u1"], ["c1.y", "prod3.u2"], ["w.y", "prod3.u3"],
    ["c1.y", "gm.u"], ["sum.y", "gs.u"],
    ["w.y", "mux.u1"], ["gm.y", "mux.u2"],
    ["sum.y", "demux.u"],
    ["c1.y", "sw.u1"], ["w.y", "sw.control"], ["gs.y", "sw.u2"],
    ["gs.y", "sat.u"], ["w.y", "sat2.u"]
  ])");
  const json log = json::array({"sum.y", "sum3.y", "prod.y", "prod3.y", "gm.y", "gs.y", "mux.y",
                                "demux.y1", "demux.y2", "sw.y", "sat.y", "sat2.y"});
  const SimRun r = run(diagram(blocks, conns, log, 6.3, 0.01));
  const double c[3] = {1, 2, 3};
  const double lo[3] = {-0.5, 0, -10}, hi[3] = {0.5, 1, 1.5};
  int switched = 0;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i), s = std::sin(t);
    const std::string at = "t=" + std::to_string(t);
    for (int k = 0; k < 3; ++k) {
      const std::string e = "[" + std::to_string(k) + "]";
      EXPECT_NEAR(r.value(i, "sum.y" + e), c[k] - s, 1e-12) << at;
      EXPECT_NEAR(r.value(i, "sum3.y" + e), -s + c[k] - (2 + s), 1e-12) << at;
      EXPECT_NEAR(r.value(i, "prod.y" + e), c[k] / (2 + s), 1e-12) << at;
      EXPECT_NEAR(r.value(i, "prod3.y" + e), c[k] * s / (2 + s), 1e-12) << at;
      EXPECT_NEAR(r.value(i, "gs.y" + e), 3 * (c[k] - s), 1e-12) << at;
      EXPECT_NEAR(r.value(i, "sw.y" + e), s >= 0.5 ? c[k] : 3 * (c[k] - s), 1e-12) << at;
      EXPECT_NEAR(r.value(i, "sat.y" + e), std::clamp(3 * (c[k] - s), lo[k], hi[k]), 1e-12) << at;
    }
    switched += s >= 0.5;
    EXPECT_EQ(r.value(i, "gm.y[0]"), 7.0);
    EXPECT_EQ(r.value(i, "gm.y[1]"), 2.0);
    EXPECT_NEAR(r.value(i, "mux.y[0]"), s, 1e-12);
    EXPECT_EQ(r.value(i, "mux.y[1]"), 7.0);
    EXPECT_EQ(r.value(i, "mux.y[2]"), 2.0);
    EXPECT_NEAR(r.value(i, "demux.y1[0]"), 1 - s, 1e-12);
    EXPECT_NEAR(r.value(i, "demux.y1[1]"), 2 - s, 1e-12);
    EXPECT_NEAR(r.value(i, "demux.y2"), 3 - s, 1e-12);
    EXPECT_NEAR(r.value(i, "sat2.y"), std::clamp(s, -0.3, 0.4), 1e-12);
  }
  // Both branches of the switch were exercised (sin t >= 0.5 on [pi/6, 5pi/6]).
  EXPECT_GT(switched, 150);
  EXPECT_LT(switched, static_cast<int>(r.rows()) - 150);
  // sat2 clips whenever |sin| exceeds its limits; the metric counts those major steps.
  const json& m = r.result.metrics.at("sat2");
  int clipped = 0;
  for (std::size_t i = 0; i + 1 < r.rows(); ++i) {
    const double s = std::sin(r.time(i));
    clipped += s > 0.4 || s < -0.3;
  }
  EXPECT_EQ(m.at("saturated_steps").get<int>(), clipped);
}

TEST(Math, ScalarInputsBroadcastInSumAndProduct) {
  const json blocks = json::parse(R"([
    {"id": "v", "type": "Constant", "params": {"value": [2, 4]}},
    {"id": "k", "type": "Constant", "params": {"value": 0.5}},
    {"id": "sum", "type": "Sum", "params": {"signs": "-+"}},
    {"id": "prod", "type": "Product", "params": {"ops": "/*"}},
    {"id": "one", "type": "Sum", "params": {"signs": "+"}}
  ])");
  const json conns = json::parse(R"([["k.y", "sum.u1"], ["v.y", "sum.u2"], ["k.y", "prod.u1"],
                                     ["v.y", "prod.u2"], ["v.y", "one.u1"]])");
  const SimRun r = run(diagram(blocks, conns, json::array({"sum.y", "prod.y", "one.y"}), 0.1, 0.1));
  EXPECT_EQ(r.at("sum.y[0]", 0.1), 1.5);
  EXPECT_EQ(r.at("sum.y[1]", 0.1), 3.5);
  EXPECT_EQ(r.at("prod.y[0]", 0.1), 4.0);
  EXPECT_EQ(r.at("prod.y[1]", 0.1), 8.0);
  EXPECT_EQ(r.at("one.y[1]", 0.1), 4.0);
}

}  // namespace
}  // namespace blocks_test
