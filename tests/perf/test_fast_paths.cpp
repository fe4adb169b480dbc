// The engine's fast paths give the same results as the straightforward ones. Stage pruning
// (core/src/simulate_internal.hpp: at solver stages only the Continuous blocks that feed a state
// derivative run)
// must leave every logged sample bit for bit unchanged, with each solver, on the flagship and on
// a generated chain mixing continuous and discrete blocks; and it must actually prune.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "superblock/diagram.hpp"
#include "superblock/engine.hpp"
#include "superblock/model.hpp"
#include "build_registry.hpp"
#include "superblock/registry.hpp"
#include "simulate_internal.hpp"  // core/src: the stage-pruning switch

namespace {

const superblock::Registry& registry() { return testsupport::buildRegistry(); }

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

void expectIdentical(const Both& b) {
  ASSERT_TRUE(b.pruned.complete) << (b.pruned.error ? b.pruned.error->what() : "");
  ASSERT_TRUE(b.full.complete);
  ASSERT_EQ(b.pruned.columns, b.full.columns);
  ASSERT_EQ(b.pruned.samples.size(), b.full.samples.size());
  ASSERT_GT(b.pruned.rows(), 100u);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < b.full.samples.size(); ++i) differ += b.pruned.samples[i] != b.full.samples[i];
  EXPECT_EQ(differ, 0u) << "samples that differ between the pruned and the full stage pass";
}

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

}  // namespace
