// The FMU block on the Reference FMUs of the Modelica Association (../shared/reference-fmus,
// built for FMI 2 and FMI 3 by tests/fmi/fmus/reference_fmus.cmake): each in a small diagram, by
// co-simulation at the reference's communication step (to 1e-6 relative of <Model>_out.csv) and by
// model exchange with forward Euler at the step the reference outputs were made with (their own
// fixed-step Euler), with the tolerance stated per model. Skipped, saying so, when the folder is absent.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "superblock/testing.hpp"

namespace {

namespace sbt = superblock::testing;
using nlohmann::json;

std::filesystem::path fmuDir(int fmi) {
  return fmi == 2 ? SUPERBLOCK_REFERENCE_FMUS_FMI2_DIR : SUPERBLOCK_REFERENCE_FMUS_FMI3_DIR;
}
std::filesystem::path refDir() { return SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR; }

#define SKIP_WITHOUT_REFERENCE_FMUS()                                                                         \
  do {                                                                                                        \
    if (refDir().empty() || !std::filesystem::exists(refDir()))                                               \
      GTEST_SKIP() << "../shared/reference-fmus is absent next to the source tree: the Reference FMU tests " \
                      "are skipped";                                                                          \
  } while (0)

// <Model>_out.csv: a header of names, then rows; true/false read as 1/0, other text as NaN.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Csv readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Csv c;
  std::string line;
  std::getline(in, line);
  for (std::stringstream s(line); std::getline(s, line, ',');) c.names.push_back(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) {
      if (cell == "true") row.push_back(1.0);
      else if (cell == "false") row.push_back(0.0);
      else {
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        row.push_back(end && *end == '\0' && !cell.empty() ? v : std::nan(""));
      }
    }
    c.rows.push_back(std::move(row));
  }
  return c;
}

// A diagram with one FMU block `m` whose outputs `outputs` are logged under their names.
json fmuDiagram(const std::filesystem::path& fmu, const std::string& interface, const json& simulation,
                const std::vector<std::string>& outputs, const json& extra_params = json::object()) {
  json params = {{"path", fmu.string()}, {"interface", interface}};
  params.update(extra_params);
  json log = json::array();
  for (const std::string& o : outputs) log.push_back({{"signal", "m." + o}, {"name", o}});
  return {{"format", "superblock/1"},
          {"simulation", simulation},
          {"blocks", {{{"id", "m"}, {"type", "FMU"}, {"params", params}}}},
          {"connections", json::array()},
          {"log", log}};
}

struct Deviation {
  double worst = 0.0;  // max over rows of |ours - ref| / (|ref| + max |column|)
  std::size_t rows = 0;
};

// Ours against the reference at every reference row up to t_end, for the named columns: the
// relative error with the column's largest magnitude as a floor (values that pass 0).
Deviation compare(const sbt::Result& r, const Csv& ref, const std::vector<std::string>& columns, double t_end) {
  Deviation d;
  for (const std::string& name : columns) {
    const int c = ref.column(name);
    if (c < 0) throw std::runtime_error("no column " + name + " in the reference");
    double scale = 0.0;
    for (const auto& row : ref.rows) scale = std::max(scale, std::abs(row[c]));
    const sbt::Series s = r.series(name);
    for (const auto& row : ref.rows) {
      if (row[0] > t_end + 1e-9) break;
      const double ours = s.at(row[0]);
      const double err = std::abs(ours - row[c]) / (std::abs(row[c]) + std::max(scale, 1e-300));
      d.worst = std::max(d.worst, err);
      ++d.rows;
    }
  }
  return d;
}

struct Model {
  const char* name;
  std::vector<std::string> outputs;
  double cs_step;   // the reference's communication step
  double me_step;   // the FMU's own fixed Euler step (FIXED_SOLVER_STEP in its config.h)
  double me_tol;    // stated model-exchange tolerance (euler at me_step, logged at cs_step)
};

const std::vector<Model>& models() {
  static const std::vector<Model> m = {
      {"BouncingBall", {"h", "v"}, 0.01, 1e-3, 1e-12},
      {"Dahlquist", {"x"}, 0.1, 0.1, 1e-12},
      {"Stair", {"counter"}, 0.2, 0.2, 0.0},
      {"VanDerPol", {"x0", "x1"}, 0.01, 0.01, 1e-12},
  };
  return m;
}

void runCs(const Model& m, int fmi) {
  SCOPED_TRACE(std::string(m.name) + " FMI " + std::to_string(fmi) + " co-simulation");
  const Csv ref = readCsv(refDir() / m.name / (std::string(m.name) + "_out.csv"));
  const double t_end = ref.rows.back()[0];
  const json sim = {{"t_final", t_end}, {"step", m.cs_step}, {"solver", "euler"}};
  const sbt::Result r = sbt::run(fmuDiagram(fmuDir(fmi) / (std::string(m.name) + ".fmu"), "cs", sim, m.outputs));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  const Deviation d = compare(r, ref, m.outputs, t_end);
  EXPECT_EQ(d.rows, ref.rows.size() * m.outputs.size());
  EXPECT_LE(d.worst, 1e-6);
  EXPECT_EQ(r.metrics("m").at("steps").get<long>(), std::lround(t_end / m.cs_step));
}

void runMe(const Model& m, int fmi) {
  SCOPED_TRACE(std::string(m.name) + " FMI " + std::to_string(fmi) + " model exchange, euler");
  const Csv ref = readCsv(refDir() / m.name / (std::string(m.name) + "_out.csv"));
  const double t_end = ref.rows.back()[0];
  const json sim = {{"t_final", t_end}, {"step", m.me_step}, {"solver", "euler"}, {"log_interval", m.cs_step}};
  const sbt::Result r = sbt::run(fmuDiagram(fmuDir(fmi) / (std::string(m.name) + ".fmu"), "me", sim, m.outputs));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  const Deviation d = compare(r, ref, m.outputs, t_end);
  EXPECT_EQ(d.rows, ref.rows.size() * m.outputs.size());
  EXPECT_LE(d.worst, m.me_tol);
  std::printf("[ measured ] %s FMI %d me euler h=%g: worst deviation %.3g over %zu values\n", m.name, fmi, m.me_step,
              d.worst, d.rows);
}

class ReferenceFmu : public ::testing::TestWithParam<int> {};

TEST_P(ReferenceFmu, CoSimulationMatchesTheReferenceOutputs) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  for (const Model& m : models()) runCs(m, GetParam());
}

TEST_P(ReferenceFmu, ModelExchangeWithEulerMatchesTheReferenceOutputs) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  for (const Model& m : models()) runMe(m, GetParam());
}

// Dahlquist x' = -k x, x(0) = 1, k = 1: with dopri5 the FMU's state follows exp(-t).
TEST_P(ReferenceFmu, ModelExchangeDahlquistWithDopri5IsExponential) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  const json sim = {{"t_final", 5.0}, {"step", 0.1}, {"solver", "dopri5"}, {"rtol", 1e-10}, {"atol", 1e-12}};
  const sbt::Result r = sbt::run(fmuDiagram(fmuDir(GetParam()) / "Dahlquist.fmu", "me", sim, {"x"}));
  ASSERT_TRUE(r.complete());
  for (double t : {0.5, 1.0, 2.5, 5.0}) EXPECT_NEAR(r.at("x", t), std::exp(-t), 1e-8 * std::exp(-t)) << t;
}

// BouncingBall by model exchange with dopri5: the impacts are located zero crossings of the FMU's
// event indicator h; the first at sqrt(2 h0 / g), after it v = -e v(impact), and the next apex is
// e^2 h0 (h0 = 1, g = 9.81, e = 0.7 by default; e = 0.8 here through `parameters`).
TEST_P(ReferenceFmu, ModelExchangeBouncingBallWithDopri5LocatesTheImpacts) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  const double g = 9.81, e = 0.8, t1 = std::sqrt(2.0 / g);
  const json sim = {{"t_final", 1.2}, {"step", 1e-3}, {"solver", "dopri5"}, {"rtol", 1e-10}, {"atol", 1e-12}};
  const sbt::Result r = sbt::run(
      fmuDiagram(fmuDir(GetParam()) / "BouncingBall.fmu", "me", sim, {"h", "v"}, {{"parameters", {{"e", e}}}}));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  EXPECT_NEAR(r.series("h").window(t1 + 0.01, 1.2).max(), e * e, 1e-6);
  const double t = 0.5;  // after the first impact: v = e g t1 - g (t - t1)
  EXPECT_NEAR(r.at("v", t), e * g * t1 - g * (t - t1), 1e-8);
  EXPECT_NEAR(r.at("h", t), e * g * t1 * (t - t1) - 0.5 * g * (t - t1) * (t - t1), 1e-8);
  EXPECT_GE(r.metrics("m").at("fmu_events").get<long>(), 1);
  bool found = false;
  for (const auto& ev : r.raw().events)
    if (ev.kind == superblock::EventKind::ZeroCrossing && std::abs(ev.t - t1) < 1e-8) found = true;
  EXPECT_TRUE(found) << "no zero crossing located at t1 = " << t1;
}

// Stair by model exchange with dopri5: the FMU's next event times are time events the run lands
// on exactly; the counter is k + 1 from t = k on.
TEST_P(ReferenceFmu, ModelExchangeStairTimeEvents) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  const json sim = {{"t_final", 5.5}, {"step", 0.25}, {"solver", "dopri5"}};
  const sbt::Result r = sbt::run(fmuDiagram(fmuDir(GetParam()) / "Stair.fmu", "me", sim, {"counter"}));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  for (double t : {0.0, 0.75, 1.0, 1.25, 2.0, 4.75, 5.0, 5.5}) EXPECT_EQ(r.at("counter", t), std::floor(t) + 1.0) << t;
  EXPECT_EQ(r.metrics("m").at("fmu_events").get<long>(), 5);
}

// Feedthrough: every numeric input passes to its output in the same step (direct feedthrough:
// the outputs follow the inputs at every communication point, and the csv's all-zero run).
TEST_P(ReferenceFmu, FeedthroughPassesInputsThrough) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  const int fmi = GetParam();
  const std::vector<std::pair<std::string, std::string>> pairs =
      fmi == 2 ? std::vector<std::pair<std::string, std::string>>{{"Float64_continuous_input", "Float64_continuous_output"},
                                                                  {"Float64_discrete_input", "Float64_discrete_output"},
                                                                  {"Int32_input", "Int32_output"},
                                                                  {"Boolean_input", "Boolean_output"}}
               : std::vector<std::pair<std::string, std::string>>{{"Float64_continuous_input", "Float64_continuous_output"},
                                                                  {"Float32_continuous_input", "Float32_continuous_output"},
                                                                  {"Int8_input", "Int8_output"},
                                                                  {"UInt16_input", "UInt16_output"},
                                                                  {"Int32_input", "Int32_output"},
                                                                  {"Int64_input", "Int64_output"},
                                                                  {"Boolean_input", "Boolean_output"}};
  for (const char* iface : {"cs", "me"}) {
    SCOPED_TRACE(iface);
    json d = fmuDiagram(fmuDir(fmi) / "Feedthrough.fmu", iface, {{"t_final", 1.0}, {"step", 0.1}, {"solver", "euler"}}, {});
    // Every input is connected: the pairs' to ramps, the others to a constant 1.
    const sbt::Bench bench("FMU", {{"path", (fmuDir(fmi) / "Feedthrough.fmu").string()}, {"interface", iface}});
    for (const auto& port : bench.inputs()) {
      bool paired = false;
      for (const auto& pr : pairs) paired = paired || pr.first == port.name;
      if (paired) continue;
      d["blocks"].push_back({{"id", "c_" + port.name}, {"type", "Constant"}, {"params", {{"value", 1.0}}}});
      d["connections"].push_back(json::array({"c_" + port.name + ".y", "m." + port.name}));
    }
    int k = 0;
    for (const auto& [in, out] : pairs) {
      // A ramp 0, 1, 2, ... sampled at the step (rounded to nearest going into the integers).
      d["blocks"].push_back({{"id", "s" + std::to_string(k)}, {"type", "Ramp"}, {"params", {{"slope", 10.0}}}, {"sample_time", 0.1}});
      d["connections"].push_back(json::array({"s" + std::to_string(k) + ".y", "m." + in}));
      d["log"].push_back({{"signal", "m." + out}, {"name", out}});
      ++k;
    }
    const sbt::Result r = sbt::run(d);
    ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
    for (const auto& [in, out] : pairs) {
      for (int n = 0; n <= 10; ++n) {
        const double t = n * 0.1, u = 10.0 * t, y = r.at(out, t);
        if (out.starts_with("Float64")) EXPECT_DOUBLE_EQ(y, u) << out << " at " << t;
        else if (out.starts_with("Float32")) EXPECT_FLOAT_EQ(static_cast<float>(y), static_cast<float>(u)) << out << " at " << t;
        else if (out.starts_with("Boolean")) EXPECT_EQ(y, u != 0.0 ? 1.0 : 0.0) << out << " at " << t;
        else EXPECT_EQ(y, std::nearbyint(u)) << out << " at " << t;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi, ReferenceFmu, ::testing::Values(2, 3), [](const auto& info) {
  return "Fmi" + std::to_string(info.param);
});

}  // namespace

namespace {

namespace sbt = superblock::testing;
using nlohmann::json;

// Roberts (FMI 3 only), stiff: by model exchange with cvode_bdf its two states and the algebraic
// y3 = 1 - y1 - y2 reach the classical values at t = 40 (Hairer & Wanner: y1 = 0.7158271,
// y2 = 9.185535e-6, y3 = 0.2841637).
TEST(ReferenceFmuFmi3, RobertsWithCvodeBdf) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  const json sim = {{"t_final", 40.0}, {"step", 1.0}, {"solver", "cvode_bdf"}, {"rtol", 1e-8}, {"atol", 1e-12}};
  const sbt::Result r = sbt::run(fmuDiagram(fmuDir(3) / "Roberts.fmu", "me", sim, {"y1", "y2", "y3"}));
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  EXPECT_NEAR(r.at("y1", 40.0), 0.7158271, 1e-6);
  EXPECT_NEAR(r.at("y2", 40.0), 9.185535e-6, 1e-10);
  EXPECT_NEAR(r.at("y3", 40.0), 0.2841637, 1e-6);
  for (double t : {1.0, 10.0, 40.0}) EXPECT_NEAR(r.at("y1", t) + r.at("y2", t) + r.at("y3", t), 1.0, 1e-12) << t;
}

// Clocks has only scheduled execution, which the FMU block does not support: a located error.
TEST(ReferenceFmuFmi3, ClocksIsRefusedWithAReason) {
  SKIP_WITHOUT_REFERENCE_FMUS();
  const json d = fmuDiagram(fmuDir(3) / "Clocks.fmu", "auto", {{"t_final", 1.0}, {"step", 0.1}}, {});
  const superblock::Error e = sbt::errorOf([&] { sbt::run(d); }, superblock::ErrorCode::Fmu);
  EXPECT_NE(std::string(e.what()).find("Clocks.fmu"), std::string::npos) << e.what();
}

}  // namespace
