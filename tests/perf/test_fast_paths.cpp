// The engine's fast paths give the same results as the straightforward ones. Stage pruning
// (core/simulate/simulate_internal.hpp: at solver stages only the Continuous blocks that feed a state
// derivative run)
// must leave every logged sample bit for bit unchanged, with each solver, on the flagship and on
// a generated chain mixing continuous and discrete blocks; and it must actually prune. The same
// for the StepHints plan (views for Demux, no update() calls for memoryless blocks, scheduler
// outputs held at stages) against the plan that calls every block.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/testing.hpp"
#include "superblock/host/registry.hpp"
#include "simulate/simulate_internal.hpp"  // core/: the stage-pruning switch

namespace {

const superblock::Registry& registry() { return superblock::testing::registry(); }

std::filesystem::path thesis() { return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis"; }

nlohmann::json flagship(const std::string& solver) {
  return {{"format", "superblock/1"},
          {"extends", "../closed_loop.json"},
          {"name", "flagship_" + solver},
          {"variables", {{"adaptive", 1}, {"change_time", 6.0}}},
          {"simulation", {{"solver", solver}, {"t_final", 8.0}}}};
}

// Sine -> (TransferFunction -> Gain -> UnitDelay -> Saturation -> TransferFunction ...) with a
// Gain after each filter that only feeds a discrete block: pruned at stages.
nlohmann::json chain(const std::string& solver) {
  using nlohmann::json;
  json bl = json::array({{{"id", "b0"}, {"type", "Sine"}, {"params", {{"amplitude", 1.0}, {"frequency", 3.0}}}}});
  json conn = json::array();
  for (int i = 1; i < 41; ++i) {
    const std::string id = "b" + std::to_string(i);
    switch (i % 4) {
      case 1: bl.push_back({{"id", id}, {"type", "TransferFunction"}, {"params", {{"num", {2.0}}, {"den", {1.0, 2.0}}}}}); break;
      case 2: bl.push_back({{"id", id}, {"type", "Gain"}, {"params", {{"K", 1.5}}}}); break;
      case 3: bl.push_back({{"id", id}, {"type", "UnitDelay"}, {"sample_time", 0.01}, {"params", {{"x0", 0.1}}}}); break;
      default: bl.push_back({{"id", id}, {"type", "Saturation"}, {"params", {{"lower", -0.8}, {"upper", 0.8}}}}); break;
    }
    conn.push_back({"b" + std::to_string(i - 1) + ".y", id + ".u"});
  }
  return {{"format", "superblock/1"}, {"name", "chain"},
          {"simulation", {{"t_final", 2.0}, {"step", 0.001}, {"solver", solver}}},
          {"blocks", bl}, {"connections", conn},
          {"log", json::array({{{"signal", "b40.y"}}, {{"signal", "b37.y"}}, {{"signal", "b2.y"}}})}};
}

struct Both {
  superblock::RunResult pruned, full;
  std::size_t stage_blocks = 0, minor_blocks = 0;
};

Both runBoth(const nlohmann::json& doc, const std::filesystem::path& as_file) {
  const superblock::DiagramNode d = superblock::loadDiagram(doc, as_file, registry(), {});
  auto m = superblock::compile(d, registry());
  Both b;
  b.stage_blocks = superblock::stageBlocks(*m).size();
  for (const auto& blk : m->blocks()) b.minor_blocks += blk.sample_time.isContinuous();
  EXPECT_TRUE(superblock::stagePruning());
  b.pruned = superblock::simulate(*m);
  superblock::setStagePruning(false);
  b.full = superblock::simulate(*m);
  superblock::setStagePruning(true);
  return b;
}

void expectSame(const superblock::RunResult& fast, const superblock::RunResult& ref, const char* what) {
  ASSERT_TRUE(fast.complete) << (fast.error ? fast.error->what() : "");
  ASSERT_TRUE(ref.complete);
  ASSERT_EQ(fast.columns, ref.columns);
  ASSERT_EQ(fast.samples.size(), ref.samples.size());
  ASSERT_GT(fast.rows(), 100u);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ref.samples.size(); ++i) differ += fast.samples[i] != ref.samples[i];
  EXPECT_EQ(differ, 0u) << "samples that differ between " << what;
}

void expectIdentical(const Both& b) { expectSame(b.pruned, b.full, "the pruned and the full stage pass"); }

class StagePruning : public ::testing::TestWithParam<std::string> {};

TEST_P(StagePruning, FlagshipUnchanged) {
  const Both b = runBoth(flagship(GetParam()), thesis() / "scenarios" / "fast_path_test.json");
  expectIdentical(b);
  // The command table chain, H_fixed, H_select and the actuator monitors are not needed at stages.
  EXPECT_LT(b.stage_blocks + 8, b.minor_blocks);
}

TEST_P(StagePruning, MixedChainUnchanged) {
  const Both b = runBoth(chain(GetParam()), thesis() / "fast_path_chain.json");
  expectIdentical(b);
  EXPECT_LT(b.stage_blocks, b.minor_blocks);
}

INSTANTIATE_TEST_SUITE_P(Solvers, StagePruning, ::testing::Values("rk4", "euler", "dopri5"));

// The finiteness check of every major step is one vectorised pass; the failing element must still
// be located exactly: element 2 of a width-3 signal, at the first step it overflows.
TEST(FiniteCheck, LocatesTheElementAndTheStep) {
  const nlohmann::json doc = {
      {"format", "superblock/1"}, {"name", "overflow"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.001}}},
      {"blocks", {{{"id", "s"}, {"type", "Step"}, {"params", {{"time", 0.25}, {"before", {0.0, 0.0, 0.0}}, {"after", {1.0, -1.0, 1e308}}}}},
                  {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", 10.0}}}}}},
      {"connections", nlohmann::json::array({nlohmann::json::array({"s.y", "g.u"})})},
      {"log", nlohmann::json::array({{{"signal", "g.y"}}})}};
  const superblock::DiagramNode d = superblock::loadDiagram(doc, thesis() / "overflow.json", registry(), {});
  auto m = superblock::compile(d, registry());
  const superblock::RunResult r = superblock::simulate(*m);
  ASSERT_FALSE(r.complete);
  ASSERT_TRUE(r.error.has_value());
  EXPECT_EQ(r.error->code(), superblock::ErrorCode::Numerical);
  EXPECT_NE(r.error->message().find("element 2 of output 'y' of block 'g' (Gain) is Inf at t=0.25"), std::string::npos)
      << r.error->message();
  EXPECT_EQ(r.rows(), 250u);  // t = 0 .. 0.249 kept
}

// ---- StepHints: the hinted plan against the plan that calls every block ----

struct HintRuns {
  superblock::RunResult hinted, plain;
  int views = 0, held = 0, on_demand = 0;
  std::size_t hinted_signals = 0, plain_signals = 0;
};

HintRuns runHints(const nlohmann::json& doc, const std::filesystem::path& as_file) {
  const superblock::DiagramNode d = superblock::loadDiagram(doc, as_file, registry(), {});
  HintRuns h;
  EXPECT_TRUE(superblock::stepHints());
  auto hinted = superblock::compile(d, registry());
  superblock::setStepHints(false);
  auto plain = superblock::compile(d, registry());
  superblock::setStepHints(true);
  for (const auto& b : hinted->blocks()) h.views += b.view, h.held += b.held_at_stages, h.on_demand += b.on_demand;
  for (const auto& b : plain->blocks()) EXPECT_FALSE(b.view || b.held_at_stages || b.on_demand) << b.path;
  h.hinted_signals = hinted->signalBuffer().size();
  h.plain_signals = plain->signalBuffer().size();
  h.hinted = superblock::simulate(*hinted);
  h.plain = superblock::simulate(*plain);
  return h;
}

void expectIdentical(const HintRuns& h) { expectSame(h.hinted, h.plain, "the hinted and the plain plan"); }

class StepHintsPlan : public ::testing::TestWithParam<std::string> {};

TEST_P(StepHintsPlan, FlagshipUnchanged) {
  const HintRuns h = runHints(flagship(GetParam()), thesis() / "scenarios" / "fast_path_test.json");
  expectIdentical(h);
  // cmd_split and the H / surface splits are views; the A, B, H and limit schedulers step only.
  EXPECT_GE(h.views, 3);
  EXPECT_GE(h.held, 4);
  EXPECT_GE(h.on_demand, 3);  // q_shape, H_fixed, H_select: read by the 10 ms CTRL and the logs only
  EXPECT_LT(h.hinted_signals, h.plain_signals);
}

INSTANTIATE_TEST_SUITE_P(Solvers, StepHintsPlan, ::testing::Values("rk4", "euler", "dopri5"));

// A Demux of a Demux of a Mux: the Mux's inputs are written into its output, the inner views resolve through the outer one into the Mux's
// storage, every logged view equals its element of the source, and the plain plan agrees.
TEST(StepHintsViews, ViewOfAViewIsTheSourceElement) {
  using nlohmann::json;
  const json doc = {
      {"format", "superblock/1"}, {"name", "views"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.01}}},
      {"blocks", {{{"id", "a"}, {"type", "Sine"}, {"params", {{"amplitude", 1.0}, {"frequency", 2.0}}}},
                  {{"id", "b"}, {"type", "TransferFunction"}, {"params", {{"num", {1.0}}, {"den", {1.0, 3.0}}}}},
                  {{"id", "c"}, {"type", "Step"}, {"params", {{"time", 0.5}, {"after", 2.0}}}},
                  {{"id", "mux"}, {"type", "Mux"}, {"params", {{"widths", {1, 1, 1}}}}},
                  {{"id", "outer"}, {"type", "Demux"}, {"params", {{"widths", {2, 1}}}}},
                  {{"id", "inner"}, {"type", "Demux"}, {"params", {{"widths", {1, 1}}}}},
                  {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", -3.0}}}}}},
      {"connections", json::array({json::array({"a.y", "mux.u1"}), json::array({"a.y", "b.u"}),
                                   json::array({"b.y", "mux.u2"}), json::array({"c.y", "mux.u3"}),
                                   json::array({"mux.y", "outer.u"}), json::array({"outer.y1", "inner.u"}),
                                   json::array({"inner.y2", "g.u"})})},
      {"log", json::array({{{"signal", "inner.y1"}}, {{"signal", "inner.y2"}}, {{"signal", "outer.y2"}},
                           {{"signal", "a.y"}}, {{"signal", "b.y"}}, {{"signal", "c.y"}}, {{"signal", "g.y"}}})}};
  const HintRuns h = runHints(doc, thesis() / "views_test.json");
  expectIdentical(h);
  EXPECT_EQ(h.views, 3);  // mux (a, b, c write into it), outer, inner
  EXPECT_EQ(h.plain_signals - h.hinted_signals, 8u);  // a, b, c; outer's 2 + 1; inner's 1 + 1
  const superblock::RunResult& r = h.hinted;
  ASSERT_EQ(r.columns.size(), 8u);
  for (std::size_t row = 0; row < r.rows(); ++row) {
    const double* v = r.samples.data() + row * r.columns.size();
    EXPECT_EQ(v[1], v[4]);  // inner.y1 = a.y
    EXPECT_EQ(v[2], v[5]);  // inner.y2 = b.y
    EXPECT_EQ(v[3], v[6]);  // outer.y2 = c.y
    EXPECT_EQ(v[7], -3.0 * v[5]);
  }
}

// A Mux fed the same signal twice cannot hold it in two places: it stays a copying block.
TEST(StepHintsViews, MuxOfOneSignalTwiceStillCopies) {
  using nlohmann::json;
  const json doc = {
      {"format", "superblock/1"}, {"name", "mux_twice"},
      {"simulation", {{"t_final", 2.0}, {"step", 0.01}}},
      {"blocks", {{{"id", "a"}, {"type", "Sine"}, {"params", {{"amplitude", 1.0}, {"frequency", 2.0}}}},
                  {{"id", "mux"}, {"type", "Mux"}, {"params", {{"widths", {1, 1}}}}},
                  {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", json::array({json::array({1.0, -2.0})})}}}}}},
      {"connections", json::array({json::array({"a.y", "mux.u1"}), json::array({"a.y", "mux.u2"}),
                                   json::array({"mux.y", "g.u"})})},
      {"log", json::array({{{"signal", "a.y"}}, {{"signal", "g.y"}}})}};
  const HintRuns h = runHints(doc, thesis() / "mux_twice.json");
  expectIdentical(h);
  EXPECT_EQ(h.views, 0);
  const superblock::RunResult& r = h.hinted;
  for (std::size_t row = 0; row < r.rows(); ++row)
    EXPECT_EQ(r.samples[row * 3 + 2], r.samples[row * 3 + 1] + -2.0 * r.samples[row * 3 + 1]);
}

// On-demand major steps: a Gain read only by a 50 ms zero-order hold and a 50 ms log runs at that
// rate; one also read every step (by an integrator) keeps running every step; both plans agree.
TEST(StepHintsOnDemand, RunsAtTheRateOfItsReaders) {
  using nlohmann::json;
  const json doc = {
      {"format", "superblock/1"}, {"name", "on_demand"},
      {"simulation", {{"t_final", 6.0}, {"step", 0.01}, {"log_interval", 0.05}}},
      {"blocks", {{{"id", "s"}, {"type", "Sine"}, {"params", {{"amplitude", 1.0}, {"frequency", 5.0}}}},
                  {{"id", "slow"}, {"type", "Gain"}, {"params", {{"K", 2.0}}}},
                  {{"id", "hold"}, {"type", "ZeroOrderHold"}, {"sample_time", 0.05}},
                  {{"id", "fast"}, {"type", "Gain"}, {"params", {{"K", -1.0}}}},
                  {{"id", "int"}, {"type", "Integrator"}},
                  {{"id", "hold2"}, {"type", "ZeroOrderHold"}, {"sample_time", 0.05}}}},
      {"connections", json::array({json::array({"s.y", "slow.u"}), json::array({"slow.y", "hold.u"}),
                                   json::array({"s.y", "fast.u"}), json::array({"fast.y", "int.u"}),
                                   json::array({"fast.y", "hold2.u"})})},
      {"log", json::array({{{"signal", "hold.y"}}, {{"signal", "slow.y"}}, {{"signal", "int.y"}}, {{"signal", "hold2.y"}}})}};
  const superblock::DiagramNode d = superblock::loadDiagram(doc, thesis() / "on_demand.json", registry(), {});
  auto m = superblock::compile(d, registry());
  EXPECT_TRUE(m->blocks()[m->findBlock("slow")].on_demand);
  EXPECT_FALSE(m->blocks()[m->findBlock("fast")].on_demand);  // the integrator reads it every step
  EXPECT_FALSE(m->blocks()[m->findBlock("s")].on_demand);     // fast reads it every step
  const HintRuns h = runHints(doc, thesis() / "on_demand.json");
  expectIdentical(h);
  EXPECT_EQ(h.on_demand, 1);
  // The logged values of the on-demand Gain are its exact values at the log ticks: 2 sin(5 t).
  const superblock::RunResult& r = h.hinted;
  for (std::size_t row = 0; row < r.rows(); ++row) {
    const double t = r.samples[row * 5];
    EXPECT_NEAR(r.samples[row * 5 + 2], 2.0 * std::sin(5.0 * t), 1e-12) << t;
  }
}

// Between discrete hits only the every-step signals are checked: an overflow in a discrete block
// is found at its hit, one in a continuous block at its step -- also when that block writes into
// the storage of a discrete Mux (a concatenation view).
TEST(FiniteCheck, EveryStepAndDiscreteSignalsAreCheckedWhenWritten) {
  using nlohmann::json;
  auto run = [](const json& blocks, const json& conns) {
    const json doc = {{"format", "superblock/1"}, {"name", "overflow_rates"},
                      {"simulation", {{"t_final", 1.0}, {"step", 0.001}}},
                      {"blocks", blocks}, {"connections", conns},
                      {"log", json::array({{{"signal", "out.y"}}})}};
    const superblock::DiagramNode d = superblock::loadDiagram(doc, thesis() / "overflow_rates.json", registry(), {});
    auto m = superblock::compile(d, registry());
    return superblock::simulate(*m);
  };
  const json step = {{"id", "s"}, {"type", "Step"}, {"params", {{"time", 0.0133}, {"before", 0.0}, {"after", 1e308}}}};
  // discrete Gain at 10 ms: Inf at its first hit after the step, t = 0.02
  const superblock::RunResult a = run(
      json::array({step, {{"id", "out"}, {"type", "Gain"}, {"sample_time", 0.01}, {"params", {{"K", 10.0}}}}}),
      json::array({json::array({"s.y", "out.u"})}));
  ASSERT_TRUE(a.error.has_value());
  EXPECT_NE(a.error->message().find("block 'out' (Gain) is Inf at t=0.02 s"), std::string::npos) << a.error->message();
  // continuous Gain feeding a 10 ms Mux that holds its output: Inf at t = 0.014, its first step after the change
  const superblock::RunResult b = run(
      json::array({step, {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", 10.0}}}},
                   {{"id", "c"}, {"type", "Constant"}, {"params", {{"value", 1.0}}}},
                   {{"id", "out"}, {"type", "Mux"}, {"sample_time", 0.01}, {"params", {{"widths", {1, 1}}}}}}),
      json::array({json::array({"s.y", "g.u"}), json::array({"g.y", "out.u1"}), json::array({"c.y", "out.u2"})}));
  ASSERT_TRUE(b.error.has_value());
  EXPECT_NE(b.error->message().find("block 'g' (Gain) is Inf at t=0.014 s"), std::string::npos) << b.error->message();
}

// A non-finite value read through a view is reported at the block that computed it.
TEST(StepHintsViews, NonFiniteIsNamedAtTheProducerNotTheView) {
  using nlohmann::json;
  const json doc = {
      {"format", "superblock/1"}, {"name", "view_overflow"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.001}}},
      {"blocks", {{{"id", "s"}, {"type", "Step"}, {"params", {{"time", 0.25}, {"before", {0.0, 0.0}}, {"after", {1.0, 1e308}}}}},
                  {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", 10.0}}}},
                  {{"id", "split"}, {"type", "Demux"}, {"params", {{"widths", {1, 1}}}}}}},
      {"connections", json::array({json::array({"s.y", "g.u"}), json::array({"g.y", "split.u"})})},
      {"log", json::array({{{"signal", "split.y2"}}})}};
  const superblock::DiagramNode d = superblock::loadDiagram(doc, thesis() / "view_overflow.json", registry(), {});
  auto m = superblock::compile(d, registry());
  ASSERT_TRUE(m->blocks()[m->findBlock("split")].view);
  const superblock::RunResult r = superblock::simulate(*m);
  ASSERT_TRUE(r.error.has_value());
  EXPECT_NE(r.error->message().find("element 1 of output 'y' of block 'g' (Gain) is Inf at t=0.25"), std::string::npos)
      << r.error->message();
}

}  // namespace
