// Ordering by direct feedthrough, algebraic loops (named block by block), false loops, and the
// Inport/Outport aliases that flattening leaves behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_blocks.hpp"

using namespace sbtest;

namespace {

int position(const Model& m, const std::string& path) {
  const auto& o = m.order();
  return static_cast<int>(std::find(o.begin(), o.end(), m.findBlock(path)) - o.begin());
}

TEST(Order, ChainDeclaredInReverseRunsInDataOrder) {
  // All constant-rate: each block runs once at t=0, so a wrong order would leave zeros.
  DiagramBuilder b;
  b.block("sink", "Probe")
      .block("g2", "Gain", {{"K", {3.0}}})
      .block("g1", "Gain", {{"K", {2.0}}})
      .block("c", "Constant", {{"value", {1.5}}})
      .connect("g2.y", "sink.u")
      .connect("g1.y", "g2.u")
      .connect("c.y", "g1.u")
      .log("g2.y")
      .simulation(0.3, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_LT(position(*m, "c"), position(*m, "g1"));
  EXPECT_LT(position(*m, "g1"), position(*m, "g2"));
  EXPECT_LT(position(*m, "g2"), position(*m, "sink"));
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(column(r, "g2.y"), (std::vector<double>{9.0, 9.0, 9.0, 9.0}));
  EXPECT_EQ(m->blocks()[m->findBlock("g2")].sample_time.kind, SampleTime::Kind::Constant);
}

TEST(Order, SinkRunsAfterItsProducer) {
  // The sink has no outputs, so no feedthrough to ask about; it still reads u in output().
  DiagramBuilder b;
  b.block("n", "Counter").block("probe", "Probe").connect("n.y", "probe.u").simulation(0.5, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_LT(position(*m, "n"), position(*m, "probe"));
  RunResult r = simulate(*m);
  EXPECT_EQ(r.metrics["probe"]["last"], 5.0);  // the counter's output at the last step, t = 0.5
}

TEST(Order, AlgebraicLoopNamesEveryBlock) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}})
      .block("sum", "Sum")
      .block("gain", "Gain", {{"K", {0.5}}})
      .block("probe", "Probe")
      .connect("c.y", "sum.u1")
      .connect("gain.y", "sum.u2")
      .connect("sum.y", "gain.u")
      .connect("sum.y", "probe.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::AlgebraicLoop);
  EXPECT_EQ(e.message().rfind("algebraic loop through: sum, gain (", 0), 0u) << e.what();
}

TEST(Order, SelfLoopIsALoop) {
  DiagramBuilder b;
  b.block("sum", "Sum").block("c", "Constant", {{"value", {1.0}}})
      .connect("c.y", "sum.u1").connect("sum.y", "sum.u2");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::AlgebraicLoop);
  EXPECT_EQ(e.message().rfind("algebraic loop through: sum (", 0), 0u) << e.what();
}

// ctrl: e = r + y (sum), u = K e (gain); root: plant closes the loop ctrl.u -> plant -> ctrl.y.
DiagramBuilder loopThroughSuperblock(const std::string& plant_type) {
  DiagramBuilder ctrl;
  ctrl.block("y", "Inport")
      .block("r", "Constant", {{"value", {1.0}}})
      .block("sum", "Sum")
      .block("gain", "Gain", {{"K", {-1.0}}})
      .block("u", "Outport")
      .connect("r.y", "sum.u1")
      .connect("y.y", "sum.u2")
      .connect("sum.y", "gain.u")
      .connect("gain.y", "u.u");
  DiagramBuilder b;
  b.superblock("ctrl", ctrl)
      .block("plant", plant_type)
      .connect("ctrl.u", "plant.u")
      .connect("plant.y", "ctrl.y")
      .log("plant.y", "x")
      .simulation(1.0, 0.001);
  return b;
}

TEST(Order, AlgebraicLoopThroughSuperblockUsesFullPaths) {
  Error e = compileError(loopThroughSuperblock("Gain"));
  EXPECT_EQ(e.code(), ErrorCode::AlgebraicLoop);
  EXPECT_EQ(e.message().rfind("algebraic loop through: ctrl/sum, ctrl/gain, plant (", 0), 0u)
      << e.what();
  EXPECT_EQ(e.where().block_path, "ctrl/sum");
}

TEST(Order, LoopBrokenByIntegratorIsNotALoop) {
  // dx/dt = -(1 + x) + ... : x' = u, u = -(r + x) with r = 1 -> x(t) = -1 + e^-t.
  DiagramNode d = loopThroughSuperblock("Integrator").build();
  auto m = compile(d, testRegistry());
  EXPECT_LT(position(*m, "plant"), position(*m, "ctrl/sum"));
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  EXPECT_NEAR(column(r, "x").back(), -1.0 + std::exp(-1.0), 1e-12);
}

TEST(Order, LoopBrokenByDelayIsNotALoop) {
  // x(k+1) = -(1 + x(k)) from x(0) = 0: 0, -1, 0, -1, ...
  DiagramBuilder b = loopThroughSuperblock("UnitDelay");
  b.simulation(0.005, 0.001);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(column(r, "x"), (std::vector<double>{0, -1, 0, -1, 0, -1}));
}

TEST(Order, RingOfAliasesIsALoop) {
  DiagramBuilder inner;
  inner.block("a", "Inport").block("b", "Outport").connect("a.y", "b.u");
  DiagramBuilder b;
  b.superblock("sb", inner).connect("sb.b", "sb.a");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::AlgebraicLoop);
  EXPECT_NE(e.message().find("sb"), std::string::npos) << e.what();
}

// Three levels: l1 { in -> l2 { in -> l3 { in -> g -> out } -> out } -> out }.
DiagramBuilder level(const std::string& inner_id, std::optional<DiagramBuilder> inner) {
  DiagramBuilder d;
  d.block("in", "Inport");
  if (inner) {
    d.superblock(inner_id, *inner).connect("in.y", inner_id + ".in").connect(inner_id + ".out", "out.u");
  } else {
    d.block("g", "Gain", {{"K", {2.0}}}).connect("in.y", "g.u").connect("g.y", "out.u").log("g.y", "gy");
  }
  d.block("out", "Outport");
  return d;
}

TEST(Aliases, ThreeLevelsBindStraightToTheProducer) {
  DiagramBuilder l3 = level("", std::nullopt);
  DiagramBuilder l2 = level("l3", l3);
  l2.log("l3.g.y", "deep");
  DiagramBuilder l1 = level("l2", l2);
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {5.0}}})
      .superblock("l1", l1)
      .block("sink", "Probe")
      .connect("c.y", "l1.in")
      .connect("l1.out", "sink.u")
      .log("l1.out", "top")
      .log("l1.l2.l3.g.y", "path")
      .simulation(0.1, 0.1);  // t_final > 0: one step
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());

  // Only the three real blocks execute; the aliases are names, not copies.
  ASSERT_EQ(m->blocks().size(), 3u);
  EXPECT_EQ(m->blocks()[1].path, "l1/l2/l3/g");
  const int c = m->findSignal("c.y");
  const int g = m->findSignal("l1/l2/l3/g.y");
  EXPECT_EQ(m->findSignal("l1/l2/l3/g.u"), c);
  EXPECT_EQ(m->findSignal("l1.in"), c);
  EXPECT_EQ(m->findSignal("l1/l2/l3/in.y"), c);
  EXPECT_EQ(m->findSignal("l1.out"), g);
  EXPECT_EQ(m->findSignal("sink.u"), g);
  EXPECT_EQ(m->blocks()[m->findBlock("l1/l2/l3/g")].inputs[0], c);
  EXPECT_EQ(m->blocks()[m->findBlock("sink")].inputs[0], g);

  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.columns, (std::vector<std::string>{"time", "top", "path", "l1/l2/deep", "l1/l2/l3/gy"}));
  for (const char* col : {"top", "path", "l1/l2/deep", "l1/l2/l3/gy"}) EXPECT_EQ(column(r, col).at(0), 10.0) << col;
}

TEST(Logs, DuplicateColumnIsAnError) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}}).block("g", "Gain").connect("c.y", "g.u")
      .log("c.y", "x").log("g.y", "x");
  Error e = compileError(b);
  EXPECT_EQ(e.where().pointer, "/logs/1");
  EXPECT_NE(e.message().find("log column 'x' is already used by /logs/0"), std::string::npos) << e.what();
}

TEST(Logs, UnknownPortSuggests) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}}).log("c.yy");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::UnknownPort);
  EXPECT_NE(e.message().find("did you mean 'y'?"), std::string::npos) << e.what();
}

}  // namespace
