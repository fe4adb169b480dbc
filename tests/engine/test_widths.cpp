// Width inference: forwards and backwards through blocks and aliases, mismatches naming both ends.
#include <gtest/gtest.h>

#include "test_blocks.hpp"

using namespace sbtest;

namespace {

TEST(Widths, MismatchNamesBothEnds) {
  DiagramBuilder b;
  b.block("cmd", "Constant", {{"value", {1.0}}})
      .block("ref", "Constant", {{"value", {1.0, 2.0}}})
      .block("plant", "Probe", {{"width", {2}}})
      .block("other", "Probe", {{"width", {2}}})
      .connect("ref.y", "other.u")
      .connect("cmd.y", "plant.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Width);
  EXPECT_EQ(e.message(), "width mismatch on /connections/1: 'cmd.y' has width 1 but 'plant.u' has width 2");
  EXPECT_EQ(e.where().pointer, "/connections/1");
  EXPECT_EQ(e.where().block_path, "plant");
}

TEST(Widths, ForwardThroughChain) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0, 2.0, 3.0}}})
      .block("g1", "Gain", {{"K", {2.0}}})
      .block("g2", "Gain", {{"K", {-1.0}}})
      .block("out", "Outport")
      .connect("c.y", "g1.u")
      .connect("g1.y", "g2.u")
      .connect("g2.y", "out.u")
      .log("g2.y", "v")
      .simulation(0.1, 0.1);  // t_final > 0: one step
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_EQ(m->signal(m->findSignal("g2.y")).width, 3);
  EXPECT_EQ(m->signal(m->findSignal("out.u")).width, 3);
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.columns, (std::vector<std::string>{"time", "v[0]", "v[1]", "v[2]"}));
  EXPECT_EQ(column(r, "v[2]").at(0), -6.0);
}

TEST(Widths, BackwardIntoRootInport) {
  DiagramBuilder b;
  b.block("in", "Inport").block("g", "Gain").block("p", "Probe", {{"width", {4}}})
      .connect("in.y", "g.u").connect("g.y", "p.u");
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_EQ(m->signal(m->findSignal("in.y")).width, 4);
  ASSERT_EQ(m->rootInports().size(), 1u);
  EXPECT_EQ(m->blocks()[m->rootInports()[0]].path, "in");
}

TEST(Widths, ThroughSuperblockAliasesBothWays) {
  // The width 3 is known only deep inside (the Probe); it must reach the root Inport.
  DiagramBuilder inner;
  inner.block("u", "Inport").block("p", "Probe", {{"width", {3}}}).block("y", "Outport")
      .connect("u.y", "p.u").connect("u.y", "y.u");
  DiagramBuilder b;
  b.block("in", "Inport").superblock("sb", inner).block("g", "Gain")
      .connect("in.y", "sb.u").connect("sb.y", "g.u");
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_EQ(m->signal(m->findSignal("in.y")).width, 3);
  EXPECT_EQ(m->signal(m->findSignal("g.y")).width, 3);
}

TEST(Widths, CannotInferNamesTheInport) {
  DiagramBuilder b;
  b.block("x", "Inport").block("g", "Gain").block("o", "Outport")
      .connect("x.y", "g.u").connect("g.y", "o.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Width);
  EXPECT_EQ(e.message().rfind("cannot infer the width of 'x.y'; give Inport 'x' a width", 0), 0u)
      << e.what();
  EXPECT_EQ(e.where().block_path, "x");
}

TEST(Widths, InportWidthConflictsWithOutside) {
  DiagramBuilder inner;
  inner.block("u", "Inport", width(2)).block("p", "Probe", {{"width", {2}}}).connect("u.y", "p.u");
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0}}}).superblock("sb", inner).connect("c.y", "sb.u");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Width);
  EXPECT_NE(e.message().find("'c.y' has width 1 but 'sb.u' has width 2"), std::string::npos)
      << e.what();
}

TEST(Widths, BlockInferenceErrorGetsBlockLocation) {
  DiagramBuilder b;
  b.block("a", "Constant", {{"value", {1.0}}})
      .block("b", "Constant", {{"value", {1.0, 2.0}}})
      .block("sum", "Sum")
      .connect("a.y", "sum.u1")
      .connect("b.y", "sum.u2");
  Error e = compileError(b);
  EXPECT_EQ(e.code(), ErrorCode::Width);
  EXPECT_EQ(e.where().block_path, "sum");
  EXPECT_EQ(e.where().pointer, "/blocks/2");
}

}  // namespace
