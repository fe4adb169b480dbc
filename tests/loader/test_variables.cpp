// Variables, expressions, --set overrides and the simulation section.
#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "loader_blocks.hpp"

using namespace superblock;
using namespace loader_test;

namespace {
// A diagram with the given variables and one block written as JSON text.
std::string diagram(const std::string& variables, const std::string& block,
                    const std::string& extra = "") {
  return R"({"format": "superblock/1", "variables": )" + variables + R"(, "blocks": [)" + block +
         "]" + extra + "}";
}
}  // namespace

TEST(LoaderVariables, ExpressionsUseVariablesAndPi) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  const Params& plant = blockById(d, "plant").params;
  const Eigen::VectorXd den = plant.vector("den");
  ASSERT_EQ(den.size(), 3);
  EXPECT_DOUBLE_EQ(den(0), 1.0);
  EXPECT_DOUBLE_EQ(den(1), 2 * 0.7 * 4.0);  // 2*zeta*wn = 5.6
  EXPECT_DOUBLE_EQ(den(2), 16.0);           // wn^2
  EXPECT_DOUBLE_EQ(plant.vector("num")(0), 16.0);  // through the "expr" variable wn2
  EXPECT_DOUBLE_EQ(d.variables.at("wn2").number(0, 0), 16.0);

  DiagramNode p = loadText(diagram(R"({"w": 2})", R"({"id": "g", "type": "Gain",
                                       "params": {"K": "pi/4 + w*e"}})"));
  EXPECT_DOUBLE_EQ(p.blocks[0].params.scalar("K"), std::numbers::pi / 4 + 2 * std::numbers::e);
}

TEST(LoaderVariables, ForwardReferencesAreEvaluatedAfterWhatTheyName) {
  // In-memory JSON sorts keys: "a" comes before "b" although it depends on it.
  DiagramNode d = loadText(diagram(R"({"a": {"expr": "b + 1"}, "b": 2})",
                                   R"({"id": "g", "type": "Gain", "params": {"K": "a"}})"));
  EXPECT_DOUBLE_EQ(d.blocks[0].params.scalar("K"), 3.0);
}

TEST(LoaderVariables, CircularDefinitionIsAnError) {
  Error e = errorOf([] {
    loadText(diagram(R"({"a": {"expr": "b + 1"}, "b": {"expr": "2*a"}})",
                     R"({"id": "g", "type": "Sink"})"));
  }, ErrorCode::Expression);
  EXPECT_NE(e.message().find("circular"), std::string::npos) << e.message();
  errorOf([] { loadText(diagram(R"({"a": {"expr": "a + 1"}})", R"({"id": "g", "type": "Sink"})")); },
              ErrorCode::Expression);
}

TEST(LoaderVariables, UndefinedNameSuggestsAVariable) {
  Error e = errorOf([] {
    loadText(diagram(R"({"wn": 4})", R"({"id": "g", "type": "Gain", "params": {"K": "wm^2"}})"));
  }, ErrorCode::UnknownVariable);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/K");
  EXPECT_EQ(e.where().block_path, "g");
  EXPECT_NE(e.message().find("unknown variable 'wm'"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("did you mean 'wn'?"), std::string::npos) << e.message();
}

TEST(LoaderVariables, ParseErrorGivesMuparserMessageAndPosition) {
  Error e = errorOf([] {
    loadText(diagram(R"({"wn": 4})", R"({"id": "g", "type": "Gain", "params": {"K": "2*(wn"}})"));
  }, ErrorCode::Expression);
  EXPECT_NE(e.message().find("Missing parenthesis"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("position"), std::string::npos) << e.message();
  Error two = errorOf([] {
    loadText(diagram("{}", R"({"id": "g", "type": "Gain", "params": {"K": "1, 2"}})"));
  }, ErrorCode::Expression);
  EXPECT_NE(two.message().find("expected one"), std::string::npos) << two.message();
}

TEST(LoaderVariables, NothingLeaksFromOneExpressionToTheNext) {
  // The loader reuses one muparser per thread. A name bound by one expression -- in a load that
  // failed, or as pi or a variable of another scope -- must not be seen by the next one.
  errorOf([] { loadText(diagram(R"({"q": 3})", R"({"id": "g", "type": "Gain", "params": {"K": "q*(2"}})")); },
              ErrorCode::Expression);
  Error e = errorOf([] { loadText(diagram("{}", R"({"id": "g", "type": "Gain", "params": {"K": "q + 1"}})")); },
                        ErrorCode::UnknownVariable);
  EXPECT_NE(e.message().find("unknown variable 'q'"), std::string::npos) << e.message();
  // pi shadowed by a variable, then the constant again; e likewise.
  EXPECT_DOUBLE_EQ(loadText(diagram(R"({"pi": 3, "e": 2})", R"({"id": "g", "type": "Gain", "params": {"K": "pi*e"}})"))
                       .blocks[0].params.scalar("K"), 6.0);
  EXPECT_DOUBLE_EQ(loadText(diagram("{}", R"({"id": "g", "type": "Gain", "params": {"K": "pi*e"}})"))
                       .blocks[0].params.scalar("K"), std::numbers::pi * std::numbers::e);
  // The same expression over another scope takes that scope's value.
  for (double w : {2.0, 5.0})
    EXPECT_DOUBLE_EQ(loadText(diagram("{\"w\": " + std::to_string(w) + "}",
                                      R"({"id": "g", "type": "Gain", "params": {"K": "w^2"}})"))
                         .blocks[0].params.scalar("K"), w * w);
  // Threads each have their own parser: four threads, each its own value of w, many times.
  std::vector<std::thread> pool;
  std::atomic<int> wrong{0};
  for (int t = 1; t <= 4; ++t)
    pool.emplace_back([t, &wrong] {
      for (int k = 0; k < 50; ++k) {
        const DiagramNode d = loadText(diagram("{\"w\": " + std::to_string(t) + "}",
                                               R"({"id": "g", "type": "Gain", "params": {"K": "w*10 + 1"}})"));
        if (d.blocks[0].params.scalar("K") != 10.0 * t + 1) ++wrong;
      }
    });
  for (auto& th : pool) th.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST(LoaderVariables, VectorVariableInAScalarExpressionIsNamed) {
  Error e = errorOf([] {
    loadText(diagram(R"({"v": [1, 2, 3]})", R"({"id": "g", "type": "Gain", "params": {"K": "2*v"}})"));
  }, ErrorCode::Expression);
  EXPECT_NE(e.message().find("'v', which is a 3-vector"), std::string::npos) << e.message();
}

TEST(LoaderVariables, BareMatrixVariableIsAWholeParameter) {
  DiagramNode d = loadText(diagram(
      R"({"A_mach09": [[0, 1], ["-wn^2", "-2*zeta*wn"]], "wn": 3, "zeta": 0.5, "x_init": [1, "wn"]})",
      R"({"id": "plant", "type": "SS", "params": {"A": "A_mach09", "x0": "x_init"}})"));
  const Eigen::MatrixXd A = d.blocks[0].params.matrix("A");
  ASSERT_EQ(A.rows(), 2);
  ASSERT_EQ(A.cols(), 2);
  EXPECT_DOUBLE_EQ(A(1, 0), -9.0);
  EXPECT_DOUBLE_EQ(A(1, 1), -3.0);
  EXPECT_DOUBLE_EQ(d.blocks[0].params.vector("x0")(1), 3.0);
  // A vector variable written flat is a row when it is a whole Matrix value.
  DiagramNode r = loadText(diagram(R"({"c": [1, 0, 0, 0]})",
                                   R"({"id": "plant", "type": "SS", "params": {"A": "c"}})"));
  EXPECT_EQ(r.blocks[0].params.matrix("A").rows(), 1);
  EXPECT_EQ(r.blocks[0].params.matrix("A").cols(), 4);
}

TEST(LoaderVariables, MatrixVariableWithRaggedRowsNamesTheRow) {
  Error e = errorOf([] {
    loadText(diagram(R"({"M": [[1, 2], [3]]})", R"({"id": "g", "type": "Sink"})"));
  }, ErrorCode::ParamKind);
  EXPECT_EQ(e.where().pointer, "/variables/M/1");
  EXPECT_NE(e.message().find("row 1 has 1 elements but row 0 has 2"), std::string::npos)
      << e.message();
}

TEST(LoaderVariables, NonFiniteResultsAreRejected) {
  Error var = errorOf([] {
    loadText(diagram(R"({"x": {"expr": "1/0"}})", R"({"id": "g", "type": "Sink"})"));
  }, ErrorCode::ParamValue);
  EXPECT_EQ(var.where().pointer, "/variables/x/expr");
  Error param = errorOf([] {
    loadText(diagram("{}", R"j({"id": "g", "type": "Gain", "params": {"K": "sqrt(-1)"}})j"));
  }, ErrorCode::ParamValue);
  EXPECT_EQ(param.where().pointer, "/blocks/0/params/K");
}

TEST(LoaderVariables, VariableObjectKeysAreChecked) {
  Error e = errorOf([] {
    loadText(diagram(R"({"x": {"exp": "1"}})", R"({"id": "g", "type": "Sink"})"));
  }, ErrorCode::UnknownKey);
  EXPECT_EQ(e.where().pointer, "/variables/x/exp");
  EXPECT_NE(e.message().find("did you mean 'expr'?"), std::string::npos) << e.message();
  errorOf([] { loadText(diagram(R"({"x": {"doc": "no value"}})", R"({"id": "g", "type": "Sink"})")); },
              ErrorCode::MissingKey);
  errorOf([] { loadText(diagram(R"({"x": true})", R"({"id": "g", "type": "Sink"})")); },
              ErrorCode::ParamKind);
  errorOf([] { loadText(diagram(R"({"my-var": 1})", R"({"id": "g", "type": "Sink"})")); },
              ErrorCode::ParamValue);
}

TEST(LoaderVariables, StringVariablesAndValueObjects) {
  DiagramNode d = loadText(diagram(R"({"f": {"value": "tables/a.csv", "doc": "input"}, "m": "cubic",
                                      "n": {"value": [1, 2]}})",
                                   R"({"id": "t", "type": "Table", "params": {"file": "f", "method": "m"}})"),
                           {}, "diagrams/top.json");
  EXPECT_TRUE(d.variables.at("f").is_string);
  EXPECT_EQ(d.variables.at("f").base_dir, std::filesystem::path("diagrams"));
  EXPECT_EQ(d.blocks[0].params.string("file"), "diagrams/tables/a.csv");
  EXPECT_EQ(d.blocks[0].params.string("method"), "cubic");
  EXPECT_EQ(d.variables.at("n").number.rows(), 2);
}

TEST(LoaderVariables, SetOverridePropagatesToExprVariables) {
  LoadOptions o;
  o.set["wn"] = "5";
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry(), o);
  EXPECT_DOUBLE_EQ(d.variables.at("wn").number(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(d.variables.at("wn2").number(0, 0), 25.0);
  EXPECT_DOUBLE_EQ(blockById(d, "plant").params.vector("num")(0), 25.0);
  EXPECT_DOUBLE_EQ(blockById(d, "plant").params.vector("den")(1), 2 * 0.7 * 5.0);

  // Not JSON: an expression over the other variables.
  LoadOptions e;
  e.set["zeta"] = "wn/10";
  DiagramNode z = loadDiagram(dataDir() / "second_order.json", testRegistry(), e);
  EXPECT_DOUBLE_EQ(z.variables.at("zeta").number(0, 0), 0.4);
  EXPECT_DOUBLE_EQ(blockById(z, "plant").params.vector("den")(1), 2 * 0.4 * 4.0);

  // JSON array: a vector.
  LoadOptions a;
  a.set["b"] = "[1, 2, 3]";
  DiagramNode v = loadText(diagram(R"({"b": [0]})", R"({"id": "tf", "type": "TF",
                                   "params": {"num": [1], "den": "b"}})"), a);
  EXPECT_EQ(v.blocks[0].params.vector("den").size(), 3);
  EXPECT_DOUBLE_EQ(v.blocks[0].params.vector("den")(2), 3.0);
}

TEST(LoaderVariables, SetUnknownVariableIsAnError) {
  LoadOptions o;
  o.set["zetta"] = "1";
  Error e = errorOf([&] { loadDiagram(dataDir() / "second_order.json", testRegistry(), o); },
                        ErrorCode::UnknownVariable);
  EXPECT_EQ(e.where().file, (dataDir() / "second_order.json").string());
  EXPECT_EQ(e.where().pointer, "/variables");
  EXPECT_NE(e.message().find("did you mean 'zeta'?"), std::string::npos) << e.message();
}

TEST(LoaderVariables, SetStringVariableIsRawTextRelativeToTheCurrentDirectory) {
  LoadOptions o;
  o.set["command_file"] = "other/cmd.csv";
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry(), o);
  EXPECT_EQ(d.variables.at("command_file").text, "other/cmd.csv");
  EXPECT_EQ(blockById(d, "table").params.string("file"), "other/cmd.csv");
  // Without --set it is relative to the diagram's directory.
  DiagramNode plain = loadDiagram(dataDir() / "second_order.json", testRegistry());
  EXPECT_EQ(blockById(plain, "table").params.string("file"),
            (dataDir() / "data/cmd.csv").lexically_normal().string());
}

TEST(LoaderVariables, SetBadExpressionNamesTheSetting) {
  LoadOptions o;
  o.set["wn"] = "2*(";
  Error e = errorOf([&] { loadDiagram(dataDir() / "second_order.json", testRegistry(), o); },
                        ErrorCode::Expression);
  EXPECT_EQ(e.where().pointer, "/variables/wn");
}

TEST(LoaderSimulation, ValuesDefaultsAndOverrides) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  ASSERT_TRUE(d.simulation);
  EXPECT_DOUBLE_EQ(d.simulation->t_final, 5.0);
  EXPECT_EQ(d.simulation->solver, "rk4");
  EXPECT_DOUBLE_EQ(d.simulation->step, 0.001);
  EXPECT_EQ(d.simulation->seed, 7u);
  EXPECT_DOUBLE_EQ(d.simulation->log_interval, 0.01);
  EXPECT_EQ(d.simulation->where.pointer, "/simulation");

  LoadOptions o;
  o.t_final = 2.5;
  o.seed = 42;
  DiagramNode over = loadDiagram(dataDir() / "second_order.json", testRegistry(), o);
  EXPECT_DOUBLE_EQ(over.simulation->t_final, 2.5);
  EXPECT_EQ(over.simulation->seed, 42u);

  DiagramNode none = loadText(R"({"format": "superblock/1", "blocks": [{"id": "g", "type": "Sink"}]})");
  ASSERT_TRUE(none.simulation);
  EXPECT_DOUBLE_EQ(none.simulation->t_final, SimulationSpec{}.t_final);
  EXPECT_EQ(none.simulation->solver, "rk4");

  DiagramNode expr = loadText(diagram(R"({"T": 0.02})", R"({"id": "g", "type": "Sink"})",
                                      R"(, "simulation": {"step": "T/4", "t_final": "100*T",
                                          "log_interval": "T", "solver": "dopri5"})"));
  EXPECT_DOUBLE_EQ(expr.simulation->step, 0.005);
  EXPECT_DOUBLE_EQ(expr.simulation->t_final, 2.0);
  EXPECT_EQ(expr.simulation->solver, "dopri5");
}

TEST(LoaderSimulation, BadValuesAreLocated) {
  const auto sim = [](const std::string& s) {
    return [s] { loadText(diagram("{}", R"({"id": "g", "type": "Sink"})", R"(, "simulation": )" + s)); };
  };
  Error solver = errorOf(sim(R"({"solver": "rk5"})"), ErrorCode::ParamValue);
  EXPECT_EQ(solver.where().pointer, "/simulation/solver");
  EXPECT_NE(solver.message().find("did you mean 'rk4'?"), std::string::npos);
  Error key = errorOf(sim(R"({"t_fnal": 1})"), ErrorCode::UnknownKey);
  EXPECT_NE(key.message().find("did you mean 't_final'?"), std::string::npos);
  errorOf(sim(R"({"t_final": 0})"), ErrorCode::ParamValue);
  errorOf(sim(R"({"step": -0.1})"), ErrorCode::SampleTime);
  errorOf(sim(R"({"seed": -1})"), ErrorCode::ParamValue);
  errorOf(sim(R"({"seed": 1.5})"), ErrorCode::ParamValue);
  errorOf(sim(R"({"atol": 0})"), ErrorCode::ParamValue);
  Error li = errorOf(sim(R"({"step": 0.01, "log_interval": 0.015})"), ErrorCode::SampleTime);
  EXPECT_EQ(li.where().pointer, "/simulation/log_interval");
  EXPECT_NO_THROW(loadText(diagram("{}", R"({"id": "g", "type": "Sink"})",
                                   R"(, "simulation": {"step": 0.001, "log_interval": 0.003})")));
  LoadOptions bad;
  bad.t_final = -1.0;
  errorOf([&] { loadText(diagram("{}", R"({"id": "g", "type": "Sink"})"), bad); },
              ErrorCode::Usage);
}
