// Limits: a generated diagram of 10,000 blocks loads, checks, compiles and runs with the right
// result, and superblocks nested 50 deep work. (Timing belongs to the benchmarks, not here.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "superblock/testing.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"

namespace {

using nlohmann::json;
using namespace superblock;

double lastValue(const RunResult& r, const std::string& column) {
  const auto it = std::find(r.columns.begin(), r.columns.end(), column);
  if (it == r.columns.end()) throw std::runtime_error("no column " + column);
  return r.samples[(r.rows() - 1) * r.columns.size() + (it - r.columns.begin())];
}

// c = 1 -> g1 -> g2 -> ... -> g4999 (each K = k), and s_j = s_{j-1} + g_j: s_j = sum_{i<=j} k^i.
TEST(Scale, TenThousandBlocks) {
  constexpr int kGains = 4999;  // + 1 constant + 5000 sums = 10,000 blocks
  const double k = 1.0001;
  json blocks = json::array(), connections = json::array();
  blocks.push_back({{"id", "c"}, {"type", "Constant"}, {"params", {{"value", 1.0}}}});
  blocks.push_back({{"id", "s0"}, {"type", "Constant"}, {"params", {{"value", 0.0}}}});
  for (int i = 1; i <= kGains; ++i) {
    const std::string g = "g" + std::to_string(i), s = "s" + std::to_string(i);
    blocks.push_back({{"id", g}, {"type", "Gain"}, {"params", {{"K", "k"}}}});
    blocks.push_back({{"id", s}, {"type", "Sum"}, {"params", {{"signs", "++"}}}});
    connections.push_back(json::array({(i == 1 ? std::string("c") : "g" + std::to_string(i - 1)) + ".y", g + ".u"}));
    connections.push_back(json::array({"s" + std::to_string(i - 1) + ".y", s + ".u1"}));
    connections.push_back(json::array({g + ".y", s + ".u2"}));
  }
  ASSERT_EQ(blocks.size(), 10000u);
  const json doc = {{"format", "superblock/1"},
                    {"variables", {{"k", k}}},
                    {"simulation", {{"t_final", 0.003}, {"step", 0.001}}},
                    {"blocks", blocks},
                    {"connections", connections},
                    {"log", {"g2500.y", "s" + std::to_string(kGains) + ".y"}}};
  const DiagramNode d = loadDiagram(doc, "generated_10000.json", superblock::testing::registry());
  const auto model = compile(d, superblock::testing::registry());
  const RunResult r = simulate(*model);
  ASSERT_TRUE(r.complete) << (r.error ? r.error->what() : "");
  EXPECT_EQ(r.rows(), 4u);
  EXPECT_NEAR(lastValue(r, "g2500.y"), std::pow(k, 2500), 1e-12 * std::pow(k, 2500));
  const double series = k * (std::pow(k, kGains) - 1.0) / (k - 1.0);
  EXPECT_NEAR(lastValue(r, "s4999.y"), series, 1e-9 * series);
}

// Level d (1..50) is a superblock with variable k = d (passed down as "k + 1"): u -> Gain k -> next
// level -> y; the innermost level integrates instead, so y(t) = 50! * t for u = 1.
json level(int d, int depth) {
  json blocks = {{{"id", "u"}, {"type", "Inport"}},
                 {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", "k"}}}},
                 {{"id", "y"}, {"type", "Outport"}}};
  json connections = json::array({json::array({"u.y", "g.u"})});
  if (d < depth) {
    blocks.push_back({{"id", "next"}, {"type", "SuperBlock"}, {"params", {{"k", "k + 1"}}}, {"diagram", level(d + 1, depth)}});
    connections.push_back(json::array({"g.y", "next.u"}));
    connections.push_back(json::array({"next.y", "y.u"}));
  } else {
    blocks.push_back({{"id", "x"}, {"type", "Integrator"}});
    connections.push_back(json::array({"g.y", "x.u"}));
    connections.push_back(json::array({"x.y", "y.u"}));
  }
  return {{"format", "superblock/1"}, {"variables", {{"k", 1.0}}}, {"blocks", blocks}, {"connections", connections}};
}

TEST(Scale, SuperblocksNestedFiftyDeep) {
  constexpr int kDepth = 50;
  std::string inner = "top";  // a log that descends to the innermost gain: top.next.next....g.y
  for (int d = 2; d <= kDepth; ++d) inner += ".next";
  const json doc = {{"format", "superblock/1"},
                    {"simulation", {{"t_final", 0.5}, {"step", 0.01}}},
                    {"blocks", {{{"id", "one"}, {"type", "Constant"}, {"params", {{"value", 1.0}}}},
                                {{"id", "top"}, {"type", "SuperBlock"}, {"params", {{"k", 1}}}, {"diagram", level(1, kDepth)}}}},
                    {"connections", json::array({json::array({"one.y", "top.u"})})},
                    {"log", {{{"signal", "top.y"}, {"name", "y"}}, {{"signal", inner + ".g.y"}, {"name", "inner"}}}}};
  const DiagramNode d = loadDiagram(doc, "nested_50.json", superblock::testing::registry());
  const auto model = compile(d, superblock::testing::registry());
  std::string deepest;
  for (const auto& b : model->blocks()) if (b.path.size() > deepest.size()) deepest = b.path;
  EXPECT_EQ(std::count(deepest.begin(), deepest.end(), '/'), kDepth) << deepest;
  const RunResult r = simulate(*model);
  ASSERT_TRUE(r.complete) << (r.error ? r.error->what() : "");
  const double factorial = std::tgamma(kDepth + 1.0);  // 50!
  EXPECT_NEAR(lastValue(r, "inner"), factorial, 1e-12 * factorial);
  EXPECT_NEAR(lastValue(r, "y"), factorial * 0.5, 1e-9 * factorial);
}

// Block ids of any length are checked without recursion (libstdc++'s std::regex overflowed the
// stack on a 100 kB id), and a variable name beyond muparser's 100 characters is refused with an
// Error (muparser threw a non-std exception that aborted the CLI). Both found by this work.
TEST(Scale, VeryLongNames) {
  const std::string id(200000, 'g');
  json doc = {{"format", "superblock/1"},
              {"variables", {{"k", 3.0}}},
              {"simulation", {{"t_final", 0.002}, {"step", 0.001}}},
              {"blocks", {{{"id", "c"}, {"type", "Constant"}, {"params", {{"value", 1.0}}}},
                          {{"id", id}, {"type", "Gain"}, {"params", {{"K", "k * 2"}}}}}},
              {"connections", json::array({json::array({"c.y", id + ".u"})})},
              {"log", {{{"signal", id + ".y"}, {"name", "y"}}}}};
  const auto model = compile(loadDiagram(doc, "long.json", superblock::testing::registry()), superblock::testing::registry());
  const RunResult r = simulate(*model);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(lastValue(r, "y"), 6.0);

  auto expectError = [](const json& d, ErrorCode code, const std::string& pointer) {
    try {
      loadDiagram(d, "long.json", superblock::testing::registry());
      ADD_FAILURE() << "accepted: " << pointer.substr(0, 40);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code);
      EXPECT_EQ(e.where().pointer, pointer);
    }
  };
  json bad_id = doc;
  bad_id["blocks"][1]["id"] = id + ".";
  expectError(bad_id, ErrorCode::ParamValue, "/blocks/1/id");
  const std::string var(101, 'k');
  json long_var = doc;
  long_var["variables"] = {{var, 3.0}};
  expectError(long_var, ErrorCode::ParamValue, "/variables/" + var);
  json ok_var = doc;  // 100 characters is muparser's limit, and fine
  ok_var["variables"] = {{std::string(100, 'k'), 3.0}};
  ok_var["blocks"][1]["params"]["K"] = std::string(100, 'k') + " * 2";
  EXPECT_NO_THROW(loadDiagram(ok_var, "long.json", superblock::testing::registry()));
}

}  // namespace
