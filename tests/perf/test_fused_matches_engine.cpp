// The engine-overhead benchmark compares the engine with a hand-written loop; that is only a fair
// comparison if both compute the same thing. Every logged column of the flagship scenario must
// agree to 1e-12 over the whole 10 s run (adaptation, the Mach change at 6 s, INTLIM), with the
// interpreted plan and in accelerator mode.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "flagship_fused.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/plugin_loader.hpp"
#include "superblock/host/registry.hpp"

namespace {

std::filesystem::path thesisDir() { return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis"; }

superblock::RunResult engineRun(bool accelerated) {
  superblock::Registry reg;
  const std::filesystem::path dir = SUPERBLOCK_PLUGIN_DIR;
  for (const char* p : {"libsuperblock_std.so", "libsuperblock_aero.so", "libsuperblock_adaptive.so"})
    superblock::loadPlugin(reg, dir / p);
  const superblock::DiagramNode d =
      superblock::loadDiagram(thesisDir() / "scenarios" / "adaptive_parameter_change.json", reg, {});
  auto m = superblock::compile(d, reg);
  if (accelerated) superblock::accelerate(*m);
  return superblock::simulate(*m);
}

class FusedFlagship : public ::testing::TestWithParam<bool> {};

TEST_P(FusedFlagship, SameSignalsAsTheEngine) {
  const superblock::RunResult r = engineRun(GetParam());
  ASSERT_TRUE(r.complete) << (r.error ? r.error->what() : "");
  superblock_bench::FlagshipFused fused(thesisDir());
  fused.run();
  ASSERT_EQ(fused.rows(), r.rows());
  ASSERT_EQ(fused.rows(), 1001u);
  const std::size_t wf = fused.columns().size(), we = r.columns.size();
  for (std::size_t cf = 0; cf < wf; ++cf) {
    const std::string& name = fused.columns()[cf];
    const auto it = std::find(r.columns.begin(), r.columns.end(), name);
    ASSERT_NE(it, r.columns.end()) << name;
    const std::size_t ce = static_cast<std::size_t>(it - r.columns.begin());
    double worst = 0.0;
    std::size_t at = 0, first = r.rows();
    for (std::size_t row = 0; row < r.rows(); ++row) {
      const double d = std::abs(fused.samples()[row * wf + cf] - r.samples[row * we + ce]);
      if (!(d <= worst)) worst = d, at = row;
      if (!(d <= 1e-12) && first == r.rows()) first = row;
    }
    EXPECT_LE(worst, 1e-12) << name << " differs by " << worst << " at t = " << r.samples[at * we]
                          << " (first above 1e-12 at row " << first << ")";
  }
  // Not a trivially quiet run: the plant changed, the estimate moved away from H0.
  const std::size_t cond = static_cast<std::size_t>(
      std::find(fused.columns().begin(), fused.columns().end(), "condition") - fused.columns().begin());
  EXPECT_EQ(fused.samples()[(fused.rows() - 1) * wf + cond], 1.0);
}

INSTANTIATE_TEST_SUITE_P(Engine, FusedFlagship, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Accelerated" : "Interpreted"; });

TEST(FusedLoop, RepeatableRuns) {
  superblock_bench::FlagshipFused fused(thesisDir());
  fused.run();
  const std::vector<double> first = fused.samples();
  fused.run();
  EXPECT_EQ(first, fused.samples());
}

}  // namespace
