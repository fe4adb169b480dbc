// Builds plugins/example out of tree against an installed Superblock (find_package(Superblock)),
// with its own test (the test kit, Superblock::testing), runs that test, and runs a diagram that
// uses its block through the installed binary.
#include <cmath>

#include <gtest/gtest.h>

#include "cli_helpers.hpp"

TEST(OutOfTreePlugin, BuildsAgainstTheInstallTreeAndRuns) {
  const auto dir = sbtest::scratchDir("out_of_tree_plugin");
  const std::string cmake = CMAKE_COMMAND_PATH;
  const auto prefix = dir / "prefix";
  const auto build = dir / "build-example";

  auto install = sbtest::shell(cmake + " --install " + SUPERBLOCK_BINARY_DIR + " --prefix " + prefix.string());
  ASSERT_EQ(install.exit_code, 0) << install.output;

  auto configure = sbtest::shell(cmake + " -S " + SUPERBLOCK_SOURCE_DIR + "/plugins/example -B " + build.string() +
                                 " -DCMAKE_PREFIX_PATH=" + prefix.string() + " -DCMAKE_BUILD_TYPE=Release" +
                                 " -DSUPERBLOCK_EXAMPLE_TESTS=ON" + " '-DCMAKE_CXX_FLAGS=" + OUT_OF_TREE_CXX_FLAGS +
                                 "' '-DCMAKE_EXE_LINKER_FLAGS=" + OUT_OF_TREE_EXE_LINKER_FLAGS +
                                 "' '-DCMAKE_MODULE_LINKER_FLAGS=" + OUT_OF_TREE_MODULE_LINKER_FLAGS + "'");
  ASSERT_EQ(configure.exit_code, 0) << configure.output;
  auto compile = sbtest::shell(cmake + " --build " + build.string() + " -j 2");
  ASSERT_EQ(compile.exit_code, 0) << compile.output;

  // The plugin's own test, linked to the installed Superblock::testing: the analytic response,
  // the parameter errors and the declaration-consistency check.
  auto own = sbtest::shell((build / "test_first_order_lag").string());
  ASSERT_EQ(own.exit_code, 0) << own.output;
  EXPECT_NE(own.output.find("[  PASSED  ] 4 tests."), std::string::npos) << own.output;

  const auto out = dir / "run";
  auto run = sbtest::shell((prefix / "bin" / "superblock").string() + " run --plugin-path " + build.string() + " " +
                           SUPERBLOCK_SOURCE_DIR + "/diagrams/examples/example_plugin_lag.json --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  // y = K (1 - exp(-t/tau)) with K = 2, tau = 0.5.
  const auto csv = sbtest::readCsv(out / "signals.csv");
  const int y = csv.column("lag");
  ASSERT_GE(y, 0);
  ASSERT_EQ(csv.rows.size(), 21u);
  for (const auto& row : csv.rows) EXPECT_NEAR(row[y], 2.0 * (1 - std::exp(-row[0] / 0.5)), 1e-9) << row[0];

  const auto manifest = sbtest::readJson(out / "run.json");
  bool example_listed = false;
  for (const auto& p : manifest["plugins"]) example_listed |= (p["name"] == "example" && p["version"] == "1.0.0");
  EXPECT_TRUE(example_listed) << manifest["plugins"].dump();
}
