// The scenario files: each is closed_loop.json plus variables ("extends"), ten seconds long, and
// --set on a scenario acts like editing it: the adaptive change scenario with the change moved
// past the end of the run is, sample for sample, the no-change scenario.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "thesis_runs.hpp"

namespace {

const char* kScenarios[] = {
    "fixed_gain_parameter_change", "fixed_gain_parameter_change_noise_0.0573",
    "fixed_gain_parameter_change_noise_0.314", "adaptive_no_change", "adaptive_no_change_noise_0.00181",
    "adaptive_parameter_change", "adaptive_parameter_change_noise_0.00181_unscaled",
    "adaptive_parameter_change_noise_0.00181_scaled", "adaptive_parameter_change_noise_0.00573_scaled",
    "full_id_order4", "full_id_order3", "full_id_order2", "decoupled_gamma_clipped",
    "decoupled_gamma_zero_no_intlim", "decoupled_gamma_zero_intlim", "decoupled_q_zero_intlim"};

TEST(Scenarios, EachExtendsTheClosedLoopWithVariablesOnly) {
  std::ifstream base_in(thesis_test::thesisDir() / "closed_loop.json");
  const auto base = nlohmann::json::parse(base_in);
  for (const char* name : kScenarios) {
    std::ifstream in(thesis_test::thesisDir() / "scenarios" / (std::string(name) + ".json"));
    ASSERT_TRUE(in) << name;
    const auto s = nlohmann::json::parse(in);
    EXPECT_EQ(s.at("extends"), "../closed_loop.json") << name;
    EXPECT_EQ(s.at("name"), name);
    EXPECT_FALSE(s.contains("blocks") || s.contains("connections")) << name;
    for (const auto& [var, value] : s.at("variables").items())
      EXPECT_TRUE(base.at("variables").contains(var)) << name << ": " << var;
  }
  EXPECT_EQ(base.at("simulation").at("t_final"), 10.0);
}

TEST(Scenarios, EveryScenarioRunsTenSeconds) {
  for (const char* name : kScenarios) {
    const auto& r = thesis_test::scenario(name);
    EXPECT_TRUE(r.complete()) << name << ": " << (r.error() ? r.error()->what() : "");
    EXPECT_DOUBLE_EQ(r.tEnd(), 10.0) << name;
  }
}

TEST(Scenarios, ChangePastTheEndIsTheNoChangeRun) {
  const auto& moved = thesis_test::scenario("adaptive_parameter_change", {{"change_time", "1e9"}});
  const auto& none = thesis_test::scenario("adaptive_no_change");
  ASSERT_EQ(moved.columns(), none.columns());
  for (const char* col : {"response[0]", "response[1]", "surfaces[1]", "H_estimate[2]", "fault_r"})
    EXPECT_EQ(moved.column(col), none.column(col)) << col;
  const auto& changed = thesis_test::scenario("adaptive_parameter_change");
  EXPECT_NE(changed.column("response[1]"), none.column("response[1]"));
  EXPECT_EQ(changed.series("condition").nearest(5.99), 0.0);
  EXPECT_EQ(changed.series("condition").nearest(6.0), 1.0);
}

TEST(Scenarios, NoiseSeedChangesTheNoiseNotItsEffect) {
  const auto& a = thesis_test::scenario("fixed_gain_parameter_change_noise_0.0573");
  const auto& b = thesis_test::scenario("fixed_gain_parameter_change_noise_0.0573", {{"noise_seed", "2"}});
  EXPECT_NE(a.column("measured[0]"), b.column("measured[0]"));
  const auto ia = thesis_test::performanceIndex(a, 0), ib = thesis_test::performanceIndex(b, 0);
  EXPECT_NEAR(ia.finalErr(), ib.finalErr(), 0.3 * ia.finalErr());
}

}  // namespace
