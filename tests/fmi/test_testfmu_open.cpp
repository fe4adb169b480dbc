// The test FMUs through superblock_fmi (openFmu, parseModelDescription): what each model
// description says matches what its binary does (value references, types, start values, token,
// structure). And the Reference FMUs (../shared/reference-fmus; skipped, saying so, when absent)
// driven as co-simulation through our FMI headers, against their shipped <Model>_out.csv.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "superblock/fmi/archive.hpp"
#include "superblock/fmi/fmi2.h"
#include "superblock/fmi/fmi3.h"
#include "superblock/fmi/model_description.hpp"
#include "test_fmus.hpp"

namespace fs = std::filesystem;
namespace fmi = superblock::fmi;

namespace {

struct Dl {
  void* h;
  explicit Dl(const fs::path& so) : h(dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!h) ADD_FAILURE() << "dlopen " << so << ": " << dlerror();
  }
  ~Dl() {
    if (h) dlclose(h);
  }
  template <class F>
  F* fn(const char* name) const {
    auto* f = h ? reinterpret_cast<F*>(dlsym(h, name)) : nullptr;
    if (!f) ADD_FAILURE() << "missing " << name;
    return f;
  }
};

void quiet3(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String) {}
void quiet2(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}

// One running co-simulation instance of either version, values read as doubles.
class Cs {
 public:
  Cs(const fmi::UnpackedFmu& u, const Dl& dl) : u_(u), dl_(dl) {
    const std::string& id = u.description.instantiation_token;
    if (v3()) {
      i3_ = dl.fn<fmi3InstantiateCoSimulationTYPE>("fmi3InstantiateCoSimulation")(
          "t", id.c_str(), u.resources().c_str(), false, false, false, false, nullptr, 0, nullptr, quiet3, nullptr);
    } else {
      i2_ = dl.fn<fmi2InstantiateTYPE>("fmi2Instantiate")("t", fmi2CoSimulation, id.c_str(), nullptr, &cb_,
                                                          fmi2False, fmi2False);
    }
  }
  ~Cs() {
    if (i3_) dl_.fn<fmi3FreeInstanceTYPE>("fmi3FreeInstance")(i3_);
    if (i2_) dl_.fn<fmi2FreeInstanceTYPE>("fmi2FreeInstance")(i2_);
  }
  bool ok() const { return i3_ || i2_; }
  bool v3() const { return u_.description.version == fmi::Version::Fmi3; }

  void init(double start) {
    if (v3()) {
      ASSERT_EQ(dl_.fn<fmi3EnterInitializationModeTYPE>("fmi3EnterInitializationMode")(i3_, false, 0, start, false, 0), fmi3OK);
      ASSERT_EQ(dl_.fn<fmi3ExitInitializationModeTYPE>("fmi3ExitInitializationMode")(i3_), fmi3OK);
    } else {
      ASSERT_EQ(dl_.fn<fmi2SetupExperimentTYPE>("fmi2SetupExperiment")(i2_, fmi2False, 0, start, fmi2False, 0), fmi2OK);
      ASSERT_EQ(dl_.fn<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode")(i2_), fmi2OK);
      ASSERT_EQ(dl_.fn<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode")(i2_), fmi2OK);
    }
  }
  // An FMU may ask to end the simulation at a step (Stair at counter 10): FMI 3 says so in
  // terminateSimulation, FMI 2 returns fmi2Discard with fmi2Terminated true; that step's outputs count.
  enum class Step { Ok, Terminated, Failed };
  Step step(double t, double h) {
    if (v3()) {
      fmi3Boolean event = false, terminate = false, early = false;
      fmi3Float64 last = 0;
      if (dl_.fn<fmi3DoStepTYPE>("fmi3DoStep")(i3_, t, h, true, &event, &terminate, &early, &last) != fmi3OK)
        return Step::Failed;
      return terminate ? Step::Terminated : Step::Ok;
    }
    const fmi2Status s = dl_.fn<fmi2DoStepTYPE>("fmi2DoStep")(i2_, t, h, fmi2True);
    if (s == fmi2OK) return Step::Ok;
    fmi2Boolean terminated = fmi2False;
    if (s == fmi2Discard &&
        dl_.fn<fmi2GetBooleanStatusTYPE>("fmi2GetBooleanStatus")(i2_, fmi2Terminated, &terminated) == fmi2OK &&
        terminated)
      return Step::Terminated;
    return Step::Failed;
  }
  // Every element of a Float64 variable (FMI 3 arrays: v.size() of them).
  bool getAll(const fmi::Variable& v, std::vector<double>& out) {
    out.assign(v.size(), NAN);
    if (v.type != fmi::Type::Float64 || !v3()) return out.size() == 1 && get(v, out[0]);
    const std::uint32_t vr = v.vr;
    return dl_.fn<fmi3GetFloat64TYPE>("fmi3GetFloat64")(i3_, &vr, 1, out.data(), out.size()) == fmi3OK;
  }
  // Float64/Real, Int32/Integer and Boolean scalars; false when the FMU refuses.
  bool get(const fmi::Variable& v, double& out) {
    const std::uint32_t vr = v.vr;
    switch (v.type) {
      case fmi::Type::Float64:
        if (v3()) return dl_.fn<fmi3GetFloat64TYPE>("fmi3GetFloat64")(i3_, &vr, 1, &out, 1) == fmi3OK;
        return dl_.fn<fmi2GetRealTYPE>("fmi2GetReal")(i2_, &vr, 1, &out) == fmi2OK;
      case fmi::Type::Int32: {
        std::int32_t i = 0;
        const bool ok = v3() ? dl_.fn<fmi3GetInt32TYPE>("fmi3GetInt32")(i3_, &vr, 1, &i, 1) == fmi3OK
                             : dl_.fn<fmi2GetIntegerTYPE>("fmi2GetInteger")(i2_, &vr, 1, &i) == fmi2OK;
        out = i;
        return ok;
      }
      case fmi::Type::Boolean: {
        bool ok;
        if (v3()) {
          fmi3Boolean b = false;
          ok = dl_.fn<fmi3GetBooleanTYPE>("fmi3GetBoolean")(i3_, &vr, 1, &b, 1) == fmi3OK;
          out = b ? 1 : 0;
        } else {
          fmi2Boolean b = 0;
          ok = dl_.fn<fmi2GetBooleanTYPE>("fmi2GetBoolean")(i2_, &vr, 1, &b) == fmi2OK;
          out = b ? 1 : 0;
        }
        return ok;
      }
      default:
        ADD_FAILURE() << v.name << ": type not read by this driver";
        return false;
    }
  }

 private:
  const fmi::UnpackedFmu& u_;
  const Dl& dl_;
  fmi3Instance i3_ = nullptr;
  fmi2Component i2_ = nullptr;
  fmi2CallbackFunctions cb_{quiet2, std::calloc, std::free, nullptr, nullptr};
};

std::vector<double> startValues(const fmi::Variable& v) {
  std::vector<double> out;
  for (const std::string& s : v.start)
    out.push_back(v.type == fmi::Type::Boolean ? (s == "true" || s == "1" ? 1.0 : 0.0) : std::stod(s));
  return out;
}

std::set<std::string> names(const fmi::ModelDescription& md, const std::vector<fmi::Unknown>& unknowns) {
  std::set<std::string> out;
  for (const auto& u : unknowns) out.insert(md.variables.at(u.variable).name);
  return out;
}

TEST(TestFmuDescription, MatchesTheBinary) {
  for (const int version : {2, 3}) {
    std::vector<std::string> models{"Lag", "LagCrash", "LagHang", "LagOnce"};
    if (version == 3) models.push_back("LagArray");
    for (const std::string& name : models) {
      SCOPED_TRACE("fmi" + std::to_string(version) + "/" + name);
      const fmi::UnpackedFmu u = fmi::openFmu(sbtest::fmus::testFmu(version, name));
      const fmi::ModelDescription& md = u.description;
      EXPECT_EQ(md.version, version == 2 ? fmi::Version::Fmi2 : fmi::Version::Fmi3);
      EXPECT_EQ(md.model_name, name);
      for (const fmi::Interface* i : {&md.model_exchange, &md.co_simulation}) {
        EXPECT_TRUE(i->present);
        EXPECT_EQ(i->model_identifier, name);
        EXPECT_TRUE(i->can_get_and_set_state);
        EXPECT_EQ(i->can_be_instantiated_only_once_per_process, name == "LagOnce");
      }
      EXPECT_TRUE(md.co_simulation.can_handle_variable_step);
      EXPECT_EQ(md.default_experiment.stop_time, 3.0);
      EXPECT_EQ(md.default_experiment.step_size, 0.1);
      EXPECT_EQ(md.number_of_event_indicators, 1u);
      const bool trips = name == "LagCrash" || name == "LagHang";
      const bool arrays = name == "LagArray";
      EXPECT_EQ(md.variables.size(), trips ? 16u : arrays ? 17u : 15u);
      EXPECT_EQ(md.find("trip_time") >= 0, trips);
      if (arrays) {
        const fmi::Variable& v = md.variables.at(static_cast<std::size_t>(md.find("v")));
        const fmi::Variable& kv = md.variables.at(static_cast<std::size_t>(md.find("kv")));
        EXPECT_EQ(v.dimensions, std::vector<std::size_t>{3});
        EXPECT_EQ(kv.dimensions, std::vector<std::size_t>{3});
        EXPECT_EQ(v.causality, fmi::Causality::Input);
        EXPECT_EQ(kv.causality, fmi::Causality::Output);
      }

      // Structure: y depends on the state only (no feedthrough), w on the input.
      const int x = md.find("x"), u_in = md.find("u");
      ASSERT_GE(x, 0);
      ASSERT_GE(u_in, 0);
      std::set<std::string> outputs{"y", "w", "count", "late"};
      if (arrays) outputs.insert("kv");
      EXPECT_EQ(names(md, md.outputs), outputs);
      for (const auto& o : md.outputs) {
        const std::string& n = md.variables[o.variable].name;
        ASSERT_TRUE(o.dependencies.has_value()) << n;
        if (n == "y") EXPECT_EQ(*o.dependencies, std::vector<std::size_t>{static_cast<std::size_t>(x)});
        if (n == "w") EXPECT_EQ(*o.dependencies, std::vector<std::size_t>{static_cast<std::size_t>(u_in)});
        if (n == "count" || n == "late") EXPECT_TRUE(o.dependencies->empty());
        if (n == "kv") EXPECT_EQ(*o.dependencies, std::vector<std::size_t>{static_cast<std::size_t>(md.find("v"))});
      }
      ASSERT_EQ(md.continuous_state_derivatives.size(), 1u);
      const fmi::Variable& der = md.variables[md.continuous_state_derivatives[0].variable];
      EXPECT_EQ(der.name, "der(x)");
      EXPECT_EQ(der.derivative_of, static_cast<std::size_t>(x));
      if (version == 3) EXPECT_EQ(names(md, md.event_indicators), std::set<std::string>{"z"});

      // Every variable is readable by its value reference and type; start values are the binary's.
      EXPECT_EQ(fs::file_size(u.binary(md.co_simulation)), fs::file_size(sbtest::fmus::testFmuBinary(version, name)));
      Dl dl(u.binary(md.co_simulation));
      Cs cs(u, dl);
      ASSERT_TRUE(cs.ok()) << "the binary refuses the model description's token";
      for (const fmi::Variable& v : md.variables) {
        std::vector<double> values;
        EXPECT_TRUE(cs.getAll(v, values)) << v.name;
        if (!v.start.empty()) EXPECT_EQ(values, startValues(v)) << v.name;
      }
      EXPECT_EQ(md.variables[md.find("tau")].variability, fmi::Variability::Fixed);
      EXPECT_EQ(md.variables[md.find("k")].variability, fmi::Variability::Tunable);
      EXPECT_EQ(md.variables[md.find("count")].type, fmi::Type::Int32);
      EXPECT_EQ(md.variables[md.find("late")].type, fmi::Type::Boolean);
      EXPECT_EQ(md.variables[md.find("reset")].type, fmi::Type::Boolean);
      EXPECT_EQ(md.variables[md.find("tau")].unit, "s");
    }
  }
}

// ---- the Reference FMUs ----

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Table readCsv(const fs::path& file) {
  Table t;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');)
      row.push_back(cell == "true" ? 1.0 : cell == "false" ? 0.0 : std::stod(cell));
    t.rows.push_back(std::move(row));
  }
  return t;
}

// Co-simulation at the reference's own communication points; every output column to 1e-6 relative.
void matchReference(int version, const std::string& model) {
  SCOPED_TRACE("fmi" + std::to_string(version) + "/" + model);
  const fmi::UnpackedFmu u = fmi::openFmu(sbtest::fmus::referenceFmu(version, model));
  const Table ref = readCsv(sbtest::fmus::referenceOutput(model));
  ASSERT_GE(ref.rows.size(), 10u);
  std::vector<const fmi::Variable*> columns;
  for (std::size_t c = 1; c < ref.header.size(); ++c) {
    const int i = u.description.find(ref.header[c]);
    ASSERT_GE(i, 0) << ref.header[c];
    columns.push_back(&u.description.variables[static_cast<std::size_t>(i)]);
  }
  Dl dl(u.binary(u.description.co_simulation));
  Cs cs(u, dl);
  ASSERT_TRUE(cs.ok());
  cs.init(ref.rows[0][0]);
  std::size_t compared = 0;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    if (r > 0) {
      const Cs::Step s = cs.step(ref.rows[r - 1][0], ref.rows[r][0] - ref.rows[r - 1][0]);
      ASSERT_NE(s, Cs::Step::Failed) << "t = " << ref.rows[r][0];
      // The reference output ends where the FMU asked to terminate.
      if (s == Cs::Step::Terminated) EXPECT_EQ(r + 1, ref.rows.size()) << "terminated at t = " << ref.rows[r][0];
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
      double value = NAN;
      ASSERT_TRUE(cs.get(*columns[c], value));
      const double want = ref.rows[r][c + 1];
      ASSERT_NEAR(value, want, 1e-6 * std::max(1.0, std::abs(want)))
          << columns[c]->name << " at t = " << ref.rows[r][0];
      ++compared;
    }
  }
  EXPECT_EQ(compared, columns.size() * ref.rows.size());
}

TEST(ReferenceFmus, CoSimulationMatchesTheShippedOutputs) {
  SUPERBLOCK_SKIP_WITHOUT_REFERENCE_FMUS();
  for (const int version : {2, 3})
    for (const char* model : {"Dahlquist", "Stair", "VanDerPol", "BouncingBall"}) matchReference(version, model);
}

}  // namespace
