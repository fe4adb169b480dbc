// Sample-time resolution and the multirate tick schedule.
#include <gtest/gtest.h>

#include "test_blocks.hpp"

using namespace sbtest;

namespace {

SampleTime rateOf(const Model& m, const std::string& path) {
  return m.blocks().at(m.findBlock(path)).sample_time;
}

TEST(SampleTimes, InheritedFromInputs) {
  DiagramBuilder b;
  b.block("k", "Constant", {{"value", {1.0}}})
      .block("d3", "UnitDelay", {}, SampleTime::discrete(0.3))
      .block("d2", "UnitDelay", {}, SampleTime::discrete(0.2))
      .block("slow", "Gain")         // <- d3: discrete 0.3
      .block("mixed", "Sum")         // <- d3 and the constant: still 0.3
      .block("clash", "Sum")         // <- d3 and d2: continuous
      .block("still", "Gain")        // <- constant: constant
      .block("dflt", "UnitDelay")    // Discrete rule, nothing given: the base step
      .block("src", "Poison", {{"at", {100.0}}})  // Source rule: continuous
      .connect("k.y", "d3.u").connect("k.y", "d2.u").connect("k.y", "dflt.u")
      .connect("d3.y", "slow.u")
      .connect("d3.y", "mixed.u1").connect("k.y", "mixed.u2")
      .connect("d3.y", "clash.u1").connect("d2.y", "clash.u2")
      .connect("k.y", "still.u")
      .simulation(1.0, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_EQ(rateOf(*m, "slow"), SampleTime::discrete(0.3));
  EXPECT_EQ(rateOf(*m, "mixed"), SampleTime::discrete(0.3));
  EXPECT_EQ(rateOf(*m, "clash"), SampleTime::continuous());
  EXPECT_EQ(rateOf(*m, "still"), SampleTime::constant());
  EXPECT_EQ(rateOf(*m, "k"), SampleTime::constant());
  EXPECT_EQ(rateOf(*m, "dflt"), SampleTime::discrete(0.1));
  EXPECT_EQ(rateOf(*m, "src"), SampleTime::continuous());
  EXPECT_EQ(m->blocks()[m->findBlock("slow")].period_ticks, 3);
}

TEST(SampleTimes, EnclosingSuperblockRateApplies) {
  DiagramBuilder inner2;
  inner2.block("u", "Inport").block("d", "UnitDelay").block("g", "Gain").block("x", "Integrator")
      .block("own", "UnitDelay", {}, SampleTime::discrete(0.4))
      .connect("u.y", "d.u").connect("d.y", "g.u").connect("u.y", "x.u").connect("u.y", "own.u");
  DiagramBuilder inner1;
  inner1.block("u", "Inport").superblock("deep", inner2).connect("u.y", "deep.u");
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}})
      .superblock("ctrl", inner1, SampleTime::discrete(0.2))
      .connect("c.y", "ctrl.u")
      .simulation(1.0, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_EQ(rateOf(*m, "ctrl/deep/d"), SampleTime::discrete(0.2));   // Discrete rule
  EXPECT_EQ(rateOf(*m, "ctrl/deep/g"), SampleTime::discrete(0.2));   // Inherited rule
  EXPECT_EQ(rateOf(*m, "ctrl/deep/x"), SampleTime::continuous());    // Continuous rule
  EXPECT_EQ(rateOf(*m, "ctrl/deep/own"), SampleTime::discrete(0.4));  // its own wins
  EXPECT_EQ(rateOf(*m, "c"), SampleTime::constant());                 // outside
}

TEST(SampleTimes, NonIntegerRatioIsAnError) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}})
      .block("x", "UnitDelay", {}, SampleTime::discrete(0.015))
      .connect("c.y", "x.u")
      .simulation(1.0, 0.01);
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::SampleTime);
  EXPECT_EQ(e.message(), "sample time 0.015 of block 'x' is not an integer multiple of the base step 0.01");
  EXPECT_EQ(e.where().pointer, "/blocks/1/sample_time");
}

TEST(SampleTimes, NonIntegerOffsetIsAnError) {
  DiagramBuilder b;
  b.block("n", "Counter", {}, SampleTime::discrete(0.02, 0.005)).simulation(1.0, 0.01);
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::SampleTime);
  EXPECT_NE(e.message().find("offset 0.005"), std::string::npos) << e.what();
}

TEST(SampleTimes, SuperblockRateCheckedAgainstBaseStep) {
  DiagramBuilder inner;
  inner.block("n", "Counter");
  DiagramBuilder b;
  b.superblock("ctrl", inner, SampleTime::discrete(0.025)).simulation(1.0, 0.01);
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::SampleTime);
  EXPECT_EQ(e.where().pointer, "/blocks/0/sample_time");
  EXPECT_NE(e.message().find("from its superblock 'ctrl'"), std::string::npos) << e.what();
}

TEST(SampleTimes, DiscreteSampleTimeOnContinuousBlockIsAnError) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}})
      .block("x", "Integrator", {}, SampleTime::discrete(0.1))
      .connect("c.y", "x.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::SampleTime);
  EXPECT_EQ(e.where().block_path, "x");
}

TEST(SampleTimes, FinalTimeMustBeAMultipleOfTheStep) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}}).simulation(1.005, 0.01);
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::SampleTime);
  EXPECT_EQ(e.where().pointer, "/simulation/t_final");
}

TEST(SampleTimes, MultirateCounters) {
  // h = 0.1. "slow": period 3h, offset h -> hits at ticks 1, 4, 7, 10; it outputs x(k) then
  // counts, and holds its output in between. "fast" runs at every tick. "twice" inherits slow's
  // rate and is computed only at slow's hits.
  DiagramBuilder b;
  b.block("slow", "Counter", {}, SampleTime::discrete(0.3, 0.1))
      .block("fast", "Counter")
      .block("twice", "Gain", {{"K", {2.0}}})
      .connect("slow.y", "twice.u")
      .log("slow.y", "slow")
      .log("fast.y", "fast")
      .log("twice.y", "twice")
      .simulation(1.0, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  const ModelBlock& slow = m->blocks()[m->findBlock("slow")];
  EXPECT_EQ(slow.period_ticks, 3);
  EXPECT_EQ(slow.offset_ticks, 1);
  EXPECT_EQ(rateOf(*m, "twice"), SampleTime::discrete(0.3, 0.1));
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.rows(), 11u);
  EXPECT_EQ(column(r, "slow"), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 3}));
  EXPECT_EQ(column(r, "twice"), (std::vector<double>{0, 0, 0, 0, 2, 2, 2, 4, 4, 4, 6}));
  EXPECT_EQ(column(r, "fast"), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  const std::vector<double> t = column(r, "time");
  for (std::size_t n = 0; n < t.size(); ++n) EXPECT_EQ(t[n], static_cast<double>(n) * 0.1);
}

TEST(SampleTimes, LogInterval) {
  DiagramBuilder b;
  b.block("fast", "Counter").log("fast.y", "n").simulation(1.0, 0.1);
  b.sim().log_interval = 0.3;
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  EXPECT_EQ(column(r, "n"), (std::vector<double>{0, 3, 6, 9}));
}

}  // namespace
