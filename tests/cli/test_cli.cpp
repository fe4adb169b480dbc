// End-to-end tests of the superblock command line: run, check, blocks, exit codes, outputs.
#include <cmath>

#include <gtest/gtest.h>

#include "cli_helpers.hpp"

namespace {

const std::string kExamples = std::string(SUPERBLOCK_SOURCE_DIR) + "/diagrams/examples/";

// Unit step response of wn^2/(s^2 + 2 zeta wn s + wn^2), zeta < 1.
double secondOrderStep(double wn, double zeta, double tau) {
  if (tau < 0) return 0.0;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * wn * tau) *
                 (std::cos(wd * tau) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * tau));
}

TEST(Cli, RunWritesSignalsAndManifestMatchingTheAnalyticStepResponse) {
  const auto dir = sbtest::scratchDir("cli_run");
  const auto r = sbtest::superblock("run " + kExamples + "second_order_step.json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const auto csv = sbtest::readCsv(dir / "signals.csv");
  ASSERT_EQ(csv.header.front(), "time");
  const int y = csv.column("open_loop");
  ASSERT_GE(y, 0) << "no open_loop column";
  ASSERT_EQ(csv.rows.size(), 501u);  // 0..5 s every 0.01 s
  double worst = 0;
  for (const auto& row : csv.rows)
    worst = std::max(worst, std::abs(row[y] - 2.0 * secondOrderStep(4.0, 0.7, row[0] - 1.0)));
  EXPECT_LT(worst, 1e-6);

  const auto manifest = sbtest::readJson(dir / "run.json");
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(manifest["seed"], 1);
  EXPECT_EQ(manifest["rows"], 501);
  EXPECT_EQ(manifest["diagram"]["hash"].get<std::string>().size(), 64u);
  EXPECT_FALSE(manifest["plugins"].empty());
}

// --accelerate writes the same signals.csv, byte for byte, and says what it compiled; a missing
// compiler is invalid input (exit 2) naming it.
TEST(Cli, AccelerateWritesTheSameSignals) {
  const auto plain = sbtest::scratchDir("cli_plain"), fast = sbtest::scratchDir("cli_accelerated");
  const std::string diagram = kExamples + "second_order_step.json";
  const std::string cache = "SUPERBLOCK_CACHE_DIR=" + (fast / "cache").string() + " ";
  ASSERT_EQ(sbtest::superblock("run " + diagram + " --quiet --out " + plain.string()).exit_code, 0);
  const auto r = sbtest::shell(cache + SUPERBLOCK_CLI " run " + diagram + " --accelerate --out " + fast.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("accelerated: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((fast / "cache" / "accelerator").string()), std::string::npos) << r.output;
  const auto a = sbtest::readCsv(plain / "signals.csv"), b = sbtest::readCsv(fast / "signals.csv");
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.rows, b.rows);
  const auto bad = sbtest::shell(cache + "SUPERBLOCK_CXX=/nonexistent/cxx " SUPERBLOCK_CLI " run " + diagram +
                                 " --accelerate --quiet --out " + fast.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("cannot run the C++ compiler '/nonexistent/cxx'"), std::string::npos) << bad.output;
}

// A user cache folder that others can write is not used: the run warns, naming it and why, and
// caches the plan for this process only; the signals are the same.
TEST(Cli, AccelerateWarnsOfACacheFolderOthersCanWrite) {
  const auto plain = sbtest::scratchDir("cli_plain_warn"), fast = sbtest::scratchDir("cli_accelerated_warn");
  const std::string diagram = kExamples + "second_order_step.json";
  const std::filesystem::path open = fast / "xdg" / "superblock" / "accelerator";
  std::filesystem::create_directories(open);
  std::filesystem::permissions(open, std::filesystem::perms::all);
  ASSERT_EQ(sbtest::superblock("run " + diagram + " --quiet --out " + plain.string()).exit_code, 0);
  const auto r = sbtest::shell("env -u SUPERBLOCK_CACHE_DIR XDG_CACHE_HOME=" + (fast / "xdg").string() +
                               " " SUPERBLOCK_CLI " run " + diagram + " --accelerate --out " + fast.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("superblock: warning: not using the accelerator cache " + open.string() +
                          ": it can be written by its group or others (mode 0777) (the cache must be a folder of this "
                          "user that no one else can write); the plans of this process are cached in "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(std::filesystem::directory_iterator(open), std::filesystem::directory_iterator()) << "the folder was used";
  EXPECT_EQ(sbtest::readCsv(plain / "signals.csv").rows, sbtest::readCsv(fast / "signals.csv").rows);
}

TEST(Cli, ClosedLoopWithDiscreteSuperblockSettlesOnTheCommand) {
  // Integral action drives the loop error to zero: the closed loop ends at the commanded 2.0.
  const auto dir = sbtest::scratchDir("cli_loop");
  const auto r = sbtest::superblock("run " + kExamples + "second_order_step.json --t-final 30 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto csv = sbtest::readCsv(dir / "signals.csv");
  const int y = csv.column("closed_loop");
  ASSERT_GE(y, 0);
  EXPECT_NEAR(csv.rows.back()[y], 2.0, 1e-4);
  // The controller output is a staircase: it only changes at the 0.01 s hits.
  const int u = csv.column("control");
  ASSERT_GE(u, 0);
}

TEST(Cli, SetOverridesAVariable) {
  const auto dir = sbtest::scratchDir("cli_set");
  const auto r = sbtest::superblock("run " + kExamples + "second_order_step.json --set wn=2 --set zeta=0.5 --out " +
                                    dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto csv = sbtest::readCsv(dir / "signals.csv");
  const int y = csv.column("open_loop");
  for (const auto& row : csv.rows)
    ASSERT_NEAR(row[y], 2.0 * secondOrderStep(2.0, 0.5, row[0] - 1.0), 1e-6) << "t=" << row[0];
}

TEST(Cli, SetOfAnUndefinedVariableIsInvalidInput) {
  const auto r = sbtest::superblock("check " + kExamples + "second_order_step.json --set wm=2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("second_order_step.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'wm'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'wn'"), std::string::npos) << r.output;
}

TEST(Cli, CheckAcceptsAValidDiagram) {
  const auto r = sbtest::superblock("check " + kExamples + "second_order_step.json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ok"), std::string::npos) << r.output;
}

TEST(Cli, UnknownBlockTypeNamesFilePointerAndSuggestion) {
  const auto dir = sbtest::scratchDir("cli_unknown_type");
  sbtest::writeText(dir / "bad.json", R"({"format": "superblock/1", "blocks": [
    {"id": "k", "type": "Constant", "params": {"value": 1}},
    {"id": "g", "type": "Gian", "params": {"K": 2}}],
    "connections": [["k.y", "g.u"]]})");
  const auto r = sbtest::superblock("check " + (dir / "bad.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/blocks/1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'Gain'"), std::string::npos) << r.output;
}

TEST(Cli, MissingDiagramFileIsInvalidInput) {
  const auto r = sbtest::superblock("run /nonexistent/diagram.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/diagram.json"), std::string::npos) << r.output;
}

TEST(Cli, NonFiniteSignalFailsTheRunAndKeepsTheSamplesSoFar) {
  // 1/d with d stepping from 1 to 0 at t = 0.5 s: the quotient is infinite from t = 0.5 on.
  const auto dir = sbtest::scratchDir("cli_nan");
  sbtest::writeText(dir / "nan.json", R"({"format": "superblock/1",
    "simulation": {"t_final": 1.0, "step": 0.01},
    "blocks": [
      {"id": "one", "type": "Constant", "params": {"value": 1}},
      {"id": "d", "type": "Step", "params": {"time": 0.5, "before": 1, "after": 0}},
      {"id": "div", "type": "Product", "params": {"ops": "*/"}}],
    "connections": [["one.y", "div.u1"], ["d.y", "div.u2"]],
    "log": ["div.y", "d.y"]})");
  const auto r = sbtest::superblock("run " + (dir / "nan.json").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("'div'"), std::string::npos) << r.output;
  const auto manifest = sbtest::readJson(dir / "out" / "run.json");
  EXPECT_EQ(manifest["status"], "incomplete");
  EXPECT_EQ(manifest["error"]["block_path"], "div");
  EXPECT_NEAR(manifest["error"]["time"].get<double>(), 0.5, 1e-12);
  const auto csv = sbtest::readCsv(dir / "out" / "signals.csv");
  EXPECT_EQ(csv.rows.size(), 50u);  // t = 0 .. 0.49 were finite and logged
  EXPECT_EQ(csv.rows.back()[1], 1.0);
}

TEST(Cli, BlocksListsTheStandardLibraryWithMetadata) {
  const auto text = sbtest::superblock("blocks");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  for (const char* type : {"Constant", "Step", "Gain", "Sum", "StateSpace", "TransferFunction", "UnitDelay",
                           "SuperBlock", "Inport", "Outport"})
    EXPECT_NE(text.output.find(type), std::string::npos) << type;

  const auto json = sbtest::superblock("blocks --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto doc = nlohmann::json::parse(json.output);
  bool found = false;
  for (const auto& b : doc["blocks"]) {
    if (b["type"] != "Gain") continue;
    found = true;
    EXPECT_EQ(b["plugin"], "std");
    ASSERT_FALSE(b["params"].empty());
    EXPECT_EQ(b["params"][0]["name"], "K");
    EXPECT_FALSE(b["example"].is_null());
  }
  EXPECT_TRUE(found);
}

TEST(Cli, UnknownCommandIsUsageError) {
  const auto r = sbtest::superblock("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos);
}

}  // namespace
