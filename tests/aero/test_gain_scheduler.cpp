// GainScheduler schedules: a step holds the new condition from t_start on, a ramp interpolates
// the parameters linearly, the schedule may be driven by variables (change_time), and schedules
// that do not chain are rejected with the row named.
#include <gtest/gtest.h>

#include <cmath>

#include "aero_fixture.hpp"
#include "superblock/sdk/error.hpp"

namespace {

using nlohmann::json;

// Conditions: row k = (10 k, -k) for k = 0, 1, 2.
json diagram(const json& schedule, double t_final = 5.0) {
  json sched = {{"id", "s"},
                {"type", "GainScheduler"},
                {"params", {{"values", json::parse("[[0, 0], [10, -1], [20, -2]]")}}}};
  if (!schedule.is_null()) sched["params"]["schedule"] = schedule;
  return {{"format", "superblock/1"},
          {"variables", {{"change_time", 1.0}}},
          {"simulation", {{"t_final", t_final}, {"step", 0.01}}},
          {"blocks", {sched, {{"id", "sink"}, {"type", "Terminator"}}, {{"id", "sink2"}, {"type", "Terminator"}}}},
          {"connections", aero_test::links({{"s.y", "sink.u"}, {"s.condition", "sink2.u"}})},
          {"log", json::parse(R"([{"signal": "s.y", "name": "p"}, {"signal": "s.condition", "name": "c"}])")}};
}

TEST(GainScheduler, StepThenRamp) {
  // Step 0 -> 1 at change_time = 1 s; ramp 1 -> 2 from 2 s to 4 s.
  const aero_test::Run r = aero_test::run(diagram(json::parse(R"([["change_time", "change_time", 0, 1], [2, 4, 1, 2]])")));
  const auto t = r.column("time"), p0 = r.column("p[0]"), p1 = r.column("p[1]"), c = r.column("c");
  ASSERT_EQ(t.size(), 501u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double tk = t[k];
    double cond;
    if (tk < 1.0 - 1e-9) cond = 0;
    else if (tk < 2.0 - 1e-9) cond = 1;
    else if (tk < 4.0) cond = 1 + (tk - 2.0) / 2.0;
    else cond = 2;
    EXPECT_NEAR(c[k], cond, 1e-9) << "t = " << tk;
    EXPECT_NEAR(p0[k], 10 * cond, 1e-9) << "t = " << tk;
    EXPECT_NEAR(p1[k], -cond, 1e-9) << "t = " << tk;
  }
  EXPECT_NEAR(r.at("p[0]", 300), 15.0, 1e-9);  // half-way through the ramp at t = 3 s
}

TEST(GainScheduler, NoScheduleHoldsInitialAndLateChangeNeverHappens) {
  json d = diagram(nullptr);
  d["blocks"][0]["params"]["initial"] = 2;
  const aero_test::Run r = aero_test::run(d);
  for (double v : r.column("p[0]")) EXPECT_EQ(v, 20.0);

  superblock::LoadOptions o;
  o.set["change_time"] = "1e9";  // "past the end = no change"
  const aero_test::Run late =
      aero_test::run(diagram(json::parse(R"([["change_time", "change_time", 0, 1]])")), "aero_test.json", o);
  for (double v : late.column("c")) EXPECT_EQ(v, 0.0);
}

superblock::Error scheduleError(const json& schedule) {
  try {
    aero_test::run(diagram(schedule));
  } catch (const superblock::Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an error for schedule " << schedule.dump();
  return superblock::Error(superblock::ErrorCode::Internal, {}, "none");
}

TEST(GainScheduler, BadSchedulesNameTheRow) {
  {
    const auto e = scheduleError(json::parse("[[1, 1, 0, 1], [2, 2, 0, 2]]"));
    EXPECT_EQ(e.code(), superblock::ErrorCode::ParamValue);
    EXPECT_NE(e.message().find("row 1"), std::string::npos) << e.what();
    EXPECT_NE(e.where().pointer.find("/params/schedule"), std::string::npos) << e.where().pointer;
  }
  EXPECT_NE(scheduleError(json::parse("[[1, 1, 0, 3]]")).message().find("not a condition index"),
            std::string::npos);
  EXPECT_NE(scheduleError(json::parse("[[2, 1, 0, 1]]")).message().find("t_start <= t_end"),
            std::string::npos);
  EXPECT_NE(scheduleError(json::parse("[[1, 3, 0, 1], [2, 2, 1, 0]]")).message().find("before the previous row ends"),
            std::string::npos);
  EXPECT_NE(scheduleError(json::parse("[[1, 1, 0]]")).message().find("t_start, t_end, from, to"),
            std::string::npos);
}

TEST(GainScheduler, FileAndValuesAreExclusive) {
  json d = diagram(nullptr);
  d["blocks"][0]["params"]["file"] = "data/afti_f16.json";
  try {
    aero_test::run(d);
    FAIL() << "expected an error";
  } catch (const superblock::Error& e) {
    EXPECT_EQ(e.code(), superblock::ErrorCode::ParamValue);
    EXPECT_NE(e.message().find("not both"), std::string::npos) << e.what();
  }
}

}  // namespace
