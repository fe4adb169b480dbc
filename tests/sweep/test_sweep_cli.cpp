// superblock sweep end to end on a small noisy diagram: results.csv is the same bytes whatever
// the threads, ranks or interruptions; failing cases are recorded; seeds are as documented.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <regex>
#include <iostream>
#include <cstdlib>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>

#include "superblock/host/random.hpp"
#include "superblock/host/sweep.hpp"
#include "sweep_helpers.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

const std::string kGridMc = sweepData("grid_mc.json");

// The reference run of grid_mc.json on one thread, once per process, in a folder named after the
// first test that asks (ctest runs the tests in parallel processes).
struct Reference {
  fs::path dir;
  std::string text;
};
const Reference& referenceRun() {
  static const Reference ref = [] {
    const fs::path dir = scratchDir(std::string("sweep_reference_") +
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const Outcome o = sweep(kGridMc, dir, "--threads 1");
    if (o.exit_code != 0) throw std::runtime_error("reference sweep failed: " + o.output);
    return Reference{dir, readText(dir / "results.csv")};
  }();
  return ref;
}
const std::string& reference() { return referenceRun().text; }
fs::path refDir() { return referenceRun().dir; }

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(SweepCli, ResultsAreByteIdenticalOnOneTwoAndFourThreads) {
  const std::string& one = reference();
  ASSERT_EQ(lines(one), 13u);  // header + 4 grid values x 3 runs
  for (int threads : {2, 4}) {
    const fs::path dir = scratchDir("sweep_threads_" + std::to_string(threads));
    const Outcome o = sweep(kGridMc, dir, "--threads " + std::to_string(threads));
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_EQ(readText(dir / "results.csv"), one) << threads << " threads";
  }
}

// --accelerate: the same bytes; the 12 cases (4 grid values of a number) share one library.
TEST(SweepCli, AcceleratedCasesGiveTheIdenticalFile) {
  const fs::path dir = scratchDir("sweep_accelerated");
  const fs::path cache = dir / "cache";
  ::setenv("SUPERBLOCK_CACHE_DIR", cache.c_str(), 1);
  const Outcome o = sweep(kGridMc, dir / "out", "--threads 2 --accelerate");
  ::unsetenv("SUPERBLOCK_CACHE_DIR");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(readText(dir / "out" / "results.csv"), reference());
  std::size_t libraries = 0;
  for (const auto& f : fs::directory_iterator(cache / "accelerator")) libraries += f.path().extension() == ".so";
  EXPECT_EQ(libraries, 1u);
}

TEST(SweepCli, FailingCasesAreRecordedWithTheirErrorAndTheSweepGoesOn) {
  reference();
  const Table t = readTable(refDir() / "results.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(t.at(k, "case"), std::to_string(k));
    const std::string& status = t.at(k, "status");
    const std::string& error = t.at(k, "error");
    if (k < 6) {  // a = -1, -2.5: stable, complete
      EXPECT_EQ(status, "complete") << k;
      EXPECT_EQ(error, "") << k;
      EXPECT_EQ(t.at(k, "noise/samples"), "100") << k;  // draws at the updates of t = 0, ..., 0.99
    } else if (k < 9) {  // a = 1e6: x overflows to Inf within a few steps
      EXPECT_EQ(status, "incomplete") << k;
      EXPECT_TRUE(error.find("Inf") != std::string::npos || error.find("NaN") != std::string::npos) << error;
      EXPECT_NE(error.find("at t="), std::string::npos) << error;
      EXPECT_LT(std::stod(t.at(k, "noise/samples")), 100.0) << k;  // what ran before is kept
    } else {  // a = "no_such_name": the diagram does not load
      EXPECT_EQ(status, "error") << k;
      EXPECT_NE(error.find("no_such_name"), std::string::npos) << error;
      EXPECT_EQ(t.at(k, "final:x[0]"), "") << k;
    }
  }
  // Stable cases: |x| decays from 1 like exp(a t), so the final |x| is far below max |x| = 1.
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(std::stod(t.at(k, "max_abs:x[0]")), 1.0) << k;
    EXPECT_LT(std::abs(std::stod(t.at(k, "final:x[0]"))), 0.8) << k;
  }
}

TEST(SweepCli, SeedsAndDrawsAreTheDocumentedFunctionsOfTheBaseSeedAndCaseIndex) {
  reference();
  const fs::path dir = refDir();
  const Table t = readTable(dir / "results.csv");
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const std::uint64_t seed = superblock::splitmix64(42 + k * 0x9e3779b97f4a7c15ull);
    EXPECT_EQ(t.at(k, "seed"), std::to_string(seed)) << k;
    const std::uint64_t draw = superblock::splitmix64(seed ^ superblock::fnv1a64("monte_carlo"));
    const double sd = 0.1 + 0.4 * (static_cast<double>(draw >> 11) * 0x1.0p-53);
    EXPECT_EQ(std::stod(t.at(k, "sd")), sd) << k;
  }
  // A case is the plain run of the diagram with its variables and seed: same noise statistics.
  for (std::size_t k : {0u, 4u}) {
    const fs::path run = scratchDir("sweep_rerun_" + std::to_string(k));
    const Outcome o = sbtest::superblock("run " + sweepData("noisy_lag.json") + " --quiet --out " + run.string() +
                                 " --set a=" + t.at(k, "a") + " --set sd=" + t.at(k, "sd") +
                                 " --seed " + t.at(k, "seed"));
    ASSERT_EQ(o.exit_code, 0) << o.output;
    const auto j = readJson(run / "run.json");
    EXPECT_EQ(std::stod(t.at(k, "noise/sample_mean[1]")), j["metrics"]["noise"]["sample_mean"][1].get<double>());
    // The per-case folder holds the same run.
    const auto c = readJson(dir / "cases" / superblock::sweep::caseFolder(k, 12) / "run.json");
    EXPECT_EQ(c["seed"].get<std::uint64_t>(), std::stoull(t.at(k, "seed")));
    EXPECT_EQ(readText(dir / "cases" / superblock::sweep::caseFolder(k, 12) / "signals.csv"),
              readText(run / "signals.csv"));
  }
  // Different seeds, different noise.
  EXPECT_NE(t.at(0, "noise/sample_mean[0]"), t.at(1, "noise/sample_mean[0]"));
}

TEST(SweepCli, WithoutMonteCarloEveryCaseRunsWithTheDiagramSeed) {
  const fs::path dir = scratchDir("sweep_grid_only");
  const Outcome o = sweep(sweepData("grid_only.json"), dir, "--threads 2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const Table t = readTable(dir / "results.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.header, (std::vector<std::string>{"case", "a", "seed", "status", "error", "final:x[0]", "final:x[1]"}));
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(t.at(k, "seed"), "5");
  const auto m = readJson(dir / "manifest.json");
  EXPECT_TRUE(m["base_seed"].is_null());
  EXPECT_EQ(m["cases"], 3);
  EXPECT_EQ(m["diagram_seed"], 5);
  EXPECT_EQ(m["engine_version"], "0.1.0");
  EXPECT_EQ(m["diagram"]["hash"].get<std::string>().size(), 64u);
  EXPECT_FALSE(m["plugins"].empty());
}

TEST(SweepCli, ResumeAfterATruncatedFileGivesTheIdenticalFile) {
  const std::string& full = reference();
  // Cut mid-line (a process killed while appending), and exactly at a line end.
  const std::size_t mid = full.find('\n', full.size() / 2) - 7;
  const std::size_t at_line = full.find('\n', full.size() / 3) + 1;
  for (std::size_t cut : {mid, at_line}) {
    const fs::path dir = scratchDir("sweep_resume_" + std::to_string(cut));
    ASSERT_EQ(sweep(kGridMc, dir, "--threads 2").exit_code, 0);
    writeText(dir / "results.csv", full.substr(0, cut));
    const Outcome o = sweep(kGridMc, dir, "--threads 3 --resume");
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_EQ(readText(dir / "results.csv"), full) << "cut at " << cut;
  }
  // Resuming a finished sweep runs nothing and changes nothing.
  const fs::path dir = scratchDir("sweep_resume_done");
  ASSERT_EQ(sweep(kGridMc, dir).exit_code, 0);
  const Outcome again = sbtest::superblock("sweep " + kGridMc + " --out " + dir.string() + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("(0 run now)"), std::string::npos) << again.output;
  EXPECT_EQ(readText(dir / "results.csv"), full);
}

TEST(SweepCli, ResumeAfterTheProcessIsKilledGivesTheIdenticalFile) {
  // A longer sweep on one thread, killed once some rows are written.
  const fs::path dir = scratchDir("sweep_kill");
  const fs::path file = dir / "long.json";
  writeText(file, R"({"format": "superblock-sweep/1", "diagram": ")" + sweepData("noisy_lag.json") +
                      R"(", "t_final": 50, "grid": {"a": [-1, -2]},
      "monte_carlo": {"runs": 60, "base_seed": 9, "variables": {"sd": {"uniform": [0, 1]}}},
      "collect": {"metrics": ["noise/sample_stddev"], "final": ["x"]}})");
  const fs::path out = dir / "out";
  const std::string cli = SUPERBLOCK_CLI;
  std::vector<std::string> argv_s = {cli, "sweep", file.string(), "--out", out.string(), "--threads", "1", "--quiet"};
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  // Wait (bounded) for a few rows, then kill without warning.
  for (int i = 0; i < 3000; ++i) {
    std::error_code ec;
    if (fs::exists(out / "results.csv", ec)) {
      const std::string partial = readText(out / "results.csv");
      if (lines(partial) >= 4) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t rows_before = lines(readText(out / "results.csv"));
  std::cout << "killed with " << rows_before << " of 121 lines written\n";
  const Outcome o = sweep(file.string(), out, "--threads 2 --resume");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const fs::path clean = dir / "clean";
  ASSERT_EQ(sweep(file.string(), clean, "--threads 2").exit_code, 0);
  EXPECT_EQ(readText(out / "results.csv"), readText(clean / "results.csv")) << rows_before << " lines before the kill";
  EXPECT_EQ(lines(readText(clean / "results.csv")), 121u);
}

TEST(SweepCli, ResumeRefusesAFolderOfAnotherSweep) {
  const fs::path dir = scratchDir("sweep_resume_other");
  ASSERT_EQ(sweep(sweepData("grid_only.json"), dir).exit_code, 0);
  const Outcome o = sweep(kGridMc, dir, "--resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("manifest.json"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("changed"), std::string::npos) << o.output;
}

TEST(SweepCli, ProgressIsAPlainLineWhenStderrIsNotATerminal) {
  const fs::path dir = scratchDir("sweep_progress");
  const Outcome o = sbtest::superblock("sweep " + sweepData("grid_only.json") + " --out " + dir.string() + " --threads 1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("sweep: 3/3 cases done, 0 failed"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find('\r'), std::string::npos) << "no bar redraws on a pipe";
}

TEST(SweepCli, TheSummaryGivesTheSweepsOwnTimeAndItsRate) {
  const fs::path dir = scratchDir("sweep_summary");
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = sbtest::superblock("sweep " + kGridMc + " --out " + dir.string() + " --threads 2");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(o.output, m, std::regex(R"(: 12 cases \(12 run now\), 6 failed in ([0-9.]+) s \(([0-9.]+) cases/s\) -> )")))
      << o.output;
  const double seconds = std::stod(m[1]), rate = std::stod(m[2]);
  EXPECT_GT(seconds, 0.0);
  EXPECT_LE(seconds, wall) << "from the process's start to the last row, within the test's clock";
  // Both printed rounded, to 0.0005 s and 0.05 cases/s: the product is 12 within what that moves.
  EXPECT_NEAR(rate * seconds, 12.0, 0.0005 * (rate + 0.05) + 0.05 * seconds + 1e-9) << "cases / seconds";
}

// Root in CI containers: allow it, allow more ranks than cores, no shared-memory single copy.
const std::string kMpiEnv =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
    "OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_btl=self,vader "
    // Under the asan preset: OpenMPI's own initialisation leaks (libmpi, its MCA components),
    // which LeakSanitizer would report at exit; the sweep's code is leak-checked on threads.
    "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" ";

// superblock sweep FILE on `ranks` ranks of mpirun, ended after 300 s if it hangs (exit 124).
Outcome mpiSweep(int ranks, const std::string& file, const fs::path& out, const std::string& extra = "") {
  return shell(kMpiEnv + "timeout 300 " + SUPERBLOCK_MPIRUN + " --allow-run-as-root --oversubscribe -n " +
               std::to_string(ranks) + " " + SUPERBLOCK_CLI + " sweep " + file + " --out " + out.string() +
               " --quiet" + extra);
}

TEST(SweepCli, RankCountDoesNotChangeTheResults) {
  if (std::string(SUPERBLOCK_MPIRUN).empty()) GTEST_SKIP() << "mpirun not installed";
  const std::string& threads = reference();
  // Without --resume each rank starts its cases while MPI_Init runs (its rank from mpirun's
  // environment); with --resume (here on an empty folder) only after rank 0 broadcast the point.
  // The 12 cases: 6 in the ranks' static shares, 6 dealt by rank 0 on request (2 and 3 ranks).
  for (const std::string extra : {"", " --resume"})
    for (int ranks : {1, 2, 3}) {
      const fs::path dir = scratchDir("sweep_mpi_" + std::to_string(ranks) + (extra.empty() ? "" : "_resume"));
      const Outcome o = mpiSweep(ranks, kGridMc, dir, extra);
      ASSERT_EQ(o.exit_code, 0) << o.output;
      EXPECT_EQ(readText(dir / "results.csv"), threads) << ranks << " ranks" << extra;
      EXPECT_EQ(readJson(dir / "manifest.json")["ranks"], ranks);
    }
}

// A plugin that fails to load is reported by rank 0 alone, and the sweep (std blocks only) runs.
TEST(SweepCli, AFailedPluginIsReportedOnceOnSeveralRanks) {
  if (std::string(SUPERBLOCK_MPIRUN).empty()) GTEST_SKIP() << "mpirun not installed";
  const fs::path dir = scratchDir("sweep_mpi_failed_plugin");
  const std::string fixture = std::string(FIXTURE_PLUGIN_ROOT) + "/missing_type";
  const Outcome o = mpiSweep(2, sweepData("grid_only.json"), dir, " --plugin-path " + fixture);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(o.output, "superblock: warning: plugin not loaded: " + fixture +
                          "/libfixture_missing_type.so: plugin 'fixture_missing_type' registered other block types "
                          "than its metadata declares; declared but not registered: FixtureMissing (its block "
                          "types are not available: FixtureRegistered, FixtureMissing)\n");
  EXPECT_EQ(readTable(dir / "results.csv").rows.size(), 3u);
}

TEST(SweepCli, ABadSweepOnSeveralRanksFailsWithItsErrorAndDoesNotHang) {
  if (std::string(SUPERBLOCK_MPIRUN).empty()) GTEST_SKIP() << "mpirun not installed";
  const fs::path dir = scratchDir("sweep_mpi_bad");
  const fs::path file = dir / "bad.json";
  writeText(file, R"({"format": "superblock-sweep/1", "diagram": ")" + sweepData("noisy_lag.json") +
                      R"(", "grid": {"no_such_variable": [1, 2]}})");
  // The probe fails on every rank before its first case, after MPI_Init has started on the main
  // thread: each rank must report the error (with the file and pointer) and mpirun must end.
  const Outcome o = mpiSweep(2, file.string(), dir / "out");
  EXPECT_NE(o.exit_code, 0) << o.output;
  EXPECT_NE(o.exit_code, 124) << "timed out: " << o.output;
  EXPECT_NE(o.output.find("no_such_variable"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("bad.json"), std::string::npos) << o.output;
}
