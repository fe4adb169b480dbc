// superblock report: PNG figures for a run (one per log group) and a sweep (one per variable).
#include <gtest/gtest.h>

#include <set>

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

std::set<std::string> pngs(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string head = readText(e.path()).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << e.path();
    out.insert(e.path().filename().string());
  }
  return out;
}

}  // namespace

TEST(Report, ARunGivesOneFigurePerLogGroup) {
  const fs::path dir = scratchDir("report_run");
  ASSERT_EQ(sbtest::superblock("run " + sweepData("noisy_lag.json") + " --quiet --out " + dir.string()).exit_code, 0);
  const Outcome o = sbtest::superblock("report " + dir.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // noisy_lag.json logs x and ax in group "state", w in group "noise".
  EXPECT_EQ(pngs(dir / "report"), (std::set<std::string>{"state.png", "noise.png"}));
}

TEST(Report, ASweepGivesOneFigurePerSweptVariable) {
  const fs::path dir = scratchDir("report_sweep");
  ASSERT_EQ(sweep(sweepData("grid_mc.json"), dir, "--threads 2").exit_code, 0);
  const Outcome o = sbtest::superblock("report " + dir.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(pngs(dir / "report"), (std::set<std::string>{"a.png", "sd.png"}));
}

TEST(Report, AFolderWithoutRunOrSweepOutputIsAnError) {
  const fs::path dir = scratchDir("report_empty");
  const Outcome o = sbtest::superblock("report " + dir.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("expected a run folder"), std::string::npos) << o.output;
}
