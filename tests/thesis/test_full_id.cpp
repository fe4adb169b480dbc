// Section 5.3.5: identifying the whole parameter vector of the vector difference equation, for
// the full (N = 4) and reduced (N = 3, 2) orders, "all of the tests resulted in unstable aircraft
// responses": the estimates undergo large transients, the surfaces run into their rate and
// position limits and control of the open-loop unstable airframe is lost.
#include <gtest/gtest.h>

#include "thesis_runs.hpp"

namespace {

class FullIdentification : public ::testing::TestWithParam<const char*> {};

TEST_P(FullIdentification, GoesUnstable) {
  const auto& r = thesis_test::scenario(GetParam());
  // Either the run stops on a numerical failure or the response diverges from the command.
  const double cmd = r.series("command[1]").maxAbs();
  const double resp = r.series("response[1]").maxAbs();
  EXPECT_TRUE(!r.complete() || resp > 10.0 * cmd) << GetParam() << ": max |q| " << resp << " vs command " << cmd;
  for (const char* s : {"ac/elevator/monitor", "ac/flaperon/monitor"})
    EXPECT_GT(r.metrics(s).at("time_at_position_limit").get<double>(), 1.0) << s << " driven into its limits";
  // The companion B1-only run of the same change stays under control (section 5.3.3).
  EXPECT_LT(thesis_test::scenario("adaptive_parameter_change").series("response[1]").maxAbs(), 2.0 * cmd);
}

INSTANTIATE_TEST_SUITE_P(Section535, FullIdentification,
                         ::testing::Values("full_id_order4", "full_id_order3", "full_id_order2"));

}  // namespace
