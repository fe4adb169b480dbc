// superblock sweep --isolate and --case-timeout: each case in a child process, so that a block
// that crashes or hangs (tests/plugins/fixtures/misbehave.cpp) costs its own case only, and the
// other rows of results.csv are the bytes of a sweep in one process.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <iterator>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>

#include "superblock/host/sweep.hpp"
#include "sweep_helpers.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

const std::string kPlugin = std::string(" --plugin-path ") + FIXTURE_PLUGIN_ROOT + "/misbehave";
const std::string kArmed = "SUPERBLOCK_FIXTURE_MISBEHAVE=1 ";

Outcome sweepWith(const std::string& env, const std::string& file, const fs::path& out, const std::string& extra) {
  return shell(env + SUPERBLOCK_CLI + " sweep " + file + " --out " + out.string() + " --quiet" + kPlugin + " " + extra);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t pos = 0, nl; (nl = text.find('\n', pos)) != std::string::npos; pos = nl + 1)
    out.push_back(text.substr(pos, nl - pos + 1));
  return out;
}

// isolate_grid.json in one process, unarmed (no block misbehaves): every case complete. Once per
// test process, in a folder named after the first test that asks (ctest runs tests in parallel).
struct Reference {
  fs::path dir;
  std::string text;
};
const Reference& reference() {
  static const Reference ref = [] {
    const fs::path dir = scratchDir(std::string("isolate_reference_") +
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const Outcome o = sweepWith("", sweepData("isolate_grid.json"), dir, "--threads 1");
    if (o.exit_code != 0) throw std::runtime_error("reference sweep failed: " + o.output);
    return Reference{dir, readText(dir / "results.csv")};
  }();
  return ref;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(SweepIsolate, IsolatedCasesWriteTheSameBytesAsCasesInOneProcess) {
  const std::string& one = reference().text;
  ASSERT_EQ(lines(one).size(), 17u);  // header + 8 grid values x 2 runs
  const fs::path dir = scratchDir("isolate_unarmed");
  const Outcome o = sweepWith("", sweepData("isolate_grid.json"), dir, "--isolate --threads 2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(readText(dir / "results.csv"), one);
  const Table t = readTable(dir / "results.csv");
  for (std::size_t k = 0; k < 16; ++k) EXPECT_EQ(t.at(k, "status"), "complete") << k;
  // The case folders, written by the children, hold the same signals.
  for (std::size_t k = 0; k < 16; ++k) {
    const std::string c = superblock::sweep::caseFolder(k, 16);
    EXPECT_EQ(readText(dir / "cases" / c / "signals.csv"), readText(reference().dir / "cases" / c / "signals.csv")) << k;
  }
  const auto m = readJson(dir / "manifest.json");
  EXPECT_EQ(m["isolate"], true);
  EXPECT_TRUE(m["case_timeout"].is_null());
}

// The options that shape a case reach the children: --accelerate (one library for all the
// children, from the cache), --solver, --format mat.
TEST(SweepIsolate, ChildrenRunWithTheSweepsOptions) {
  const fs::path dir = scratchDir("isolate_options");
  const std::string options = "--accelerate --solver euler --format mat";
  const std::string env = "SUPERBLOCK_CACHE_DIR=" + (dir / "cache").string() + " ";
  const Outcome in_process = sweepWith(env, sweepData("isolate_grid.json"), dir / "threads", "--threads 1 " + options);
  ASSERT_EQ(in_process.exit_code, 0) << in_process.output;
  const Outcome isolated = sweepWith(env, sweepData("isolate_grid.json"), dir / "isolated", "--isolate --threads 2 " + options);
  ASSERT_EQ(isolated.exit_code, 0) << isolated.output;
  const std::string text = readText(dir / "isolated" / "results.csv");
  EXPECT_EQ(text, readText(dir / "threads" / "results.csv"));
  EXPECT_NE(text, reference().text) << "euler, not the diagram's rk4";
  EXPECT_TRUE(fs::exists(dir / "isolated" / "cases" / superblock::sweep::caseFolder(3, 16) / "signals.mat"));
  std::size_t libraries = 0;
  for (const auto& f : fs::directory_iterator(dir / "cache" / "accelerator")) libraries += f.path().extension() == ".so";
  EXPECT_EQ(libraries, 1u);
}

TEST(SweepIsolate, CrashingHangingAndExitingCasesAreRecordedAndTheOthersKeepTheirBytes) {
  const std::vector<std::string> ref = lines(reference().text);
  const fs::path dir = scratchDir("isolate_armed");
  const auto start = std::chrono::steady_clock::now();
  // --case-timeout implies --isolate.
  const Outcome o = sweepWith(kArmed, sweepData("isolate_grid.json"), dir, "--case-timeout 3 --threads 2");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::vector<std::string> got = lines(readText(dir / "results.csv"));
  ASSERT_EQ(got.size(), ref.size());
  EXPECT_EQ(got[0], ref[0]) << "the header";
  const Table t = readTable(dir / "results.csv"), r = readTable(reference().dir / "results.csv");
  // misbehave per grid point (2 runs each): 0, 1 SIGSEGV, 3 hang, 2 abort, 0, 4 hang ignoring SIGTERM, 5 exit(7), 0.
  const std::vector<int> mode = {0, 1, 3, 2, 0, 4, 5, 0};
  std::size_t failed = 0;
  for (std::size_t k = 0; k < 16; ++k) {
    const int m = mode[k / 2];
    if (m == 0) {
      EXPECT_EQ(got[k + 1], ref[k + 1]) << "case " << k << ": the bytes of the case in one process";
      continue;
    }
    ++failed;
    EXPECT_EQ(t.at(k, "status"), "error") << k;
    const std::string& error = t.at(k, "error");
    if (m == 1) EXPECT_TRUE(contains(error, "killed by signal SIGSEGV")) << k << ": " << error;
    if (m == 2) EXPECT_TRUE(contains(error, "killed by signal SIGABRT")) << k << ": " << error;
    if (m == 3 || m == 4) EXPECT_TRUE(contains(error, "timed out after 3 s")) << k << ": " << error;
    if (m == 5) EXPECT_TRUE(contains(error, "exited with code 7 without a result")) << k << ": " << error;
    // The case's own fields are those of its run in one process; every value is empty.
    for (const char* c : {"case", "misbehave", "sd", "seed"}) EXPECT_EQ(t.at(k, c), r.at(k, c)) << k << " " << c;
    const std::size_t first_value = static_cast<std::size_t>(t.column("error")) + 1;
    for (std::size_t c = first_value; c < t.header.size(); ++c) EXPECT_EQ(t.rows[k][c], "") << k << " " << t.header[c];
  }
  EXPECT_EQ(failed, 10u);
  // The two hanging cases take 3 s, the two that ignore SIGTERM 3 s + the 2 s grace: 16 s of
  // children on 2 threads, so at least 8 s; a bound above shows that nothing waited longer.
  EXPECT_GE(wall, 8.0);
  EXPECT_LT(wall, 60.0);
  const auto m = readJson(dir / "manifest.json");
  EXPECT_EQ(m["isolate"], true);
  EXPECT_EQ(m["case_timeout"], 3.0);
}

TEST(SweepIsolate, AChildInheritsNoDescriptorOfTheParent) {
  // Mode 6 fails its run when a descriptor of its process is open on results.csv: the parent
  // holds it open (appending) while cases run.
  const fs::path dir = scratchDir("isolate_descriptors");
  const fs::path file = dir / "fds.json";
  writeText(file, R"({"format": "superblock-sweep/1", "diagram": ")" + sweepData("misbehave_lag.json") +
                      R"(", "set": {"misbehave": 6}, "grid": {"a": [-1, -2]}, "collect": {"final": ["x"]}})");
  const Outcome in_process = sweepWith("", file.string(), dir / "threads", "--threads 1");
  ASSERT_EQ(in_process.exit_code, 0) << in_process.output;
  const Table a = readTable(dir / "threads" / "results.csv");
  EXPECT_EQ(a.at(0, "status"), "incomplete") << "the check fails in the parent's process";
  EXPECT_TRUE(contains(a.at(0, "error"), "results.csv")) << a.at(0, "error");
  const Outcome isolated = sweepWith("", file.string(), dir / "isolated", "--isolate --threads 2");
  ASSERT_EQ(isolated.exit_code, 0) << isolated.output;
  const Table b = readTable(dir / "isolated" / "results.csv");
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(b.at(k, "status"), "complete") << b.at(k, "error");
}

TEST(SweepIsolate, TheProbeRunsInAChildToo) {
  const fs::path dir = scratchDir("isolate_probe");
  // A block that crashes during the probe: the sweep fails with what happened, the parent lives.
  const fs::path crash = dir / "crash.json";
  writeText(crash, R"({"format": "superblock-sweep/1", "diagram": ")" + sweepData("misbehave_lag.json") +
                       R"(", "set": {"misbehave": 1, "block_at": 0}, "grid": {"a": [-1, -2]}})");
  const Outcome o = sweepWith(kArmed, crash.string(), dir / "crash", "--isolate");
  EXPECT_EQ(o.exit_code, 1) << o.output;
  EXPECT_TRUE(contains(o.output, "crash.json: the probe")) << o.output;
  EXPECT_TRUE(contains(o.output, "killed by signal SIGSEGV")) << o.output;
  // An invalid sweep: the same message and exit code as without --isolate.
  const fs::path bad = dir / "bad.json";
  writeText(bad, R"({"format": "superblock-sweep/1", "diagram": ")" + sweepData("misbehave_lag.json") +
                     R"(", "collect": {"metrics": ["nois/samples"]}, "grid": {"a": [-1, -2]}})");
  const Outcome in_process = sweepWith("", bad.string(), dir / "bad1", "");
  const Outcome isolated = sweepWith("", bad.string(), dir / "bad2", "--isolate");
  EXPECT_EQ(in_process.exit_code, 2) << in_process.output;
  EXPECT_EQ(isolated.exit_code, 2) << isolated.output;
  EXPECT_TRUE(contains(isolated.output, "bad.json: /collect/metrics/0: metric 'nois/samples'")) << isolated.output;
  EXPECT_EQ(isolated.output, in_process.output);
}

TEST(SweepIsolate, BadOptionsAreUsageErrors) {
  const fs::path dir = scratchDir("isolate_usage");
  for (const std::string value : {"0", "-1", "abc", "1e9"}) {
    const Outcome o = sweepWith("", sweepData("isolate_grid.json"), dir, "--case-timeout " + value);
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_TRUE(contains(o.output, "--case-timeout expects a number of seconds > 0 and <= 604800")) << o.output;
  }
  // Under mpirun (its environment): refused before MPI starts.
  for (const std::string option : {"--isolate", "--case-timeout 5"}) {
    const Outcome o = sweepWith("OMPI_COMM_WORLD_SIZE=1 OMPI_COMM_WORLD_RANK=0 ", sweepData("isolate_grid.json"),
                                dir, option);
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_TRUE(contains(o.output, option.substr(0, option.find(' ')) + " is not available under mpirun")) << o.output;
  }
}

// A block that allows one instance per process (an FMU's canBeInstantiatedOnlyOncePerProcess):
// on several threads its cases run in processes of their own, without being asked.
TEST(SweepIsolate, BlocksThatAllowOneInstancePerProcessIsolateTheirCasesOnThreads) {
  const fs::path dir = scratchDir("isolate_once");
  const Outcome one = sweepWith("", sweepData("once_grid.json"), dir / "one", "--threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_FALSE(contains(one.output, "note:")) << "one thread: one instance at a time";
  EXPECT_EQ(readJson(dir / "one" / "manifest.json")["isolate"], false);
  const Outcome two = sweepWith("", sweepData("once_grid.json"), dir / "two", "--threads 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_TRUE(contains(two.output, "superblock: note: m: FixtureOncePerProcess allows one instance per process: "
                                   "every case runs in a process of its own"))
      << two.output;
  EXPECT_EQ(readJson(dir / "two" / "manifest.json")["isolate"], true);
  const std::string text = readText(dir / "one" / "results.csv");
  EXPECT_EQ(readText(dir / "two" / "results.csv"), text);
  const Table t = readTable(dir / "two" / "results.csv");
  ASSERT_EQ(t.rows.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(t.at(k, "status"), "complete") << t.at(k, "error");
}

namespace {

// The processes whose command line holds "--isolate-child PPID": the children of sweep `parent`.
std::vector<pid_t> childrenOf(pid_t parent) {
  std::vector<pid_t> found;
  const std::string mark = std::string("--isolate-child") + '\0' + std::to_string(parent) + '\0';
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline", std::ios::binary);
    const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(mark) != std::string::npos) found.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return found;
}

}  // namespace

// A sweep killed outright (SIGKILL: no handler runs) takes its hanging children with it.
TEST(SweepIsolate, ChildrenEndWithTheSweep) {
  const fs::path dir = scratchDir("isolate_parent_killed");
  const fs::path file = dir / "hang.json";
  writeText(file, R"({"format": "superblock-sweep/1", "diagram": ")" + sweepData("misbehave_lag.json") +
                      R"(", "set": {"misbehave": 3}, "grid": {"a": [-1, -2, -3, -4]}})");
  std::vector<std::string> args = {SUPERBLOCK_CLI, "sweep", file.string(), "--out", (dir / "out").string(),
                                   "--isolate", "--threads", "2", "--quiet", "--plugin-path",
                                   std::string(FIXTURE_PLUGIN_ROOT) + "/misbehave"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s = {"SUPERBLOCK_FIXTURE_MISBEHAVE=1"};
  for (char** e = environ; *e; ++e) env_s.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, SUPERBLOCK_CLI, nullptr, nullptr, argv.data(), envp.data()), 0);
  // Both threads' children start (bounded wait), then the sweep is killed.
  std::size_t seen = 0;
  for (int i = 0; i < 1500 && seen < 2; ++i) {
    seen = childrenOf(pid).size();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(seen, 2u) << "two case processes at a time on 2 threads";
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::size_t left = 1;
  for (int i = 0; i < 500 && left > 0; ++i) {
    left = childrenOf(pid).size();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(left, 0u) << "children of a killed sweep still run";
  for (pid_t c : childrenOf(pid)) ::kill(c, SIGKILL);
}

// Under mpirun a rank does not start processes of its own: a block that allows one instance per
// process cannot run on several threads of a rank (one thread per rank can), and --isolate is refused.
TEST(SweepIsolate, UnderMpirunOncePerProcessNeedsOneThreadPerRank) {
  if (std::string(SUPERBLOCK_MPIRUN).empty()) GTEST_SKIP() << "mpirun not installed";
  const std::string env =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_btl=self,vader "
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" ";
  auto mpi = [&](const fs::path& out, const std::string& extra) {
    return shell(env + "timeout 300 " + SUPERBLOCK_MPIRUN + " --allow-run-as-root --oversubscribe -n 2 " +
                 SUPERBLOCK_CLI + " sweep " + sweepData("once_grid.json") + " --out " + out.string() + " --quiet" +
                 kPlugin + " " + extra);
  };
  const fs::path dir = scratchDir("isolate_mpi");
  const Outcome threads = mpi(dir / "threads", "--threads 2");
  EXPECT_NE(threads.exit_code, 0) << threads.output;
  EXPECT_NE(threads.exit_code, 124) << "timed out: " << threads.output;
  EXPECT_TRUE(contains(threads.output, "m: FixtureOncePerProcess allows one instance per process")) << threads.output;
  EXPECT_TRUE(contains(threads.output, "run with --threads 1")) << threads.output;
  const Outcome isolated = mpi(dir / "isolated", "--isolate");
  EXPECT_NE(isolated.exit_code, 0) << isolated.output;
  EXPECT_TRUE(contains(isolated.output, "--isolate is not available under mpirun")) << isolated.output;
  const Outcome one = mpi(dir / "one", "--threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const Outcome local = sweepWith("", sweepData("once_grid.json"), dir / "local", "--threads 1");
  ASSERT_EQ(local.exit_code, 0) << local.output;
  EXPECT_EQ(readText(dir / "one" / "results.csv"), readText(dir / "local" / "results.csv"));
}
