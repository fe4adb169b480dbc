// The FMU block on the project's own test FMU (tests/fmi/fmus: Lag, FMI 2 and FMI 3, model exchange
// and co-simulation), against the analytic solution of its model: x' = (u - x)/tau, y = x,
// w = k u, `count` the upward crossings of x through `level` (x := 0 at each with reset = true),
// `late` = t >= t_event (a time event). Runs on a clean clone.
#include <cmath>
#include <initializer_list>
#include <utility>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "superblock/host/analysis/linearize.hpp"
#include "superblock/sdk/process_bound.hpp"
#include "superblock/testing.hpp"

namespace {

namespace sbt = superblock::testing;
using nlohmann::json;
using superblock::Error;
using superblock::ErrorCode;

// A "connections" array (a braced list of pairs would read as a JSON object).
json links(std::initializer_list<std::pair<const char*, const char*>> pairs) {
  json a = json::array();
  for (const auto& [from, to] : pairs) a.push_back(json::array({from, to}));
  return a;
}

std::string lag(int fmi, const char* model = "Lag") {
  return (std::filesystem::path(SUPERBLOCK_TEST_FMU_DIR) / ("fmi" + std::to_string(fmi)) / (std::string(model) + ".fmu")).string();
}

// u (a Constant) -> FMU m; its outputs logged by name.
json lagDiagram(int fmi, const std::string& iface, const json& simulation, const json& parameters = json::object(),
                double u = 1.0, const char* model = "Lag") {
  return {{"format", "superblock/1"},
          {"simulation", simulation},
          {"blocks",
           {{{"id", "u"}, {"type", "Constant"}, {"params", {{"value", u}}}},
            {{"id", "m"}, {"type", "FMU"}, {"params", {{"path", lag(fmi, model)}, {"interface", iface}, {"parameters", parameters}}}}}},
          {"connections", links({{"u.y", "m.u"}})},
          {"log", {{{"signal", "m.y"}, {"name", "y"}}, {{"signal", "m.w"}, {"name", "w"}},
                   {{"signal", "m.count"}, {"name", "count"}}, {{"signal", "m.late"}, {"name", "late"}}}}};
}

class FmuBlock : public ::testing::TestWithParam<int> {};

// Co-simulation: the FMU integrates exactly, so at each communication point y = 1 - exp(-t/tau);
// w = k u with feedthrough; the crossing of level 0.5 at tau ln 2 shows in `count` from the first
// communication point after it; `late` from t_event on.
TEST_P(FmuBlock, CoSimulationGivesTheAnalyticSolution) {
  const double tau = 0.5, k = 3.0;
  const sbt::Result r = sbt::run(lagDiagram(GetParam(), "cs", {{"t_final", 2.0}, {"step", 0.05}},
                                            {{"tau", tau}, {"k", k}}));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  const double t_cross = tau * std::log(2.0);
  // The default communication step is the FMU's DefaultExperiment stepSize, 0.1: 20 doSteps, the
  // outputs held over the base steps between.
  for (int n = 0; n <= 20; ++n) {
    const double t = n * 0.1;
    EXPECT_NEAR(r.at("y", t), 1.0 - std::exp(-t / tau), 1e-12) << t;
    EXPECT_EQ(r.at("w", t), k) << t;
    EXPECT_EQ(r.at("count", t), t > t_cross ? 1.0 : 0.0) << t;
    EXPECT_EQ(r.at("late", t), t >= 1.5 - 1e-12 ? 1.0 : 0.0) << t;
    if (n < 20) EXPECT_EQ(r.at("y", t + 0.05), r.at("y", t)) << t;
  }
  EXPECT_EQ(r.metrics("m").at("steps").get<long>(), 20);
  EXPECT_EQ(r.metrics("m").at("fmu").at("interface").get<std::string>(), "cs");
}

// `step` sets the communication step (a multiple of the base step): outputs held between.
TEST_P(FmuBlock, CoSimulationStepIsTheBlocksRate) {
  const sbt::Result r = sbt::run(lagDiagram(GetParam(), "cs", {{"t_final", 1.0}, {"step", 0.05}}));
  ASSERT_TRUE(r.complete());
  json d = lagDiagram(GetParam(), "cs", {{"t_final", 1.0}, {"step", 0.05}});
  d["blocks"][1]["params"]["step"] = 0.2;
  const sbt::Result held = sbt::run(d);
  ASSERT_TRUE(held.complete());
  EXPECT_EQ(held.metrics("m").at("steps").get<long>(), 5);
  EXPECT_NEAR(held.at("y", 0.2), 1.0 - std::exp(-0.2), 1e-12);
  EXPECT_EQ(held.at("y", 0.35), held.at("y", 0.2));  // held until the next communication point
  EXPECT_NEAR(held.at("y", 0.4), 1.0 - std::exp(-0.4), 1e-12);
  // Not on the grid of the base step: located at `step`.
  d["blocks"][1]["params"]["step"] = 0.07;
  const Error e = sbt::errorOf([&] { sbt::run(d); }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().pointer, "/blocks/1/params/step");
  EXPECT_EQ(e.where().block_path, "m");
  EXPECT_NE(e.message().find("not a multiple of the base step 0.05"), std::string::npos) << e.message();
  // The FMU's DefaultExperiment stepSize (0.1) off the grid of a base step of 0.03: said so.
  json off = lagDiagram(GetParam(), "cs", {{"t_final", 0.3}, {"step", 0.03}});
  const Error de = sbt::errorOf([&] { sbt::run(off); }, ErrorCode::SampleTime);
  EXPECT_NE(de.message().find("DefaultExperiment stepSize"), std::string::npos) << de.message();
}

// Model exchange with dopri5: the state follows 1 - exp(-t/tau); the crossing of `level` is a
// located zero crossing of the FMU's event indicator at tau ln 2, the time event a major step at
// exactly t_event.
TEST_P(FmuBlock, ModelExchangeLocatesStateAndTimeEvents) {
  const double tau = 0.5;
  const sbt::Result r = sbt::run(lagDiagram(GetParam(), "me",
                                            {{"t_final", 2.0}, {"step", 0.05}, {"solver", "dopri5"}, {"rtol", 1e-10}, {"atol", 1e-12}},
                                            {{"tau", tau}}));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  for (double t : {0.1, 0.5, 1.0, 2.0}) EXPECT_NEAR(r.at("y", t), 1.0 - std::exp(-t / tau), 1e-8) << t;
  const double t_cross = tau * std::log(2.0);
  bool crossing = false, time_event = false;
  for (const auto& ev : r.raw().events) {
    if (ev.kind == superblock::EventKind::ZeroCrossing && std::abs(ev.t - t_cross) < 1e-9) crossing = true;
    if (ev.kind == superblock::EventKind::TimeEvent && ev.t == 1.5) time_event = true;
  }
  EXPECT_TRUE(crossing) << "no zero crossing at tau ln 2 = " << t_cross;
  EXPECT_TRUE(time_event) << "no time event at t_event = 1.5";
  EXPECT_EQ(r.at("count", 0.3), 0.0);
  EXPECT_EQ(r.at("count", 0.35), 1.0);
  EXPECT_EQ(r.at("late", 1.45), 0.0);
  EXPECT_EQ(r.at("late", 1.5), 1.0);
  EXPECT_EQ(r.metrics("m").at("fmu_events").get<long>(), 2);
}

// reset = true: x := 0 at each upward crossing of level, a state reset the solver restarts from:
// a sawtooth with period tau ln(1 / (1 - level)) for u = 1.
TEST_P(FmuBlock, ModelExchangeStateResetsRestartTheSolver) {
  const double tau = 0.5, period = tau * std::log(2.0);
  const sbt::Result r = sbt::run(lagDiagram(GetParam(), "me",
                                            {{"t_final", 1.0}, {"step", 0.01}, {"solver", "dopri5"}, {"rtol", 1e-10}, {"atol", 1e-12}},
                                            {{"tau", tau}, {"reset", true}}));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  EXPECT_EQ(r.at("count", 1.0), std::floor(1.0 / period));
  const double t = 0.9, since = t - period * std::floor(t / period);
  EXPECT_NEAR(r.at("y", t), 1.0 - std::exp(-since / tau), 1e-7);
  long resets = 0;
  for (const auto& ev : r.raw().events) resets += ev.kind == superblock::EventKind::Reset;  // m is the only block with events
  EXPECT_EQ(resets, 2);
}

// Feedthrough from ModelStructure: y depends on no input, w on u. The engine orders a block as a
// whole, so a loop into u is algebraic whichever output closes it (w here).
TEST_P(FmuBlock, FeedthroughFollowsTheModelStructure) {
  for (const char* iface : {"me", "cs"}) {
    SCOPED_TRACE(iface);
    const sbt::Bench bench("FMU", {{"path", lag(GetParam())}, {"interface", iface}});
    ASSERT_EQ(bench.outputs().size(), 4u);
    EXPECT_EQ(bench.outputs()[0].name, "y");
    EXPECT_EQ(bench.outputs()[1].name, "w");
    EXPECT_FALSE(bench.instance().feedthrough(0, 0));  // u -> y
    EXPECT_TRUE(bench.instance().feedthrough(0, 1));   // u -> w
    EXPECT_FALSE(bench.instance().feedthrough(0, 2));  // u -> count
    json d = {{"format", "superblock/1"},
              {"simulation", {{"t_final", 0.5}, {"step", 0.05}}},
              {"blocks", {{{"id", "m"}, {"type", "FMU"}, {"params", {{"path", lag(GetParam())}, {"interface", iface}}}},
                          {{"id", "fb"}, {"type", "Gain"}, {"params", {{"K", -1.0}}}}}},
              {"connections", links({{"m.w", "fb.u"}, {"fb.y", "m.u"}})}};
    sbt::errorOf([&] { sbt::run(d); }, ErrorCode::AlgebraicLoop);
  }
}

// `parameters` is checked against the model description: located at the entry's pointer.
TEST_P(FmuBlock, ParameterErrorsAreLocated) {
  const json sim = {{"t_final", 0.1}, {"step", 0.05}};
  auto fails = [&](const json& parameters, const std::string& key, const std::string& words) {
    SCOPED_TRACE(parameters.dump());
    const Error e = sbt::errorOf([&] { sbt::run(lagDiagram(GetParam(), "cs", sim, parameters)); }, ErrorCode::ParamValue);
    EXPECT_EQ(e.where().pointer, "/blocks/1/params/parameters/" + key);
    EXPECT_EQ(e.where().block_path, "m");
    EXPECT_NE(e.message().find(words), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("Lag.fmu"), std::string::npos) << e.message();
  };
  fails({{"taux", 1.0}}, "taux", "has no variable 'taux'; did you mean 'tau'?");
  fails({{"y", 1.0}}, "y", "causality output");
  fails({{"reset", 0.5}}, "reset", "expects an integer (0 or 1) or a boolean");
  fails({{"tau", {1.0, 2.0}}}, "tau", "expects one number, got 2");
  fails({{"k", {{"text", "two"}}}}, "k", "expects a number, not a string");
  // A value the FMU itself refuses (tau <= 0): its message and a located error.
  sbt::Diagram refused = sbt::Diagram::fromJson(lagDiagram(GetParam(), "cs", sim, {{"tau", -1.0}}));
  const Error e = sbt::errorOf([&] { refused.model().initialize(); }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().pointer, "/blocks/1/params/parameters/tau");
  EXPECT_NE(e.message().find("returned error"), std::string::npos) << e.message();
}

TEST_P(FmuBlock, InterfaceAndStepChecks) {
  const json sim = {{"t_final", 0.1}, {"step", 0.05}};
  // "auto": co-simulation when the FMU has it (Lag has both).
  const sbt::Result r = sbt::run(lagDiagram(GetParam(), "auto", sim));
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(r.metrics("m").at("fmu").at("interface").get<std::string>(), "cs");
  EXPECT_EQ(r.metrics("m").at("fmu").at("fmi_version").get<std::string>(), GetParam() == 2 ? "2.0" : "3.0");
  json d = lagDiagram(GetParam(), "me", sim);
  d["blocks"][1]["params"]["step"] = 0.1;
  const Error e = sbt::errorOf([&] { sbt::run(d); }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().pointer, "/blocks/1/params/step");
  d["blocks"][1]["params"].erase("step");
  d["blocks"][1]["params"]["path"] = lag(GetParam()) + ".missing";
  const Error missing = sbt::errorOf([&] { sbt::run(d); }, ErrorCode::Fmu);
  EXPECT_EQ(missing.where().pointer, "/blocks/1/params/path");
  EXPECT_NE(std::string(missing.what()).find(".missing"), std::string::npos) << missing.what();
}

// canBeInstantiatedOnlyOncePerProcess: a second live instance is a located error; the block says
// so to hosts (OncePerProcess); once the first model is gone, another may instantiate it.
TEST_P(FmuBlock, OncePerProcessIsEnforced) {
  const json sim = {{"t_final", 0.1}, {"step", 0.05}};
  json d = lagDiagram(GetParam(), "cs", sim, json::object(), 1.0, "LagOnce");
  {
    sbt::Diagram one = sbt::Diagram::fromJson(d);
    const auto* once = dynamic_cast<const superblock::OncePerProcess*>(one.model().blocks()[one.model().findBlock("m")].block.get());
    ASSERT_NE(once, nullptr);
    EXPECT_TRUE(once->oncePerProcess());
    EXPECT_TRUE(one.run().complete());
    const Error e = sbt::errorOf([&] { sbt::Diagram::fromJson(d); }, ErrorCode::Fmu);
    EXPECT_NE(e.message().find("only once per process"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("block 'm'"), std::string::npos) << e.message();
  }
  EXPECT_TRUE(sbt::run(d).complete());
  sbt::Diagram other = sbt::Diagram::fromJson(lagDiagram(GetParam(), "cs", sim));
  const auto* plain = dynamic_cast<const superblock::OncePerProcess*>(other.model().blocks()[1].block.get());
  ASSERT_NE(plain, nullptr);
  EXPECT_FALSE(plain->oncePerProcess());
}

// The FMU's log messages (debug logging on) reach run.json's metrics.
TEST_P(FmuBlock, LogMessagesGoToTheMetrics) {
  json d = lagDiagram(GetParam(), "cs", {{"t_final", 1.0}, {"step", 0.05}});
  d["blocks"][1]["params"]["logging"] = true;
  const sbt::Result r = sbt::run(d);
  ASSERT_TRUE(r.complete());
  const json& m = r.metrics("m");
  ASSERT_GE(m.at("log_messages").get<long>(), 1);
  EXPECT_EQ(m.at("log").size(), std::min<std::size_t>(50, m.at("log_messages").get<std::size_t>()));
  EXPECT_EQ(m.at("log")[0].at("category").get<std::string>(), "logEvents");
}

// linearize: a model-exchange FMU is a continuous block (A = -1/tau, B = 1/tau, C = [1; 0],
// D = [0; k] from u to (y, w)); a co-simulation FMU is held frozen and listed.
TEST_P(FmuBlock, Linearize) {
  const double tau = 0.5, k = 3.0;
  auto diagram = [&](const char* iface) {
    return json{{"format", "superblock/1"},
                {"simulation", {{"t_final", 1.0}, {"step", 0.05}}},
                {"blocks", {{{"id", "u"}, {"type", "Inport"}},
                            {{"id", "m"}, {"type", "FMU"}, {"params", {{"path", lag(GetParam())}, {"interface", iface}, {"parameters", {{"tau", tau}, {"k", k}}}}}},
                            {{"id", "y"}, {"type", "Outport"}},
                            {{"id", "w"}, {"type", "Outport"}}}},
                {"connections", links({{"u.y", "m.u"}, {"m.y", "y.u"}, {"m.w", "w.u"}})}};
  };
  sbt::Diagram me = sbt::Diagram::fromJson(diagram("me"));
  const superblock::analysis::LinearModel lm = superblock::analysis::linearize(me.node(), me.model(), {});
  ASSERT_EQ(lm.A.rows(), 1);
  EXPECT_NEAR(lm.A(0, 0), -1.0 / tau, 1e-6);
  EXPECT_NEAR(lm.B(0, 0), 1.0 / tau, 1e-6);
  EXPECT_NEAR(lm.C(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(lm.C(1, 0), 0.0, 1e-6);
  EXPECT_NEAR(lm.D(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(lm.D(1, 0), k, 1e-6);
  EXPECT_TRUE(lm.frozen.empty());
  sbt::Diagram cs = sbt::Diagram::fromJson(diagram("cs"));
  const superblock::analysis::LinearModel lc = superblock::analysis::linearize(cs.node(), cs.model(), {});
  EXPECT_EQ(lc.frozen, std::vector<std::string>{"m"});
}

// The step loop allocates nothing: outputs, crossings and derivatives of a model-exchange FMU
// through major steps and solver stages, and co-simulation steps.
TEST_P(FmuBlock, StepLoopAllocatesNothing) {
  for (const char* iface : {"me", "cs"}) {
    SCOPED_TRACE(iface);
    sbt::Diagram d = sbt::Diagram::fromJson(lagDiagram(GetParam(), iface, {{"t_final", 2.0}, {"step", 0.05}}));
    superblock::Model& m = d.model();
    m.initialize();
    const double h = m.baseStep();
    std::size_t allocations = 0;
    {
      testsupport::CountAllocations count;
      for (std::int64_t n = 0; n < 30; ++n) {
        const double t = n * h;
        m.outputs({t, true, n});
        m.updates({t, true, n});
        if (m.continuousStates().empty()) continue;
        m.outputs({t + 0.5 * h, false, n});
        m.derivatives({t + 0.5 * h, false, n});
        auto& x = m.continuousStates();
        const auto& dx = m.stateDerivatives();
        for (std::size_t i = 0; i < x.size(); ++i) x[i] += h * dx[i];
      }
      allocations = count.count();
    }
    EXPECT_EQ(allocations, 0u);
  }
}

// A second run of the same compiled model (the FMU reset, parameters set again) is the same bit for
// bit, by model exchange (events included) and co-simulation.
TEST_P(FmuBlock, ASecondRunIsTheSame) {
  for (const char* iface : {"me", "cs"}) {
    SCOPED_TRACE(iface);
    sbt::Diagram d = sbt::Diagram::fromJson(lagDiagram(GetParam(), iface,
                                                       {{"t_final", 2.0}, {"step", 0.05}, {"solver", "dopri5"}},
                                                       {{"tau", 0.3}, {"reset", true}}));
    const sbt::Result first = d.run();
    const sbt::Result second = d.run();
    ASSERT_TRUE(first.complete());
    EXPECT_GT(first.at("count", 2.0), 2.0);
    EXPECT_EQ(sbt::difference(first, second), "");
  }
}

// An FMI 3 array variable is a vector port: LagArray's input v[3] and output kv = k v (feedthrough),
// both ways; a signal of another width is a width error naming the port.
TEST(FmuBlockArrays, ArrayVariablesAreVectorPorts) {
  for (const char* iface : {"cs", "me"}) {
    SCOPED_TRACE(iface);
    json d = {{"format", "superblock/1"},
              {"simulation", {{"t_final", 0.3}, {"step", 0.1}}},
              {"blocks", {{{"id", "u"}, {"type", "Constant"}, {"params", {{"value", 1.0}}}},
                          {{"id", "v"}, {"type", "Constant"}, {"params", {{"value", {0.5, -1.0, 4.0}}}}},
                          {{"id", "m"}, {"type", "FMU"}, {"params", {{"path", lag(3, "LagArray")}, {"interface", iface}, {"parameters", {{"k", 2.5}}}}}}}},
              {"connections", links({{"u.y", "m.u"}, {"v.y", "m.v"}})},
              {"log", {{{"signal", "m.kv"}, {"name", "kv"}}}}};
    const sbt::Result r = sbt::run(d);
    ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
    EXPECT_EQ(r.at("kv", 0.2, 0), 1.25);
    EXPECT_EQ(r.at("kv", 0.2, 1), -2.5);
    EXPECT_EQ(r.at("kv", 0.2, 2), 10.0);
    d["blocks"][1]["params"]["value"] = {1.0, 2.0};
    const Error e = sbt::errorOf([&] { sbt::run(d); }, ErrorCode::Width);
    EXPECT_NE(std::string(e.what()).find("v"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi, FmuBlock, ::testing::Values(2, 3), [](const auto& info) {
  return "Fmi" + std::to_string(info.param);
});

}  // namespace
