// superblock fmu info: the project's test FMU Lag (tests/fmi/fmus/fmi{2,3}.xml.in: the values
// asserted are written there) and, when ../shared/reference-fmus is present, the built Reference
// FMU BouncingBall (values from its FMI3.xml); usage and invalid-input errors exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "test_fmus.hpp"

namespace {

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// Runs the CLI with a private cache folder of this test; stdout and stderr apart.
Outcome cli(const std::string& args) {
  const std::string cache = std::string(SUPERBLOCK_BINARY_DIR) + "/test-scratch/fmu_info_cache";
  const std::string err_file = std::string(SUPERBLOCK_BINARY_DIR) + "/test-scratch/fmu_info_" +
                               std::to_string(::getpid()) + ".err";
  std::system(("mkdir -p " + std::string(SUPERBLOCK_BINARY_DIR) + "/test-scratch").c_str());
  const std::string command =
      "SUPERBLOCK_CACHE_DIR='" + cache + "' '" + std::string(SUPERBLOCK_CLI) + "' " + args + " 2>'" + err_file + "'";
  Outcome o;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return o;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) o.out.append(buf, n);
  const int status = ::pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  o.err.assign(std::istreambuf_iterator<char>(in), {});
  std::remove(err_file.c_str());
  return o;
}

const nlohmann::json* variable(const nlohmann::json& info, const std::string& name) {
  for (const auto& v : info["variables"])
    if (v["name"] == name) return &v;
  return nullptr;
}

TEST(FmuInfo, JsonOfTheTestFmu) {
  for (int fmi : {2, 3}) {
    const Outcome o = cli("fmu info '" + sbtest::fmus::testFmu(fmi, "Lag").string() + "' --json");
    ASSERT_EQ(o.exit_code, 0) << o.err;
    const nlohmann::json info = nlohmann::json::parse(o.out);
    EXPECT_EQ(info["fmiVersion"], fmi == 2 ? "2.0" : "3.0");
    EXPECT_EQ(info["modelName"], "Lag");
    EXPECT_EQ(info["platforms"], nlohmann::json::array({fmi == 2 ? "linux64" : "x86_64-linux"}));
    EXPECT_EQ(info["interfaces"]["modelExchange"]["modelIdentifier"], "Lag");
    EXPECT_EQ(info["interfaces"]["coSimulation"]["canHandleVariableCommunicationStepSize"], true);
    EXPECT_EQ(info["interfaces"]["coSimulation"]["canBeInstantiatedOnlyOncePerProcess"], false);
    EXPECT_EQ(info["continuousStates"], 1);
    EXPECT_EQ(info["eventIndicators"], 1);
    EXPECT_EQ(info["defaultExperiment"]["stopTime"], 3.0);
    EXPECT_EQ(info["defaultExperiment"]["stepSize"], 0.1);
    EXPECT_EQ(info["sha256"].get<std::string>().size(), 64u);
    const nlohmann::json* tau = variable(info, "tau");
    ASSERT_NE(tau, nullptr);
    EXPECT_EQ((*tau)["causality"], "parameter");
    EXPECT_EQ((*tau)["variability"], "fixed");
    EXPECT_EQ((*tau)["start"], "1");
    EXPECT_EQ((*tau)["unit"], "s");
    EXPECT_FALSE(tau->contains("port"));  // parameters are not ports
    const nlohmann::json* w = variable(info, "w");
    ASSERT_NE(w, nullptr);
    EXPECT_EQ((*w)["port"], "w");
    EXPECT_EQ((*w)["causality"], "output");
    const nlohmann::json* count = variable(info, "count");
    ASSERT_NE(count, nullptr);
    EXPECT_EQ((*count)["type"], "Int32");
    EXPECT_EQ((*count)["variability"], "discrete");
    const nlohmann::json* dx = variable(info, "der(x)");
    ASSERT_NE(dx, nullptr);
    EXPECT_EQ((*dx)["derivativeOf"], "x");
  }
}

TEST(FmuInfo, TextOfTheTestFmu) {
  const Outcome o = cli("fmu info '" + sbtest::fmus::testFmu(3, "Lag").string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("FMI Version         3.0"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("FMI Type            Model Exchange, Co-Simulation"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("Continuous States   1"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("Step Size           0.1\n"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("tau "), std::string::npos) << o.out;
}

TEST(FmuInfo, ReferenceBouncingBall) {
  SUPERBLOCK_SKIP_WITHOUT_REFERENCE_FMUS();
  const Outcome o = cli("fmu info '" + sbtest::fmus::referenceFmu(3, "BouncingBall").string() + "' --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json info = nlohmann::json::parse(o.out);
  EXPECT_EQ(info["modelName"], "BouncingBall");
  EXPECT_EQ(info["instantiationToken"], "{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}");
  EXPECT_EQ(info["interfaces"]["coSimulation"]["hasEventMode"], true);
  EXPECT_EQ(info["continuousStates"], 2);
  EXPECT_EQ(info["eventIndicators"], 1);
  EXPECT_EQ(info["variables"].size(), 8u);
  const nlohmann::json* g = variable(info, "g");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ((*g)["start"], "-9.81");
  EXPECT_EQ((*g)["unit"], "m/s2");
  const nlohmann::json* h = variable(info, "h");
  ASSERT_NE(h, nullptr);
  EXPECT_EQ((*h)["port"], "h");
  bool linux_binary = false;
  for (const auto& p : info["platforms"]) linux_binary = linux_binary || p == "x86_64-linux";
  EXPECT_TRUE(linux_binary) << info["platforms"];
}

TEST(FmuInfo, Errors) {
  const std::string junk = std::string(SUPERBLOCK_BINARY_DIR) + "/test-scratch/fmu_info_junk.fmu";
  std::system(("mkdir -p " + std::string(SUPERBLOCK_BINARY_DIR) + "/test-scratch").c_str());
  std::ofstream(junk) << "not a zip";
  Outcome o = cli("fmu info '" + junk + "'");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "superblock: error: " + junk + ": not a valid zip archive (Not a zip archive)\n");
  o = cli("fmu info /no/such.fmu");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/no/such.fmu: cannot open the FMU"), std::string::npos) << o.err;
  o = cli("fmu");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("usage: superblock fmu info FILE.fmu"), std::string::npos) << o.err;
  o = cli("fmu inf x.fmu");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("unknown fmu subcommand 'inf'; did you mean 'info'?"), std::string::npos) << o.err;
  o = cli("fmu info");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("fmu info takes one FILE.fmu"), std::string::npos) << o.err;
}

}  // namespace
