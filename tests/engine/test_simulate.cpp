// The step loop: solvers against analytic solutions, state changes in update(), and run-time
// failures (NaN, throwing blocks) that stop the run but keep its rows.
#include <gtest/gtest.h>

#include <cmath>

#include "test_blocks.hpp"

using namespace sbtest;

namespace {

// dx/dt = -x, x(0) = 1: x(t) = exp(-t).
DiagramBuilder decay(const std::string& solver, double step, double t_final) {
  DiagramBuilder b;
  b.block("x", "Integrator", {{"x0", {1.0}}})
      .block("neg", "Gain", {{"K", {-1.0}}})
      .connect("x.y", "neg.u")
      .connect("neg.y", "x.u")
      .log("x.y", "x")
      .simulation(t_final, step, solver);
  return b;
}

RunResult run(const DiagramBuilder& b) {
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  return simulate(*m);
}

double maxError(const RunResult& r) {
  const auto t = column(r, "time");
  const auto x = column(r, "x");
  double e = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) e = std::max(e, std::abs(x[i] - std::exp(-t[i])));
  return e;
}

TEST(Solvers, Rk4MatchesExponential) {
  RunResult r = run(decay("rk4", 1e-3, 2.0));
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.rows(), 2001u);
  EXPECT_LT(maxError(r), 1e-12);
  EXPECT_GT(maxError(run(decay("rk4", 0.1, 2.0))), 1e-8);  // and the test can tell
}

TEST(Solvers, EulerIsFirstOrder) {
  const double e1 = std::abs(column(run(decay("euler", 0.01, 1.0)), "x").back() - std::exp(-1.0));
  const double e2 = std::abs(column(run(decay("euler", 0.005, 1.0)), "x").back() - std::exp(-1.0));
  EXPECT_GT(e1, 1e-4);
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);  // halving h halves the error, within 5%
  // Euler's exact discrete solution: x_N = (1 - h)^N.
  EXPECT_NEAR(column(run(decay("euler", 0.01, 1.0)), "x").back(), std::pow(0.99, 100), 1e-14);
}

TEST(Solvers, Dopri5LandsOnSampleHits) {
  // Major steps of 0.1 s; a delay at 0.2 s samples x: y(t_k) = x(t_k - 0.2).
  DiagramBuilder b = decay("dopri5", 0.1, 3.0);
  b.sim().rtol = 1e-10;
  b.sim().atol = 1e-12;
  b.block("s", "UnitDelay", {}, SampleTime::discrete(0.2)).connect("x.y", "s.u").log("s.y", "s");
  RunResult r = run(b);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.rows(), 31u);
  const auto t = column(r, "time");
  for (std::size_t n = 0; n < t.size(); ++n) EXPECT_EQ(t[n], static_cast<double>(n) * 0.1);
  EXPECT_LT(maxError(r), 1e-8);
  const auto s = column(r, "s");
  for (std::size_t n = 2; n < t.size(); ++n) {
    const std::size_t hit = n - n % 2;  // the last hit at or before t_n
    EXPECT_NEAR(s[n], std::exp(-(static_cast<double>(hit) - 2.0) * 0.1), 1e-8) << n;
  }
}

TEST(Solvers, Dopri5LooseToleranceIsLessAccurate) {
  DiagramBuilder b = decay("dopri5", 0.5, 5.0);
  b.sim().rtol = 1e-3;
  b.sim().atol = 1e-3;
  const double loose = maxError(run(b));
  b.sim().rtol = 1e-10;
  b.sim().atol = 1e-12;
  const double tight = maxError(run(b));
  EXPECT_LT(tight, 1e-8);
  EXPECT_GT(loose, 10 * tight);
}

TEST(Simulate, ClampInUpdatePersists) {
  // dx/dt = 1, clamped to 0.5 in update() after each output: y = 0.1 n up to 0.6, then the clamp
  // at every major step keeps it there (without it y would keep growing).
  DiagramBuilder b;
  b.block("one", "Constant", {{"value", {1.0}}})
      .block("x", "Integrator", {{"upper", {0.5}}})
      .connect("one.y", "x.u")
      .log("x.y", "x")
      .simulation(1.0, 0.1);
  const auto x = column(run(b), "x");
  ASSERT_EQ(x.size(), 11u);
  for (std::size_t n = 0; n < x.size(); ++n) EXPECT_NEAR(x[n], std::min(0.1 * n, 0.6), 1e-12) << n;
}

TEST(Simulate, NaNStopsTheRunAndKeepsRows) {
  DiagramBuilder b;
  b.block("bad", "Poison", {{"at", {0.5}}})
      .block("probe", "Probe")
      .connect("bad.y", "probe.u")
      .log("bad.y", "v")
      .simulation(1.0, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  EXPECT_FALSE(r.complete);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->code(), ErrorCode::Numerical);
  EXPECT_EQ(r.error->where().block_path, "bad");
  EXPECT_NEAR(r.error->where().time, 0.5, 1e-12);
  EXPECT_NE(r.error->message().find("output 'y' of block 'bad' (Poison) is NaN at t=0.5"),
            std::string::npos)
      << r.error->what();
  ASSERT_EQ(r.rows(), 5u);
  EXPECT_NEAR(column(r, "v").back(), 0.4, 1e-12);
  EXPECT_NEAR(r.t_end, 0.4, 1e-12);
  // finish() and metrics() ran anyway; the probe saw steps 0..5 (5 = the failing one).
  EXPECT_EQ(r.metrics["probe"]["finished"], true);
  EXPECT_EQ(r.metrics["probe"]["outputs"], 6);
}

TEST(Simulate, InfIsCaughtToo) {
  DiagramBuilder b;
  b.block("bad", "Poison", {{"at", {0.2}}, {"inf", {1}}}).simulation(1.0, 0.1);
  RunResult r = run(b);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->code(), ErrorCode::Numerical);
  EXPECT_NE(r.error->message().find("is Inf"), std::string::npos);
}

TEST(Simulate, ThrowingBlockIsReportedWithPathAndTime) {
  for (bool plain : {false, true}) {
    DiagramBuilder b;
    b.block("hot", "Thrower", {{"at", {0.3}}, {"plain", {plain ? 1.0 : 0.0}}})
        .log("hot.y", "y")
        .simulation(1.0, 0.1);
    RunResult r = run(b);
    EXPECT_FALSE(r.complete);
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->code(), ErrorCode::BlockFailure);
    EXPECT_EQ(r.error->where().block_path, "hot");
    EXPECT_NEAR(r.error->where().time, 0.3, 1e-12);
    EXPECT_NE(r.error->message().find("overheated"), std::string::npos);
    EXPECT_EQ(r.rows(), 3u);
  }
}

TEST(Simulate, ThrowInSolverStageIsDatedAtTheStage) {
  DiagramBuilder b;
  b.block("hot", "Thrower", {{"at", {0.25}}, {"in_derivatives", {1}}}).simulation(1.0, 0.1);
  RunResult r = run(b);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->code(), ErrorCode::BlockFailure);
  EXPECT_EQ(r.error->where().block_path, "hot");
  EXPECT_GT(r.error->where().time, 0.25);
  EXPECT_LE(r.error->where().time, 0.3 + 1e-12);
  EXPECT_EQ(r.rows(), 3u);  // t = 0, 0.1, 0.2
}

TEST(Simulate, ThrowingMetricsIsReportedNotFatal) {
  DiagramBuilder b;
  b.block("bm", "BadMetrics").simulation(0.2, 0.1);
  RunResult r = run(b);
  EXPECT_TRUE(r.complete);
  ASSERT_TRUE(r.metrics.contains("bm"));
  EXPECT_NE(r.metrics["bm"]["error"].get<std::string>().find("no metrics today"), std::string::npos);
}

TEST(Simulate, RootInportIsAZeroSourceAndOutportASink) {
  DiagramBuilder b;
  b.block("u", "Inport", width(2)).block("g", "Gain", {{"K", {3.0}}}).block("y", "Outport")
      .connect("u.y", "g.u").connect("g.y", "y.u").log("g.y", "g").simulation(0.2, 0.1);
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  ASSERT_EQ(m->rootOutports().size(), 1u);
  EXPECT_EQ(m->blocks()[m->rootOutports()[0]].path, "y");
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(column(r, "g[1]"), (std::vector<double>{0, 0, 0}));
  // A value placed in the Inport's signal (as a linearization does) flows through.
  m->initialize();
  const ModelSignal& s = m->signal(m->findSignal("u.y"));
  m->signalBuffer()[s.offset + 1] = 2.0;
  m->outputs(StepContext{0.0, true, 0});
  EXPECT_EQ(m->signalValue(m->findSignal("y.u"))(1), 6.0);
}

TEST(Simulate, StatesAreLaidOutContiguously) {
  DiagramBuilder b;
  b.block("c", "Constant", {{"value", {1.0, 2.0}}})
      .block("x1", "Integrator").block("d", "UnitDelay").block("x2", "Integrator")
      .block("g", "Gain")
      .connect("g.y", "x1.u").connect("c.y", "d.u").connect("g.y", "x2.u").connect("x1.y", "g.u");
  DiagramNode d = b.build();
  auto m = compile(d, testRegistry());
  EXPECT_EQ(m->continuousStates().size(), 2u);
  EXPECT_EQ(m->discreteStates().size(), 2u);
  EXPECT_EQ(m->blocks()[m->findBlock("x1")].x_offset, 0);
  EXPECT_EQ(m->blocks()[m->findBlock("x2")].x_offset, 1);
  EXPECT_EQ(m->blocks()[m->findBlock("d")].nxd, 2);
}

}  // namespace
