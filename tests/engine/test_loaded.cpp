// The loader's output feeds the compiler: a diagram written as JSON (with an inline superblock)
// loads, compiles, runs, and reports errors at the pointers of the file.
#include <gtest/gtest.h>

#include <cmath>

#include "test_blocks.hpp"

using namespace sbtest;

namespace {

// x' = u, u = -a (x - r): x(t) = r (1 - e^{-a t}) from x(0) = 0.
nlohmann::json servo() {
  return nlohmann::json::parse(R"({
    "format": "superblock/1",
    "name": "servo",
    "simulation": {"t_final": 1, "step": 0.001, "solver": "rk4"},
    "blocks": [
      {"id": "ref", "type": "Constant", "params": {"value": 2}},
      {"id": "ctrl", "type": "SuperBlock", "diagram": {
        "format": "superblock/1",
        "blocks": [
          {"id": "r", "type": "Inport"},
          {"id": "y", "type": "Inport"},
          {"id": "neg", "type": "Gain", "params": {"K": -1}},
          {"id": "e", "type": "Sum"},
          {"id": "k", "type": "Gain", "params": {"K": 3}},
          {"id": "u", "type": "Outport"}
        ],
        "connections": [["y.y", "neg.u"], ["r.y", "e.u1"], ["neg.y", "e.u2"], ["e.y", "k.u"],
                        ["k.y", "u.u"]],
        "log": [{"signal": "e.y", "name": "err"}]
      }},
      {"id": "plant", "type": "Integrator"}
    ],
    "connections": [["ref.y", "ctrl.r"], ["plant.y", "ctrl.y"], ["ctrl.u", "plant.u"]],
    "log": ["plant.y", {"signal": "ctrl.u", "name": "u"}, {"signal": "ctrl.k.y", "name": "ku"}]
  })");
}

TEST(Loaded, ServoRunsAndMatchesTheAnalyticSolution) {
  DiagramNode d = loadDiagram(servo(), "servo.json", testRegistry());
  auto m = compile(d, testRegistry());
  RunResult r = simulate(*m);
  ASSERT_TRUE(r.complete) << (r.error ? r.error->what() : "");
  EXPECT_EQ(r.columns, (std::vector<std::string>{"time", "plant.y", "u", "ku", "ctrl/err"}));
  const auto t = column(r, "time");
  const auto x = column(r, "plant.y");
  const auto e = column(r, "ctrl/err");
  for (std::size_t i = 0; i < t.size(); i += 100) {
    EXPECT_NEAR(x[i], 2.0 * (1.0 - std::exp(-3.0 * t[i])), 1e-11) << t[i];
    EXPECT_NEAR(e[i], 2.0 - x[i], 1e-12);
  }
  EXPECT_EQ(column(r, "u"), column(r, "ku"));
}

TEST(Loaded, ErrorsPointIntoTheFile) {
  nlohmann::json j = servo();
  j["blocks"][1]["diagram"]["connections"][3] = {"e.y", "k.uu"};
  DiagramNode d = loadDiagram(j, "servo.json", testRegistry());
  try {
    compile(d, testRegistry());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::UnknownPort);
    EXPECT_EQ(e.where().file, "servo.json");
    EXPECT_EQ(e.where().pointer, "/blocks/1/diagram/connections/3");
    EXPECT_EQ(e.where().block_path, "ctrl/k");
  }
}

}  // namespace
