// The two thesis studies of diagrams/thesis/studies/, in small: the same sweep files with fewer
// grid points and runs, checked against plain runs of the same settings. The full studies run
// through scripts/design_study.sh and scripts/noise_study.sh.
#include <gtest/gtest.h>

#include "superblock/host/sweep.hpp"
#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

const fs::path kStudies = fs::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis" / "studies";

// The study file with its diagram made absolute and `changes` merged in, written to `dir`.
fs::path smaller(const std::string& study, const fs::path& dir, const nlohmann::ordered_json& changes) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(readText(kStudies / study));
  j["diagram"] = (kStudies / j["diagram"].get<std::string>()).lexically_normal().string();
  for (const auto& [k, v] : changes.items()) j[k] = v;
  const fs::path file = dir / study;
  writeText(file, j.dump(2));
  return file;
}

nlohmann::json metricsOfRun(const std::string& diagram, const std::string& sets, const fs::path& out) {
  const Outcome o = sbtest::superblock("run " + diagram + " --quiet --out " + out.string() + " " + sets);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return readJson(out / "run.json")["metrics"];
}

}  // namespace

TEST(Studies, TheFullStudiesAreValidSweepFiles) {
  EXPECT_EQ(superblock::sweep::caseCount(superblock::sweep::loadSweep(kStudies / "design_sweep.json")), 100u);
  const auto mc = superblock::sweep::loadSweep(kStudies / "noise_monte_carlo.json");
  EXPECT_EQ(superblock::sweep::caseCount(mc), 2u * 6u * 50u);
  EXPECT_EQ(mc.grid.at(1).values.front(), 0.0005);
  EXPECT_EQ(mc.grid.at(1).values.back(), 0.01);
}

TEST(Studies, DesignSweepInSmallMatchesPlainRunsOfTheDesignPoints) {
  const fs::path dir = scratchDir("study_design");
  const fs::path file = smaller("design_sweep.json", dir,
                                nlohmann::ordered_json{{"grid", nlohmann::ordered_json{{"sigma1", {0.1, 0.3}}, {"sigma2", {0.7}}, {"rho", {0.8, 1.2}}}}});
  const Outcome o = sweep(file.string(), dir / "out", "--threads 2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const Table t = readTable(dir / "out" / "results.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  const std::string loop = (kStudies / ".." / "closed_loop.json").lexically_normal().string();
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_EQ(t.at(k, "status"), "complete") << t.at(k, "error");
    const nlohmann::json m = metricsOfRun(
        loop,
        "--set adaptive=0 --set change_time=1e9 --set noise_stddev=0 --set sigma1=" + t.at(k, "sigma1") +
            " --set sigma2=" + t.at(k, "sigma2") + " --set rho=" + t.at(k, "rho"),
        dir / ("run" + std::to_string(k)));
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(std::stod(t.at(k, "pindx/pindx/error[" + std::to_string(i) + "]")),
                m["pindx/pindx"]["error"][i].get<double>());
      EXPECT_EQ(t.at(k, "pindx/pindx/met[" + std::to_string(i) + "]"), m["pindx/pindx"]["met"][i].get<bool>() ? "1" : "0");
    }
    EXPECT_EQ(std::stod(t.at(k, "ac/flaperon/monitor/max_abs_rate")),
              m["ac/flaperon/monitor"]["max_abs_rate"].get<double>());
  }
  // Table 4-2's design point (sigma1 0.3, sigma2 0.7, rho 0.8) meets both criteria at Mach 0.9.
  EXPECT_EQ(t.at(2, "sigma1"), "0.3");
  EXPECT_EQ(t.at(2, "rho"), "0.8");
  EXPECT_EQ(t.at(2, "pindx/pindx/met[0]"), "1");
  EXPECT_EQ(t.at(2, "pindx/pindx/met[1]"), "1");
}

TEST(Studies, NoiseMonteCarloInSmallDrawsItsNoiseFromTheCaseSeed) {
  const fs::path dir = scratchDir("study_noise");
  const fs::path file = smaller("noise_monte_carlo.json", dir,
                                nlohmann::ordered_json{{"grid", nlohmann::ordered_json{{"scale_factor", {1, 100}}, {"noise_stddev", {0.00181}}}},
                                                       {"monte_carlo", {{"runs", 2}, {"base_seed", 1987}}}});
  const Outcome o = sweep(file.string(), dir / "out", "--threads 2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const Table t = readTable(dir / "out" / "results.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  const std::string scenario =
      (kStudies / ".." / "scenarios" / "adaptive_parameter_change.json").lexically_normal().string();
  for (std::size_t k : {0u, 3u}) {
    ASSERT_EQ(t.at(k, "status"), "complete") << t.at(k, "error");
    const nlohmann::json m = metricsOfRun(
        scenario,
        "--set noise_seed=-1 --set noise_stddev=0.00181 --set scale_factor=" + t.at(k, "scale_factor") +
            " --seed " + t.at(k, "seed"),
        dir / ("run" + std::to_string(k)));
    EXPECT_EQ(std::stod(t.at(k, "pindx/pindx/error[1]")), m["pindx/pindx"]["error"][1].get<double>());
    EXPECT_EQ(std::stod(t.at(k, "ac/flaperon/monitor/time_at_rate_limit")),
              m["ac/flaperon/monitor"]["time_at_rate_limit"].get<double>());
  }
  // Two seeds of the same setting are two noise realisations.
  EXPECT_NE(t.at(0, "pindx/pindx/error[1]"), t.at(1, "pindx/pindx/error[1]"));
  EXPECT_NE(t.at(0, "seed"), t.at(1, "seed"));
}
