// Case expansion and seeds, as docs/sweeps.md documents them, recomputed independently here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "superblock/host/random.hpp"
#include "superblock/host/sweep.hpp"

namespace sw = superblock::sweep;

namespace {

// SplitMix64 written as the reference generator: state += gamma, then the output mix.
struct Reference {
  std::uint64_t state;
  std::uint64_t next() {
    state += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double u() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }
};

std::filesystem::path writeSweep(const std::string& name, const std::string& body) {
  const auto dir = std::filesystem::path(SUPERBLOCK_BINARY_DIR) / "test-scratch" / "sweep_cases";
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << body;
  return file;
}

std::string diagram() { return (std::filesystem::path(SWEEP_DATA) / "noisy_lag.json").string(); }

}  // namespace

TEST(SweepSeeds, FirstOutputsOfSplitMix64SeededWithZeroAreTheReferenceValues) {
  // The published SplitMix64 sequence for seed 0.
  EXPECT_EQ(sw::caseSeed(0, 0), 0xe220a8397b1dcdafull);
  EXPECT_EQ(sw::caseSeed(0, 1), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(sw::caseSeed(0, 2), 0x06c45d188009454full);
}

TEST(SweepSeeds, CaseSeedIsTheKPlusFirstOutputOfTheGeneratorSeededWithTheBaseSeed) {
  for (std::uint64_t base : {1ull, 42ull, 1987ull, 0xffffffffffffffffull}) {
    Reference g{base};
    for (std::size_t k = 0; k < 200; ++k) ASSERT_EQ(sw::caseSeed(base, k), g.next()) << base << " " << k;
  }
}

TEST(SweepCases, GridIsAnOdometerInWrittenOrderWithMonteCarloRunsFastest) {
  const auto file = writeSweep("odometer.json", R"({"format": "superblock-sweep/1", "diagram": ")" +
                                                    diagram() + R"(",
    "grid": {"sd": [1, 2], "a": [10, 20, 30]}, "monte_carlo": {"runs": 2, "base_seed": 7}})");
  const sw::SweepSpec spec = sw::loadSweep(file);
  ASSERT_EQ(sw::caseCount(spec), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    const sw::Case c = sw::caseAt(spec, k);
    ASSERT_EQ(c.variables.size(), 2u);
    EXPECT_EQ(c.variables[0].first, "sd");
    EXPECT_EQ(c.variables[1].first, "a");
    EXPECT_EQ(c.variables[0].second.get<double>(), 1.0 + static_cast<double>(k / 6)) << k;
    EXPECT_EQ(c.variables[1].second.get<double>(), 10.0 * static_cast<double>(1 + k / 2 % 3)) << k;
    ASSERT_TRUE(c.seed.has_value());
    EXPECT_EQ(*c.seed, sw::caseSeed(7, k));
  }
}

TEST(SweepCases, WithoutMonteCarloEveryCaseKeepsTheDiagramSeed) {
  const sw::SweepSpec spec = sw::loadSweep(std::filesystem::path(SWEEP_DATA) / "grid_only.json");
  EXPECT_EQ(sw::caseCount(spec), 3u);
  EXPECT_FALSE(sw::caseAt(spec, 2).seed.has_value());
  EXPECT_EQ(sw::caseAt(spec, 2).variables.at(0).second.get<double>(), -3.0);
}

TEST(SweepCases, UniformAndNormalDrawsFollowTheDocumentedStream) {
  const auto file = writeSweep("draws.json", R"({"format": "superblock-sweep/1", "diagram": ")" +
                                                 diagram() + R"(",
    "monte_carlo": {"runs": 500, "base_seed": 3,
                    "variables": {"a": {"normal": [-2, 0.5]}, "sd": {"uniform": [0.1, 0.4]}}}})");
  const sw::SweepSpec spec = sw::loadSweep(file);
  double sum_a = 0.0, min_sd = 1.0, max_sd = 0.0;
  for (std::size_t k = 0; k < 500; ++k) {
    const sw::Case c = sw::caseAt(spec, k);
    Reference g{sw::caseSeed(3, k) ^ superblock::fnv1a64("monte_carlo")};
    const double u1 = g.u(), u2 = g.u(), u3 = g.u();
    const double a = -2.0 + 0.5 * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
    const double sd = 0.1 + (0.4 - 0.1) * u3;
    ASSERT_EQ(c.variables.at(0).first, "a");
    ASSERT_EQ(c.variables.at(0).second.get<double>(), a) << k;
    ASSERT_EQ(c.variables.at(1).second.get<double>(), sd) << k;
    sum_a += a;
    min_sd = std::min(min_sd, sd);
    max_sd = std::max(max_sd, sd);
  }
  // 500 normal draws: the mean is within 4 standard errors (0.5 / sqrt(500)) of -2.
  EXPECT_NEAR(sum_a / 500.0, -2.0, 4.0 * 0.5 / std::sqrt(500.0));
  EXPECT_GE(min_sd, 0.1);
  EXPECT_LE(max_sd, 0.4);
  EXPECT_LT(min_sd, 0.11);
  EXPECT_GT(max_sd, 0.39);
}

TEST(SweepCases, CaseFoldersArePaddedToTheLargestIndex) {
  EXPECT_EQ(sw::caseFolder(7, 600), "007");
  EXPECT_EQ(sw::caseFolder(599, 600), "599");
  EXPECT_EQ(sw::caseFolder(0, 1), "0");
  EXPECT_EQ(sw::caseFolder(3, 11), "03");
}
