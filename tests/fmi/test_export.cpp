// superblock export-fmu: the FMU of tests/fmi/export/plant.json, driven by export_driver (a
// master linked with nothing of Superblock, run with an empty environment but PATH), gives at
// every communication point the same outputs, bit for bit, as `superblock run` of
// plant_run.json, where the same diagram is fed by sources sampled at the communication step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "superblock/fmi/archive.hpp"

namespace fs = std::filesystem;
using superblock::fmi::ModelDescription;

namespace {

const fs::path kData = fs::path(SUPERBLOCK_SOURCE_DIR) / "tests/fmi/export";
constexpr double kStep = 0.05;  // communication step: 5 base steps of 0.01 s
constexpr int kSteps = 40;      // to t_final = 2 s

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// The FMU of plant.json per FMI version, exported once for all the tests (ctest runs each in its
// own process: the file is kept and exported again when older than the CLI, the runtime or the
// diagram). An export zips some 130 MB of libraries: seconds.
fs::path exportDiagram(const std::string& diagram, const std::string& name, int fmi) {
  const fs::path dir = fs::path(SUPERBLOCK_BINARY_DIR) / "tests/fmi/exported";
  const fs::path fmu = dir / (name + ".fmu");
  std::error_code ec;
  const auto time = [&](const fs::path& p) { return fs::last_write_time(p, ec); };
  const fs::path runtime = fs::path(SUPERBLOCK_BINARY_DIR) / "lib/libsuperblock_fmu_runtime.so";
  if (fs::exists(fmu) && time(fmu) > time(SUPERBLOCK_CLI) && time(fmu) > time(runtime) &&
      time(fmu) > time(kData / diagram))
    return fmu;
  fs::create_directories(dir);
  const sbtest::Outcome o = sbtest::superblock("export-fmu " + q(kData / diagram) + " --out " + q(fmu) +
                                               " --fmi " + std::to_string(fmi) + " --quiet");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return fmu;
}
fs::path exportPlant(int fmi) { return exportDiagram("plant.json", "plant" + std::to_string(fmi), fmi); }

struct Driven {
  std::vector<std::vector<double>> out;  // per communication point: t, then the outputs
  std::vector<std::string> loaded, logs, status;
  std::string text;
};

double bits(const std::string& hex) { return std::strtod(hex.c_str(), nullptr); }

Driven drive(const std::string& plan_text, const std::string& name) {
  const fs::path plan = sbtest::scratchDir("driver_" + name) / "plan.txt";
  sbtest::writeText(plan, plan_text);
  const sbtest::Outcome o = sbtest::shell("env -i PATH=/usr/bin:/bin " + q(EXPORT_DRIVER) + " " + q(plan));
  Driven d;
  d.text = o.output;
  std::istringstream in(o.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string key;
    l >> key;
    if (key == "out") {
      std::vector<double> row;
      std::string v;
      while (l >> v) row.push_back(bits(v));
      d.out.push_back(row);
    } else if (key == "loaded") {
      d.loaded.push_back(line.substr(7));
    } else if (key == "log") {
      d.logs.push_back(line);
    } else if (key == "status") {
      d.status.push_back(line);
    }
  }
  return d;
}

int vrOf(const ModelDescription& md, const std::string& name) {
  const int i = md.find(name);
  EXPECT_GE(i, 0) << "no variable " << name;
  return i < 0 ? -1 : static_cast<int>(md.variables[static_cast<std::size_t>(i)].vr);
}

// The plan's header: binary, resources, token, experiment.
std::string header(const superblock::fmi::UnpackedFmu& u, int fmi) {
  const auto& cs = u.description.co_simulation;
  std::ostringstream s;
  s << "fmi " << fmi << "\nbinary " << u.binary(cs).string() << "\nresources " << u.resources().string()
    << (fmi == 3 ? "/" : "") << "\ntoken " << u.description.instantiation_token << "\nstep " << kStep
    << "\nsteps " << kSteps << "\nstop 2\n";
  return s.str();
}

// Inputs and outputs in the order r, u (2) / y, w (2), by FMI version.
std::string ports(const ModelDescription& md, int fmi) {
  std::ostringstream s;
  if (fmi == 3) {
    s << "inputs " << vrOf(md, "r") << ":1 " << vrOf(md, "u") << ":2\n";
    s << "outputs " << vrOf(md, "y") << ":1 " << vrOf(md, "w") << ":2\n";
  } else {
    s << "inputs " << vrOf(md, "r") << ":1 " << vrOf(md, "u[1]") << ":1 " << vrOf(md, "u[2]") << ":1\n";
    s << "outputs " << vrOf(md, "y") << ":1 " << vrOf(md, "w[1]") << ":1 " << vrOf(md, "w[2]") << ":1\n";
  }
  return s.str();
}

void expectSameAsRun(int fmi, const std::string& set_k) {
  SCOPED_TRACE("FMI " + std::to_string(fmi) + (set_k.empty() ? "" : ", k = " + set_k));
  // The reference: superblock run, the sources sampled every 0.05 s.
  const fs::path out = sbtest::scratchDir("export_run_" + std::to_string(fmi) + set_k);
  const sbtest::Outcome r = sbtest::superblock("run " + q(kData / "plant_run.json") + " --out " + q(out) + " --quiet" +
                                               (set_k.empty() ? "" : " --set k=" + set_k));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const sbtest::Csv csv = sbtest::readCsv(out / "signals.csv");
  const std::vector<int> in_cols = {csv.column("r"), csv.column("u[0]"), csv.column("u[1]")};
  const std::vector<int> out_cols = {csv.column("y"), csv.column("w[0]"), csv.column("w[1]")};
  for (int c : in_cols) ASSERT_GE(c, 0);
  for (int c : out_cols) ASSERT_GE(c, 0);
  ASSERT_EQ(csv.rows.size(), 201u);

  const fs::path fmu = exportPlant(fmi);
  const superblock::fmi::UnpackedFmu u = superblock::fmi::openFmu(fmu);
  std::string plan = header(u, fmi) + ports(u.description, fmi);
  if (!set_k.empty()) plan += "param " + std::to_string(vrOf(u.description, "k")) + " " + set_k + "\n";
  for (int k = 0; k <= kSteps; ++k) {
    const auto& row = csv.rows[static_cast<std::size_t>(5 * k)];
    char b[200];
    std::snprintf(b, sizeof b, "row %a %a %a\n", row[in_cols[0]], row[in_cols[1]], row[in_cols[2]]);
    plan += b;
  }
  const Driven d = drive(plan, "plant" + std::to_string(fmi) + set_k);
  ASSERT_TRUE(d.status.empty()) << d.text;
  ASSERT_EQ(d.out.size(), static_cast<std::size_t>(kSteps + 1)) << d.text;
  int compared = 0;
  for (int k = 0; k <= kSteps; ++k) {
    const auto& row = csv.rows[static_cast<std::size_t>(5 * k)];
    const auto& got = d.out[static_cast<std::size_t>(k)];
    ASSERT_EQ(got.size(), 4u);
    EXPECT_NEAR(got[0], row[0], 1e-12) << "communication point " << k;
    for (int j = 0; j < 3; ++j) {
      const double want = row[out_cols[static_cast<std::size_t>(j)]];
      EXPECT_EQ(std::memcmp(&got[static_cast<std::size_t>(j + 1)], &want, sizeof want), 0)
          << "t = " << row[0] << ", output " << j << ": FMU " << got[static_cast<std::size_t>(j + 1)] << ", run " << want;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3 * (kSteps + 1));
  // Not a trivial signal: the lag has moved and w follows u with the gain.
  EXPECT_GT(std::abs(d.out.back()[1]), 0.05);
  const double gain = set_k.empty() ? 2.0 : std::stod(set_k);
  const auto& last = csv.rows.back();
  EXPECT_DOUBLE_EQ(d.out.back()[2], gain * last[in_cols[1]]);

  // The engine and Qt came from the FMU's own folder, not from the build or the system.
  const fs::path bundle = u.binary(u.description.co_simulation).parent_path();
  int from_bundle = 0;
  for (const std::string& p : d.loaded) {
    if (p.find("libQt6Core.so") != std::string::npos || p.find("libsuperblock.so") != std::string::npos ||
        p.find("libsuperblock_fmu_runtime.so") != std::string::npos) {
      EXPECT_EQ(p.rfind(bundle.string(), 0), 0u) << p << " was not loaded from the FMU (" << bundle << ")";
      ++from_bundle;
    }
  }
  EXPECT_EQ(from_bundle, 3) << d.text;
}

}  // namespace

TEST(ExportFmu, Fmi3OutputsAreTheRunsBitForBit) { expectSameAsRun(3, ""); }
TEST(ExportFmu, Fmi2OutputsAreTheRunsBitForBit) { expectSameAsRun(2, ""); }
// A parameter set through the FMU is the run's --set.
TEST(ExportFmu, Fmi3ParameterIsTheRunsSet) { expectSameAsRun(3, "3.5"); }

TEST(ExportFmu, ModelDescriptionListsPortsAndParameters) {
  const superblock::fmi::UnpackedFmu u3 = superblock::fmi::openFmu(exportPlant(3));
  const ModelDescription& md = u3.description;
  EXPECT_EQ(md.version, superblock::fmi::Version::Fmi3);
  EXPECT_TRUE(md.co_simulation.present);
  EXPECT_FALSE(md.model_exchange.present);
  EXPECT_EQ(md.co_simulation.model_identifier, "plant3");
  ASSERT_TRUE(md.default_experiment.step_size && md.default_experiment.stop_time);
  EXPECT_EQ(*md.default_experiment.step_size, 0.01);
  EXPECT_EQ(*md.default_experiment.stop_time, 2.0);
  const auto& u = md.variables.at(static_cast<std::size_t>(md.find("u")));
  EXPECT_EQ(u.causality, superblock::fmi::Causality::Input);
  ASSERT_EQ(u.dimensions.size(), 1u);
  EXPECT_EQ(u.dimensions[0], 2u);
  const auto& tau = md.variables.at(static_cast<std::size_t>(md.find("tau")));
  EXPECT_EQ(tau.causality, superblock::fmi::Causality::Parameter);
  EXPECT_EQ(tau.variability, superblock::fmi::Variability::Fixed);
  EXPECT_EQ(tau.unit, "s");
  EXPECT_EQ(tau.description, "time constant of the lag");
  ASSERT_EQ(tau.start.size(), 1u);
  EXPECT_EQ(std::stod(tau.start[0]), 0.5);
  EXPECT_EQ(md.find("label"), -1) << "a string variable is not a parameter";
  ASSERT_EQ(md.outputs.size(), 2u);
  // Structural feedthrough: y (the lag's state) depends on no input, w = k u on u alone.
  for (const superblock::fmi::Unknown& o : md.outputs) {
    ASSERT_TRUE(o.dependencies.has_value());
    const std::string& name = md.variables[o.variable].name;
    if (name == "y") EXPECT_TRUE(o.dependencies->empty());
    if (name == "w") {
      ASSERT_EQ(o.dependencies->size(), 1u);
      EXPECT_EQ(md.variables[o.dependencies->at(0)].name, "u");
    }
  }
  // The diagram travels in resources/.
  EXPECT_TRUE(fs::is_regular_file(u3.resources() / "diagram" / "plant.json"));

  const superblock::fmi::UnpackedFmu u2 = superblock::fmi::openFmu(exportPlant(2));
  EXPECT_EQ(u2.description.version, superblock::fmi::Version::Fmi2);
  for (const char* name : {"r", "u[1]", "u[2]", "y", "w[1]", "w[2]", "tau", "k"})
    EXPECT_GE(u2.description.find(name), 0) << name;
  EXPECT_EQ(u2.description.find("u"), -1);
}

// A communication step that is not a multiple of the base step is an error status with a message.
TEST(ExportFmu, StepNotAMultipleOfTheBaseStepIsAnError) {
  for (int fmi : {3, 2}) {
    const superblock::fmi::UnpackedFmu u = superblock::fmi::openFmu(exportPlant(fmi));
    const std::string plan = header(u, fmi) + ports(u.description, fmi) + "bad_step 0.033\nrow 0 0 0\n";
    const Driven d = drive(plan, "bad" + std::to_string(fmi));
    ASSERT_EQ(d.status.size(), 1u) << d.text;
    EXPECT_EQ(d.status[0], "status bad_step 3") << d.text;  // fmi2Error = fmi3Error = 3
    bool said = false;
    for (const std::string& l : d.logs) said = said || l.find("not a positive integer multiple of the diagram's base step 0.01") != std::string::npos;
    EXPECT_TRUE(said) << d.text;
  }
}

TEST(ExportFmu, CommandLineErrorsExitTwo) {
  const fs::path dir = sbtest::scratchDir("export_cli");
  sbtest::Outcome o = sbtest::superblock("export-fmu " + q(kData / "plant.json"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--out"), std::string::npos) << o.output;
  o = sbtest::superblock("export-fmu " + q(kData / "plant.json") + " --out " + q(dir / "x.fmu") + " --fmi 4");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--fmi expects 3 or 2"), std::string::npos) << o.output;
  o = sbtest::superblock("export-fmu " + q(kData / "plant.json") + " --out " + q(dir / "x.zip"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  o = sbtest::superblock("export-fmu " + q(kData / "plant.json") + " --out " + q(dir / "x.fmu") + " --set nope=1");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("nope"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir / "x.fmu"));
}

// Exported and imported back: the FMU block (plugins/fmi) running the exported FMU at the
// communication step gives the run's signals at every communication point, bit for bit.
void expectRoundTrip(int fmi) {
  SCOPED_TRACE("FMI " + std::to_string(fmi));
  const fs::path ref = sbtest::scratchDir("roundtrip_ref" + std::to_string(fmi));
  ASSERT_EQ(sbtest::superblock("run " + q(kData / "plant_run.json") + " --out " + q(ref) + " --quiet").exit_code, 0);
  const fs::path dir = sbtest::scratchDir("roundtrip" + std::to_string(fmi));
  const std::string fmu = exportPlant(fmi).string();
  nlohmann::json d = nlohmann::json::parse(R"({
    "format": "superblock/1", "name": "roundtrip",
    "simulation": {"t_final": 2.0, "step": 0.01, "solver": "rk4"},
    "blocks": [
      {"id": "src_r", "type": "Sine", "params": {"amplitude": 1.0, "frequency": 3.0}, "sample_time": 0.05},
      {"id": "src_u", "type": "Sine", "params": {"amplitude": [1.0, 0.5], "frequency": [5.0, 2.0], "bias": [0.25, -1.0]}, "sample_time": 0.05}
    ],
    "connections": [["src_r.y", "p.r"]],
    "log": [{"signal": "p.y", "name": "y"}]})");
  d["blocks"].push_back({{"id", "p"}, {"type", "FMU"}, {"params", {{"path", fmu}, {"interface", "cs"}, {"step", 0.05}, {"parameters", {{"k", 2.0}}}}}});
  if (fmi == 3) {
    d["connections"].push_back({"src_u.y", "p.u"});
    d["log"].push_back({{"signal", "p.w"}, {"name", "w"}});
  } else {  // FMI 2: u[1], u[2] are scalar ports u_1_, u_2_
    d["blocks"].push_back({{"id", "split"}, {"type", "Demux"}, {"params", {{"widths", {1, 1}}}}});
    d["connections"].push_back({"src_u.y", "split.u"});
    d["connections"].push_back({"split.y1", "p.u_1_"});
    d["connections"].push_back({"split.y2", "p.u_2_"});
    d["log"].push_back({{"signal", "p.w_1_"}, {"name", "w[0]"}});
    d["log"].push_back({{"signal", "p.w_2_"}, {"name", "w[1]"}});
  }
  sbtest::writeText(dir / "roundtrip.json", d.dump(2));
  const sbtest::Outcome o = sbtest::superblock("run " + q(dir / "roundtrip.json") + " --out " + q(dir / "out") + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const sbtest::Csv a = sbtest::readCsv(ref / "signals.csv"), b = sbtest::readCsv(dir / "out" / "signals.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  int compared = 0;
  for (const char* name : {"y", "w[0]", "w[1]"}) {
    const int ca = a.column(name), cb = b.column(name);
    ASSERT_GE(ca, 0) << name;
    ASSERT_GE(cb, 0) << name << " in " << o.output;
    for (std::size_t k = 0; k < a.rows.size(); k += 5) {
      EXPECT_EQ(b.rows[k][static_cast<std::size_t>(cb)], a.rows[k][static_cast<std::size_t>(ca)]) << name << " at t = " << a.rows[k][0];
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3 * 41);
}

TEST(ExportFmu, Fmi3RoundTripThroughTheFmuBlock) { expectRoundTrip(3); }
TEST(ExportFmu, Fmi2RoundTripThroughTheFmuBlock) { expectRoundTrip(2); }

// The thesis A/C (tests/fmi/export/ac_export.json: diagrams/thesis/ac.json without the surface-rate
// output) exported, and imported back in place of the A/C superblock of the closed loop. Its
// outputs are held over each 1 ms communication step where the native loop's continuous sensor
// filters see every rk4 stage: the responses agree to the stated tolerance, not bit for bit.
struct Deviation {
  double gamma = 0.0, q = 0.0;  // max |fmu - native| of the response, deg and deg/s
};
Deviation closedLoop(const std::string& set) {
  const fs::path dir = sbtest::scratchDir("ac_loop" + set);
  const fs::path thesis = fs::path(SUPERBLOCK_SOURCE_DIR) / "diagrams/thesis";
  fs::copy(thesis, dir / "thesis", fs::copy_options::recursive);
  std::ifstream in(thesis / "closed_loop.json");
  nlohmann::json d = nlohmann::json::parse(in);
  for (auto& b : d["blocks"])
    if (b["id"] == "ac")
      b = {{"id", "ac"}, {"type", "FMU"},
           {"params", {{"path", exportDiagram("ac_export.json", "ac", 3).string()}, {"interface", "cs"},
                       {"parameters", {{"change_time", "change_time"}, {"ramp_time", "ramp_time"}}}}}};
  nlohmann::json logs = nlohmann::json::array();
  for (const auto& l : d["log"])
    if (l["signal"] != "ac.surface_rates") logs.push_back(l);
  d["log"] = logs;
  sbtest::writeText(dir / "thesis" / "closed_loop_fmu.json", d.dump(1));
  const std::string extra = set.empty() ? "" : " --set " + set;
  const sbtest::Outcome a = sbtest::superblock("run " + q(thesis / "closed_loop.json") + " --out " + q(dir / "native") + " --quiet" + extra);
  const sbtest::Outcome b = sbtest::superblock("run " + q(dir / "thesis" / "closed_loop_fmu.json") + " --out " + q(dir / "fmu") + " --quiet" + extra);
  EXPECT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(b.exit_code, 0) << b.output;
  const sbtest::Csv x = sbtest::readCsv(dir / "native" / "signals.csv"), y = sbtest::readCsv(dir / "fmu" / "signals.csv");
  EXPECT_EQ(x.rows.size(), 1001u);
  EXPECT_EQ(x.rows.size(), y.rows.size());
  Deviation dev;
  const int g1 = x.column("response[0]"), g2 = y.column("response[0]"), q1 = x.column("response[1]"), q2 = y.column("response[1]");
  EXPECT_TRUE(g1 >= 0 && g2 >= 0 && q1 >= 0 && q2 >= 0);
  if (g1 < 0 || g2 < 0 || q1 < 0 || q2 < 0) return {1e9, 1e9};
  double peak = 0.0;
  for (std::size_t k = 0; k < std::min(x.rows.size(), y.rows.size()); ++k) {
    dev.gamma = std::max(dev.gamma, std::abs(x.rows[k][g1] - y.rows[k][g2]));
    dev.q = std::max(dev.q, std::abs(x.rows[k][q1] - y.rows[k][q2]));
    peak = std::max(peak, std::abs(x.rows[k][g1]));
  }
  EXPECT_GT(peak, 1.0) << "the manoeuvre moves the flight path by degrees";
  // The model-following criterion of the thesis (P-INDX) holds with the FMU in the loop too.
  const nlohmann::json run = sbtest::readJson(dir / "fmu" / "run.json");
  EXPECT_EQ(run["metrics"]["pindx/pindx"]["met"], nlohmann::json::array({true, true})) << run["metrics"].dump();
  EXPECT_EQ(run["metrics"]["ac"]["steps"], 10000) << "one doStep per 1 ms base step";
  return dev;
}

// Fixed-gain law (adaptive = 0): measured 0.0016 deg and 0.011 deg/s (0.04 % and 0.2 % of the
// responses' peaks); the bounds leave a factor of about 2.
TEST(ExportFmu, ThesisAcReimportedFixedGainClosedLoop) {
  const Deviation d = closedLoop("adaptive=0");
  EXPECT_LT(d.gamma, 3e-3);
  EXPECT_LT(d.q, 2e-2);
}
// Adaptive law (ADAPT2 identifies H from the responses and amplifies the difference): measured
// 0.0019 deg and 0.025 deg/s.
TEST(ExportFmu, ThesisAcReimportedAdaptiveClosedLoop) {
  const Deviation d = closedLoop("");
  EXPECT_LT(d.gamma, 4e-3);
  EXPECT_LT(d.q, 5e-2);
}
