// Sources: Constant, Step, Sine, Table (inline and CSV), WhiteNoise.
#include <cmath>

#include "blocks_support.hpp"

namespace blocks_test {
namespace {

TEST(Sources, ConstantAndStepValues) {
  const json blocks = json::parse(R"([
    {"id": "c", "type": "Constant", "params": {"value": [1.5, -2]}},
    {"id": "s", "type": "Step", "params": {"time": 0.25, "before": [0, 1], "after": 5}},
    {"id": "t1", "type": "Terminator"}, {"id": "t2", "type": "Terminator"}])");
  const SimRun r = run(diagram(blocks, json::parse(R"([["c.y", "t1.u"], ["s.y", "t2.u"]])"),
                            json::array({"c.y", "s.y"}), 0.5, 0.01));
  ASSERT_EQ(r.rows(), 51u);
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i);
    EXPECT_EQ(r.value(i, "c.y[0]"), 1.5);
    EXPECT_EQ(r.value(i, "c.y[1]"), -2.0);
    const bool after = i >= 25;  // t = 0.25 is tick 25
    EXPECT_EQ(r.value(i, "s.y[0]"), after ? 5.0 : 0.0) << "t=" << t;
    EXPECT_EQ(r.value(i, "s.y[1]"), after ? 5.0 : 1.0) << "t=" << t;
  }
}

TEST(Sources, SineFollowsTheFormulaPerElement) {
  const json blocks = json::parse(R"([
    {"id": "w", "type": "Sine", "params": {"amplitude": [1, 2], "frequency": 3, "phase": 0.5, "bias": [0, -1]}},
    {"id": "t", "type": "Terminator"}])");
  const SimRun r = run(diagram(blocks, json::parse(R"([["w.y", "t.u"]])"), json::array({"w.y"}), 2.0, 0.01));
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i);
    EXPECT_NEAR(r.value(i, "w.y[0]"), std::sin(3 * t + 0.5), 1e-12);
    EXPECT_NEAR(r.value(i, "w.y[1]"), 2 * std::sin(3 * t + 0.5) - 1, 1e-12);
  }
}

// Column a of the test table: 2t on [0,1], 2 on [1,3], 2 - 3(t-3) on [3,4], then -1 held.
double tableA(double t) {
  if (t <= 1) return 2 * t;
  if (t <= 3) return 2;
  if (t <= 4) return 2 - 3 * (t - 3);
  return -1;
}
// Column b: 10 + 10t on [0,1], 20 - 10(t-1) on [1,3], 0 after.
double tableB(double t) {
  if (t <= 1) return 10 + 10 * t;
  if (t <= 3) return 20 - 10 * (t - 1);
  return 0;
}
const char* kTablePoints = "[[0, 0, 10], [1, 2, 20], [3, 2, 0], [4, -1, 0]]";

json tableDiagram(const json& params) {
  json blocks = json::array({{{"id", "tab"}, {"type", "Table"}, {"params", params}},
                             {{"id", "t"}, {"type", "Terminator"}}});
  return diagram(blocks, json::parse(R"([["tab.y", "t.u"]])"), json::array({"tab.y"}), 5.0, 0.01);
}

TEST(Sources, TableLinearInterpolationAndHoldBeyondTheEnds) {
  const SimRun r = run(tableDiagram({{"points", json::parse(kTablePoints)}}));
  ASSERT_EQ(r.rows(), 501u);
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i);
    EXPECT_NEAR(r.value(i, "tab.y[0]"), tableA(t), 1e-12) << "t=" << t;
    EXPECT_NEAR(r.value(i, "tab.y[1]"), tableB(t), 1e-12) << "t=" << t;
  }
}

TEST(Sources, TableHoldKeepsTheEarlierRow) {
  const SimRun r = run(tableDiagram({{"points", json::parse(kTablePoints)}, {"interpolation", "hold"}}));
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i);
    // Rows start at ticks 0, 100, 300, 400.
    const double a = i < 100 ? 0 : i < 300 ? 2 : i < 400 ? 2 : -1;
    const double b = i < 100 ? 10 : i < 300 ? 20 : 0;
    EXPECT_EQ(r.value(i, "tab.y[0]"), a) << "t=" << t;
    EXPECT_EQ(r.value(i, "tab.y[1]"), b) << "t=" << t;
  }
}

TEST(Sources, TableBeforeItsFirstTimeHoldsTheFirstRow) {
  const SimRun r = run(tableDiagram({{"points", json::parse("[[1, 5], [2, 7]]")}}));
  EXPECT_EQ(r.at("tab.y", 0.0), 5.0);
  EXPECT_EQ(r.at("tab.y", 0.99), 5.0);
  EXPECT_NEAR(r.at("tab.y", 1.5), 6.0, 1e-12);
  EXPECT_EQ(r.at("tab.y", 4.0), 7.0);
}

TEST(Sources, TableFromCsvFileRelativeToTheDiagram) {
  TempDir dir;
  dir.write("profile.csv",
            "time, a, b\n"
            "# a comment line\n"
            "0, 0, 10\n"
            "\n"
            "1, 2, 20\n"
            "3,2,0\n"
            "4, -1, 0e0\n");
  const SimRun r = run(tableDiagram({{"file", "profile.csv"}}), dir.path() / "test.json");
  ASSERT_EQ(r.rows(), 501u);
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double t = r.time(i);
    EXPECT_NEAR(r.value(i, "tab.y[0]"), tableA(t), 1e-12) << "t=" << t;
    EXPECT_NEAR(r.value(i, "tab.y[1]"), tableB(t), 1e-12) << "t=" << t;
  }
}

TEST(Sources, TableCsvWithoutHeaderBlankSeparated) {
  TempDir dir;
  dir.write("p.txt", "0 1\n2 5\n");
  const SimRun r = run(tableDiagram({{"file", "p.txt"}}), dir.path() / "test.json");
  EXPECT_NEAR(r.at("tab.y", 1.0), 3.0, 1e-12);
  EXPECT_EQ(r.at("tab.y", 3.0), 5.0);
}

// ---- WhiteNoise ----

json noiseDiagram(const json& params, double sample_time, double t_final, std::uint64_t run_seed = 1) {
  json blocks = json::array({{{"id", "n"}, {"type", "WhiteNoise"}, {"sample_time", sample_time}, {"params", params}},
                             {{"id", "t"}, {"type", "Terminator"}}});
  return diagram(blocks, json::parse(R"([["n.y", "t.u"]])"), json::array({"n.y"}), t_final, 0.01, "rk4", run_seed);
}

struct Stats {
  double mean = 0, stddev = 0;
  std::size_t n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  for (double x : v) s.mean += x;
  s.mean /= s.n;
  for (double x : v) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / (s.n - 1));
  return s;
}

TEST(Sources, WhiteNoiseSampleMeanAndStddevWithinFourSigma) {
  // 20001 samples, one per hit (sample_time = base step).
  const SimRun r = run(noiseDiagram({{"mean", 1.5}, {"stddev", 2.0}, {"seed", 123}}, 0.01, 200.0));
  const Stats s = stats(r.series("n.y"));
  ASSERT_EQ(s.n, 20001u);
  const double n = static_cast<double>(s.n);
  EXPECT_NEAR(s.mean, 1.5, 4 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(s.stddev, 2.0, 4 * 2.0 / std::sqrt(2 * n));
  // Independent samples: lag-1 autocorrelation near 0 (its std error is 1/sqrt(n)).
  const std::vector<double> v = r.series("n.y");
  double c = 0;
  for (std::size_t i = 1; i < v.size(); ++i) c += (v[i] - s.mean) * (v[i - 1] - s.mean);
  EXPECT_NEAR(c / ((n - 1) * s.stddev * s.stddev), 0.0, 4 / std::sqrt(n));
}

TEST(Sources, WhiteNoisePerElementStddevAndHeldBetweenHits) {
  const SimRun r = run(noiseDiagram({{"stddev", json::array({0.5, 3.0})}, {"seed", 9}}, 0.05, 500.0));
  // Hits every 5 base steps: the value is held in between.
  for (std::size_t i = 0; i + 1 < r.rows(); ++i)
    if ((i + 1) % 5 != 0) {
      EXPECT_EQ(r.value(i, "n.y[1]"), r.value(i + 1, "n.y[1]")) << "row " << i;
    }
  std::vector<double> a, b;
  for (std::size_t i = 0; i < r.rows(); i += 5) {
    a.push_back(r.value(i, "n.y[0]"));
    b.push_back(r.value(i, "n.y[1]"));
  }
  ASSERT_EQ(a.size(), 10001u);
  const double n = static_cast<double>(a.size());
  const Stats sa = stats(a), sb = stats(b);
  EXPECT_NEAR(sa.mean, 0.0, 4 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(sb.mean, 0.0, 4 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(sa.stddev, 0.5, 4 * 0.5 / std::sqrt(2 * n));
  EXPECT_NEAR(sb.stddev, 3.0, 4 * 3.0 / std::sqrt(2 * n));
  // The metrics report the same statistics over the samples drawn at the updated hits.
  const json& m = r.result.metrics.at("n");
  EXPECT_EQ(m["samples"].get<long>(), 10000);
  EXPECT_NEAR(m["sample_stddev"][1].get<double>(), sb.stddev, 0.01);
}

TEST(Sources, WhiteNoiseIsReproducibleWithTheSameSeedAndDiffersWithAnother) {
  const auto series = [](const json& params, std::uint64_t run_seed) {
    return run(noiseDiagram(params, 0.01, 1.0, run_seed)).series("n.y");
  };
  const auto a = series({{"seed", 7}}, 1), b = series({{"seed", 7}}, 2), c = series({{"seed", 8}}, 1);
  EXPECT_EQ(a, b);  // an explicit seed ignores the run seed
  EXPECT_NE(a, c);
  // seed -1: derived from the run seed and the block path.
  const auto d = series(json::object(), 1), e = series(json::object(), 1), f = series(json::object(), 2);
  EXPECT_EQ(d, e);
  EXPECT_NE(d, f);
  std::size_t equal = 0;
  for (std::size_t i = 0; i < d.size(); ++i) equal += d[i] == f[i];
  EXPECT_EQ(equal, 0u);
}

}  // namespace
}  // namespace blocks_test
