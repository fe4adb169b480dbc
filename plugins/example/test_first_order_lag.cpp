// The example plugin's test, written with the test kit (Superblock::testing): the lag's analytic
// response, its parameter checks, and the consistency of its declaration.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "superblock/testing.hpp"

namespace {

namespace sbt = superblock::testing;
using superblock::ErrorCode;

const sbt::Options kPlugin{.plugins = {EXAMPLE_PLUGIN}};  // the plugin just built

// y(0) = y0, then y = K u + (y0 - K u) e^(-t/tau) for a constant u, element by element.
TEST(FirstOrderLag, StepResponseIsTheExponential) {
  sbt::Bench bench("FirstOrderLag", {{"K", 2.0}, {"tau", 0.5}}, kPlugin);
  const sbt::Result y = bench.run({{"u", sbt::constant(1.0)}}, 2.0, 0.001);
  ASSERT_TRUE(y.complete()) << y.error()->what();
  for (double t : {0.0, 0.1, 0.5, 1.0, 2.0}) EXPECT_NEAR(y.at("y", t), 2.0 * (1.0 - std::exp(-t / 0.5)), 1e-9) << t;

  sbt::Bench wide("FirstOrderLag", {{"K", 3.0}, {"tau", 0.25}, {"y0", 1.0}}, kPlugin);
  const sbt::Result v = wide.run({{"u", sbt::constant({1.0, -1.0})}}, 1.0, 0.001);
  for (int i = 0; i < 2; ++i) {
    const double ku = i == 0 ? 3.0 : -3.0;
    for (double t : {0.0, 0.25, 1.0}) EXPECT_NEAR(v.at("y", t, i), ku + (1.0 - ku) * std::exp(-t / 0.25), 1e-9) << i << " " << t;
  }
}

// No direct feedthrough: a step in u moves y only through the state, continuously.
TEST(FirstOrderLag, StepInTheInputIsNotPassedThrough) {
  sbt::Bench bench("FirstOrderLag", {{"tau", 0.1}}, kPlugin);
  const sbt::Result y = bench.run({{"u", sbt::step(0.5, 0.0, 1.0)}}, 1.0, 0.01);
  EXPECT_EQ(y.at("y", 0.5), 0.0);
  EXPECT_NEAR(y.at("y", 1.0), 1.0 - std::exp(-0.5 / 0.1), 1e-6);
  EXPECT_EQ(bench.info().feedthrough, "none");
}

TEST(FirstOrderLag, TauMustBePositive) {
  const superblock::Error e = sbt::errorOf([] { sbt::Bench("FirstOrderLag", {{"tau", 0.0}}, kPlugin); }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/tau");
  EXPECT_EQ(e.message(), "parameter 'tau': tau = 0; expected > 0 s");
  sbt::errorOf([] { sbt::Bench("FirstOrderLag", {{"K", 2.0}}, kPlugin); }, ErrorCode::MissingKey);
}

TEST(FirstOrderLag, DeclarationIsConsistent) {
  EXPECT_EQ(sbt::checkConsistency(sbt::registry(kPlugin.plugins), "example"), std::vector<std::string>{});
}

}  // namespace
