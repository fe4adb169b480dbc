// sweep --isolate with the project's test FMUs (tests/fmi/fmus): LagCrash raises SIGSEGV and
// LagHang sleeps forever once a co-simulation step reaches trip_time (1 s); LagOnce allows one
// instance per process. Built when the fmi plugin is (tests/sweep/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

// A diagram running test FMU `name` (FMI 3, co-simulation at 0.1 s) on u = 1 until t_final =
// the variable stop, and a sweep over stop.
fs::path writeStudy(const fs::path& dir, const std::string& name, const std::string& stops) {
  const std::string fmu = std::string(SUPERBLOCK_TEST_FMU_DIR) + "/fmi3/" + name + ".fmu";
  fs::create_directories(dir);
  writeText(dir / "lag.json", R"({"format": "superblock/1", "variables": {"stop": 0.5},
    "simulation": {"t_final": "stop", "step": 0.1, "solver": "euler"},
    "blocks": [{"id": "one", "type": "Constant", "params": {"value": 1}},
               {"id": "m", "type": "FMU", "params": {"path": ")" + fmu + R"(", "interface": "cs", "step": 0.1}}],
    "connections": [["one.y", "m.u"]],
    "log": [{"signal": "m.y", "name": "y"}]})");
  writeText(dir / "sweep.json", R"({"format": "superblock-sweep/1", "diagram": "lag.json", "grid": {"stop": )" + stops +
                                    R"(}, "collect": {"final": ["y"], "max_abs": ["y"]}})");
  return dir / "sweep.json";
}

std::vector<std::string> rows(const fs::path& results) {
  std::vector<std::string> out;
  std::string text = readText(results);
  for (std::size_t pos = text.find('\n') + 1, nl; (nl = text.find('\n', pos)) != std::string::npos; pos = nl + 1)
    out.push_back(text.substr(pos, nl - pos + 1));
  return out;
}
std::string afterIndex(const std::string& row) { return row.substr(row.find(',')); }

}  // namespace

TEST(SweepIsolateFmu, AnFmuThatCrashesOrHangsCostsItsCaseOnly) {
  for (const std::string name : {"LagCrash", "LagHang"}) {
    const fs::path dir = scratchDir("isolate_fmu_" + name);
    const fs::path sweep = writeStudy(dir, name, "[0.5, 2, 0.7, 2]");
    const Outcome o = sbtest::sweep(sweep.string(), dir / "isolated", "--case-timeout 5 --threads 2");
    ASSERT_EQ(o.exit_code, 0) << o.output;
    const Table t = readTable(dir / "isolated" / "results.csv");
    ASSERT_EQ(t.rows.size(), 4u);
    for (std::size_t k : {1u, 3u}) {  // stop = 2 s: the step that ends at trip_time = 1 s misbehaves
      EXPECT_EQ(t.at(k, "status"), "error") << name << " " << k;
      const std::string want = name == "LagCrash" ? "killed by signal SIGSEGV" : "timed out after 5 s";
      EXPECT_NE(t.at(k, "error").find(want), std::string::npos) << name << ": " << t.at(k, "error");
    }
    // The cases that end before trip_time: the bytes of the same cases in one process.
    const fs::path ref = writeStudy(dir / "ref", name, "[0.5, 0.7]");
    const Outcome r = sbtest::sweep(ref.string(), dir / "ref" / "out", "--threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto got = rows(dir / "isolated" / "results.csv"), want = rows(dir / "ref" / "out" / "results.csv");
    ASSERT_EQ(want.size(), 2u);
    EXPECT_EQ(afterIndex(got[0]), afterIndex(want[0]));
    EXPECT_EQ(afterIndex(got[2]), afterIndex(want[1]));
    // y = 1 - exp(-t) sampled at the steps: y(0.5) and y(0.7) (the FMU's co-simulation is exact).
    EXPECT_NEAR(std::stod(t.at(0, "final:y")), 1.0 - std::exp(-0.5), 1e-12);
    EXPECT_NEAR(std::stod(t.at(2, "final:y")), 1.0 - std::exp(-0.7), 1e-12);
  }
}

TEST(SweepIsolateFmu, AnFmuInstantiableOnlyOncePerProcessIsolatesItsCasesOnThreads) {
  const fs::path dir = scratchDir("isolate_fmu_once");
  const fs::path sweep = writeStudy(dir, "LagOnce", "[0.5, 0.7, 0.9, 1.1]");
  const Outcome one = sbtest::sweep(sweep.string(), dir / "one", "--threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const Outcome two = sbtest::sweep(sweep.string(), dir / "two", "--threads 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NE(two.output.find("every case runs in a process of its own"), std::string::npos) << two.output;
  EXPECT_EQ(readJson(dir / "two" / "manifest.json")["isolate"], true);
  EXPECT_EQ(readText(dir / "two" / "results.csv"), readText(dir / "one" / "results.csv"));
  const Table t = readTable(dir / "two" / "results.csv");
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(t.at(k, "status"), "complete") << t.at(k, "error");
}
