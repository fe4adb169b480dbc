// sensors.json (Figure 4-8): no noise and no filter passes the signal through unchanged; the
// 40 Hz anti-aliasing filter is 2 pi 40 / (s + 2 pi 40); the noise is zero-mean white Gaussian
// with the given standard deviation, independent per channel, a new sample every 0.01 s, and
// reproducible from noise_seed.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "aero_fixture.hpp"

namespace {

using nlohmann::json;

json diagram(double stddev, int antialias, int seed = 7, double t_final = 1.0) {
  return {{"format", "superblock/1"},
          {"simulation", {{"t_final", t_final}, {"step", 0.001}, {"solver", "rk4"}}},
          {"blocks",
           {{{"id", "y"}, {"type", "Step"}, {"params", {{"time", 0.1}, {"before", json::array({0.0, 0.0})}, {"after", json::array({1.0, -2.0})}}}},
            {{"id", "sens"}, {"type", "SuperBlock"}, {"diagram", "sensors.json"},
             {"params", {{"noise_stddev", stddev}, {"antialias", antialias}, {"noise_seed", seed}}}},
            {{"id", "sink"}, {"type", "Terminator"}}}},
          {"connections", aero_test::links({{"y.y", "sens.y"}, {"sens.y_meas", "sink.u"}})},
          {"log", json::parse(R"([{"signal": "y.y", "name": "y"}, {"signal": "sens.y_meas", "name": "m"}])")}};
}

TEST(Sensors, OffMeansExactPassThrough) {
  const aero_test::Run r = aero_test::run(diagram(0.0, 0));
  for (int i = 0; i < 2; ++i) EXPECT_EQ(r.column("m[" + std::to_string(i) + "]"), r.column("y[" + std::to_string(i) + "]"));
}

TEST(Sensors, AntiAliasFilterIsFirstOrder40Hz) {
  json d = diagram(0.0, 1);
  d["blocks"][0] = {{"id", "y"}, {"type", "Constant"}, {"params", {{"value", json::array({1.0, -2.0})}}}};
  const aero_test::Run r = aero_test::run(d);
  const auto t = r.column("time"), m0 = r.column("m[0]"), m1 = r.column("m[1]");
  const double w = 2 * M_PI * 40.0;  // omega h = 0.25: RK4 error below 2e-5
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double expect = 1.0 - std::exp(-w * t[k]);
    EXPECT_NEAR(m0[k], expect, 5e-5) << "t = " << t[k];
    EXPECT_NEAR(m1[k], -2.0 * expect, 1e-4) << "t = " << t[k];
  }
}

TEST(Sensors, NoiseIsWhiteGaussianPerChannelAndSeeded) {
  const double sd = 0.1;
  const aero_test::Run r = aero_test::run(diagram(sd, 0, 7, 20.0));
  const auto y0 = r.column("y[0]"), y1 = r.column("y[1]"), m0 = r.column("m[0]"), m1 = r.column("m[1]");
  std::vector<double> n0, n1;  // one noise sample per 0.01 s hit
  for (std::size_t k = 0; k < y0.size(); k += 10) {
    n0.push_back(m0[k] - y0[k]);
    n1.push_back(m1[k] - y1[k]);
    if (k + 9 < y0.size()) EXPECT_EQ(m0[k + 9] - y0[k + 9], n0.back());  // held between hits
  }
  const auto stats = [](const std::vector<double>& v, double& mean, double& sdev) {
    mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double s = 0;
    for (double x : v) s += (x - mean) * (x - mean);
    sdev = std::sqrt(s / (v.size() - 1));
  };
  double mu0, sd0, mu1, sd1;
  stats(n0, mu0, sd0);
  stats(n1, mu1, sd1);
  const double n = static_cast<double>(n0.size());  // 2001 samples
  EXPECT_NEAR(mu0, 0.0, 4 * sd / std::sqrt(n));
  EXPECT_NEAR(mu1, 0.0, 4 * sd / std::sqrt(n));
  EXPECT_NEAR(sd0, sd, 4 * sd / std::sqrt(2 * n));
  EXPECT_NEAR(sd1, sd, 4 * sd / std::sqrt(2 * n));
  double cross = 0, lag1 = 0;
  for (std::size_t k = 0; k < n0.size(); ++k) {
    cross += (n0[k] - mu0) * (n1[k] - mu1);
    if (k > 0) lag1 += (n0[k] - mu0) * (n0[k - 1] - mu0);
  }
  EXPECT_LT(std::abs(cross / (n * sd0 * sd1)), 4 / std::sqrt(n));  // independent channels
  EXPECT_LT(std::abs(lag1 / (n * sd0 * sd0)), 4 / std::sqrt(n));   // white

  const aero_test::Run same = aero_test::run(diagram(sd, 0, 7, 20.0));
  const aero_test::Run other = aero_test::run(diagram(sd, 0, 8, 20.0));
  EXPECT_EQ(same.column("m[0]"), m0);
  EXPECT_NE(other.column("m[0]"), m0);
}

}  // namespace
