// The project's own test FMUs (tests/fmi/fmus) through a tiny dlopen driver that calls the FMI 2
// and FMI 3 functions as an importer does: their values are the analytic solution of
// x' = (u - x)/tau (lag_model.h), which also checks our API declarations against the C side.
// The crash, hang and once-per-process variants do what H5's sweep --isolate and the FMU block's
// once rule rely on. The archives hold what openFmu looks for.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "superblock/fmi/fmi2.h"
#include "superblock/fmi/fmi3.h"
#include "test_fmus.hpp"

namespace fs = std::filesystem;
using sbtest::fmus::testFmu;
using sbtest::fmus::testFmuBinary;

namespace {

// Value references of lag_model.h (the model description says the same: ArchiveMatchesBinary).
enum : unsigned { U = 1, X = 2, DER_X = 3, Y = 4, W = 5, COUNT = 6, LATE = 7, Z = 8,
                  TAU = 10, K = 11, LEVEL = 12, X0 = 13, T_EVENT = 14, RESET = 15, TRIP = 16, V = 17, KV = 18 };

class Library {
 public:
  explicit Library(const fs::path& so) : handle_(dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) ADD_FAILURE() << "dlopen " << so << ": " << dlerror();
  }
  ~Library() {
    if (handle_) dlclose(handle_);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  bool ok() const { return handle_ != nullptr; }
  void* symbol(const char* name) const { return handle_ ? dlsym(handle_, name) : nullptr; }
  template <class F>
  F* fn(const char* name) const {
    auto* f = reinterpret_cast<F*>(symbol(name));
    if (!f) ADD_FAILURE() << "missing " << name;
    return f;
  }

 private:
  void* handle_;
};

// ---- FMI 3 ----

void log3(fmi3InstanceEnvironment env, fmi3Status, fmi3String category, fmi3String message) {
  static_cast<std::vector<std::string>*>(env)->push_back(std::string(category) + ": " + message);
}

std::string tokenOf(int fmi, const std::string& name);

struct Fmu3 {
  Library lib;
  std::vector<std::string> log;
  fmi3Instance inst = nullptr;
  fmi3FreeInstanceTYPE* freeInstance;
  fmi3EnterInitializationModeTYPE* enterInit;
  fmi3ExitInitializationModeTYPE* exitInit;
  fmi3SetFloat64TYPE* setFloat64;
  fmi3GetFloat64TYPE* getFloat64;
  fmi3GetInt32TYPE* getInt32;
  fmi3SetBooleanTYPE* setBoolean;
  fmi3GetBooleanTYPE* getBoolean;
  fmi3DoStepTYPE* doStep;

  explicit Fmu3(const std::string& name = "Lag")
      : lib(testFmuBinary(3, name)),
        freeInstance(lib.fn<fmi3FreeInstanceTYPE>("fmi3FreeInstance")),
        enterInit(lib.fn<fmi3EnterInitializationModeTYPE>("fmi3EnterInitializationMode")),
        exitInit(lib.fn<fmi3ExitInitializationModeTYPE>("fmi3ExitInitializationMode")),
        setFloat64(lib.fn<fmi3SetFloat64TYPE>("fmi3SetFloat64")),
        getFloat64(lib.fn<fmi3GetFloat64TYPE>("fmi3GetFloat64")),
        getInt32(lib.fn<fmi3GetInt32TYPE>("fmi3GetInt32")),
        setBoolean(lib.fn<fmi3SetBooleanTYPE>("fmi3SetBoolean")),
        getBoolean(lib.fn<fmi3GetBooleanTYPE>("fmi3GetBoolean")),
        doStep(lib.fn<fmi3DoStepTYPE>("fmi3DoStep")) {}
  ~Fmu3() {
    if (inst) freeInstance(inst);
  }
  fmi3Instance instantiateCs(const std::string& token) {
    auto* f = lib.fn<fmi3InstantiateCoSimulationTYPE>("fmi3InstantiateCoSimulation");
    return f("lag", token.c_str(), nullptr, false, false, false, false, nullptr, 0, &log, log3, nullptr);
  }
  fmi3Instance instantiateMe(const std::string& token) {
    auto* f = lib.fn<fmi3InstantiateModelExchangeTYPE>("fmi3InstantiateModelExchange");
    return f("lag", token.c_str(), nullptr, false, false, &log, log3);
  }
  fmi3Status set(unsigned vr, double v) { return setFloat64(inst, &vr, 1, &v, 1); }
  fmi3Status setBool(unsigned vr, bool v) { return setBoolean(inst, &vr, 1, &v, 1); }
  double get(unsigned vr) {
    double v = NAN;
    EXPECT_EQ(getFloat64(inst, &vr, 1, &v, 1), fmi3OK);
    return v;
  }
  int count() {
    const fmi3ValueReference vr = COUNT;
    fmi3Int32 v = -1;
    EXPECT_EQ(getInt32(inst, &vr, 1, &v, 1), fmi3OK);
    return v;
  }
  bool late() {
    const fmi3ValueReference vr = LATE;
    fmi3Boolean v = false;
    EXPECT_EQ(getBoolean(inst, &vr, 1, &v, 1), fmi3OK);
    return v;
  }
  fmi3Status init(double start = 0.0) {
    EXPECT_EQ(enterInit(inst, false, 0.0, start, false, 0.0), fmi3OK);
    return exitInit(inst);
  }
  fmi3Status step(double t, double h) {
    fmi3Boolean event = true, terminate = true, early = true;
    fmi3Float64 last = -1;
    const fmi3Status s = doStep(inst, t, h, true, &event, &terminate, &early, &last);
    if (s == fmi3OK) {
      EXPECT_FALSE(event);
      EXPECT_FALSE(terminate);
      EXPECT_FALSE(early);
      EXPECT_DOUBLE_EQ(last, t + h);
    }
    return s;
  }
  std::string joinedLog() const {
    std::string s;
    for (const auto& l : log) s += l + "\n";
    return s;
  }
};

// ---- FMI 2 ----

void log2(fmi2ComponentEnvironment env, fmi2String, fmi2Status, fmi2String category, fmi2String message, ...) {
  char text[1024];
  va_list ap;
  va_start(ap, message);
  std::vsnprintf(text, sizeof text, message, ap);
  va_end(ap);
  static_cast<std::vector<std::string>*>(env)->push_back(std::string(category) + ": " + text);
}

struct Fmu2 {
  Library lib;
  std::vector<std::string> log;
  fmi2CallbackFunctions callbacks{log2, std::calloc, std::free, nullptr, &log};
  fmi2Component inst = nullptr;
  fmi2FreeInstanceTYPE* freeInstance;
  fmi2SetRealTYPE* setReal;
  fmi2GetRealTYPE* getReal;
  fmi2GetIntegerTYPE* getInteger;
  fmi2GetBooleanTYPE* getBoolean;
  fmi2SetBooleanTYPE* setBoolean;

  explicit Fmu2(const std::string& name = "Lag")
      : lib(testFmuBinary(2, name)),
        freeInstance(lib.fn<fmi2FreeInstanceTYPE>("fmi2FreeInstance")),
        setReal(lib.fn<fmi2SetRealTYPE>("fmi2SetReal")),
        getReal(lib.fn<fmi2GetRealTYPE>("fmi2GetReal")),
        getInteger(lib.fn<fmi2GetIntegerTYPE>("fmi2GetInteger")),
        getBoolean(lib.fn<fmi2GetBooleanTYPE>("fmi2GetBoolean")),
        setBoolean(lib.fn<fmi2SetBooleanTYPE>("fmi2SetBoolean")) {}
  ~Fmu2() {
    if (inst) freeInstance(inst);
  }
  fmi2Component instantiate(fmi2Type type, const std::string& guid) {
    return lib.fn<fmi2InstantiateTYPE>("fmi2Instantiate")("lag", type, guid.c_str(), nullptr, &callbacks,
                                                          fmi2False, fmi2False);
  }
  fmi2Status set(unsigned vr, double v) { return setReal(inst, &vr, 1, &v); }
  double get(unsigned vr) {
    double v = NAN;
    EXPECT_EQ(getReal(inst, &vr, 1, &v), fmi2OK);
    return v;
  }
  int count() {
    const fmi2ValueReference vr = COUNT;
    fmi2Integer v = -1;
    EXPECT_EQ(getInteger(inst, &vr, 1, &v), fmi2OK);
    return v;
  }
  bool late() {
    const fmi2ValueReference vr = LATE;
    fmi2Boolean v = 7;
    EXPECT_EQ(getBoolean(inst, &vr, 1, &v), fmi2OK);
    EXPECT_TRUE(v == fmi2True || v == fmi2False);
    return v == fmi2True;
  }
  fmi2Status init(double start = 0.0) {
    EXPECT_EQ(lib.fn<fmi2SetupExperimentTYPE>("fmi2SetupExperiment")(inst, fmi2False, 0.0, start, fmi2False, 0.0), fmi2OK);
    EXPECT_EQ(lib.fn<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode")(inst), fmi2OK);
    return lib.fn<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode")(inst);
  }
  std::string joinedLog() const {
    std::string s;
    for (const auto& l : log) s += l + "\n";
    return s;
  }
};

// ---- the archives ----

struct Archive {
  std::set<std::string> names;
  std::string model_description;
  std::map<std::string, zip_uint64_t> sizes;
};

Archive readArchive(const fs::path& fmu) {
  Archive a;
  int error = 0;
  zip_t* z = zip_open(fmu.c_str(), ZIP_RDONLY, &error);
  if (!z) {
    ADD_FAILURE() << "cannot open " << fmu << " (libzip error " << error << ")";
    return a;
  }
  for (zip_int64_t i = 0; i < zip_get_num_entries(z, 0); ++i) {
    zip_stat_t st;
    zip_stat_index(z, i, 0, &st);
    a.names.insert(st.name);
    a.sizes[st.name] = st.size;
    if (std::string(st.name) == "modelDescription.xml") {
      a.model_description.resize(st.size);
      zip_file_t* f = zip_fopen_index(z, i, 0);
      EXPECT_EQ(zip_fread(f, a.model_description.data(), st.size), static_cast<zip_int64_t>(st.size));
      zip_fclose(f);
    }
  }
  zip_close(z);
  return a;
}

// The guid / instantiationToken written into the archive's modelDescription.xml.
std::string tokenOf(int fmi, const std::string& name) {
  const Archive a = readArchive(testFmu(fmi, name));
  std::smatch m;
  const std::regex re(fmi == 2 ? "guid=\"([^\"]+)\"" : "instantiationToken=\"([^\"]+)\"");
  if (!std::regex_search(a.model_description, m, re)) {
    ADD_FAILURE() << "no token in " << testFmu(fmi, name);
    return {};
  }
  return m[1];
}

const double kLn2 = std::log(2.0);

// ================= FMI 3 co-simulation =================

TEST(TestFmuFmi3Cs, StepResponseIsTheAnalyticSolution) {
  Fmu3 f;
  f.inst = f.instantiateCs(tokenOf(3, "Lag"));
  ASSERT_NE(f.inst, nullptr) << f.joinedLog();
  ASSERT_EQ(f.set(U, 1.0), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);
  EXPECT_EQ(f.get(Y), 0.0);
  EXPECT_EQ(f.count(), 0);
  EXPECT_FALSE(f.late());
  for (int n = 0; n < 30; ++n) {
    const double t = n * 0.1, t_end = (n + 1) * 0.1;
    ASSERT_EQ(f.step(t, 0.1), fmi3OK) << f.joinedLog();
    SCOPED_TRACE("t = " + std::to_string(t_end));
    EXPECT_NEAR(f.get(Y), 1.0 - std::exp(-t_end), 1e-14);        // y = 1 - e^-t
    EXPECT_NEAR(f.get(DER_X), std::exp(-t_end), 1e-14);          // (u - x)/tau
    EXPECT_EQ(f.get(W), 2.0);                                    // k u, k = 2
    EXPECT_NEAR(f.get(Z), 0.5 - std::exp(-t_end), 1e-14);        // x - level
    EXPECT_EQ(f.count(), t_end > kLn2 ? 1 : 0);                  // crosses 0.5 at ln 2
    EXPECT_EQ(f.late(), n + 1 >= 15);                            // t_event = 1.5
  }
}

TEST(TestFmuFmi3Cs, ResetMakesASawtoothOfPeriodLn2) {
  // x := 0 at each crossing of 0.5 with u = 1: period ln 2; by t = 3, floor(3 / ln 2) = 4 resets.
  for (const double h : {3.0, 0.1, 0.01}) {
    SCOPED_TRACE("step " + std::to_string(h));
    Fmu3 f;
    f.inst = f.instantiateCs(tokenOf(3, "Lag"));
    ASSERT_NE(f.inst, nullptr);
    ASSERT_EQ(f.set(U, 1.0), fmi3OK);
    ASSERT_EQ(f.setBool(RESET, true), fmi3OK);
    ASSERT_EQ(f.init(), fmi3OK);
    const int n = static_cast<int>(std::lround(3.0 / h));
    for (int i = 0; i < n; ++i) ASSERT_EQ(f.step(i * h, h), fmi3OK) << f.joinedLog();
    EXPECT_EQ(f.count(), 4);
    EXPECT_NEAR(f.get(Y), 1.0 - std::exp(-(3.0 - 4 * kLn2)), 1e-12);
  }
}

TEST(TestFmuFmi3Cs, PiecewiseConstantInputAndParameters) {
  Fmu3 f;
  f.inst = f.instantiateCs(tokenOf(3, "Lag"));
  ASSERT_NE(f.inst, nullptr);
  ASSERT_EQ(f.set(TAU, 0.5), fmi3OK);
  ASSERT_EQ(f.set(X0, 0.25), fmi3OK);
  ASSERT_EQ(f.set(K, -3.0), fmi3OK);
  ASSERT_EQ(f.set(U, 1.0), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);
  EXPECT_EQ(f.get(Y), 0.25);
  ASSERT_EQ(f.step(0.0, 1.0), fmi3OK);
  const double y1 = 1.0 - 0.75 * std::exp(-2.0);  // x(1) = u + (x0 - u) e^(-1/tau)
  EXPECT_NEAR(f.get(Y), y1, 1e-14);
  ASSERT_EQ(f.set(U, -1.0), fmi3OK);
  EXPECT_EQ(f.get(W), 3.0);  // feedthrough: w follows u at once
  ASSERT_EQ(f.step(1.0, 1.0), fmi3OK);
  EXPECT_NEAR(f.get(Y), -1.0 + (y1 + 1.0) * std::exp(-2.0), 1e-14);
  EXPECT_EQ(f.count(), 1);  // up through 0.5 before t = 1, down again after
}

TEST(TestFmuFmi3Cs, TunableFixedAndOutputVariables) {
  Fmu3 f;
  f.inst = f.instantiateCs(tokenOf(3, "Lag"));
  ASSERT_NE(f.inst, nullptr);
  EXPECT_EQ(f.set(TAU, 0.0), fmi3Error);
  EXPECT_NE(f.joinedLog().find("tau must be > 0"), std::string::npos) << f.joinedLog();
  EXPECT_EQ(f.set(U, NAN), fmi3Error);
  EXPECT_EQ(f.set(Y, 1.0), fmi3Error);
  EXPECT_EQ(f.set(99, 1.0), fmi3Error);
  ASSERT_EQ(f.set(U, 2.0), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);
  ASSERT_EQ(f.step(0.0, 0.5), fmi3OK);
  f.log.clear();
  EXPECT_EQ(f.set(TAU, 3.0), fmi3Error);  // fixed
  EXPECT_NE(f.joinedLog().find("fixed parameter"), std::string::npos) << f.joinedLog();
  EXPECT_EQ(f.get(TAU), 1.0);
  EXPECT_EQ(f.set(K, 5.0), fmi3OK);  // tunable
  EXPECT_EQ(f.get(W), 10.0);
  EXPECT_EQ(f.step(0.5, 0.0), fmi3Error);
}

TEST(TestFmuFmi3Cs, FmuStateRestoresBitForBit) {
  Fmu3 f;
  f.inst = f.instantiateCs(tokenOf(3, "Lag"));
  ASSERT_NE(f.inst, nullptr);
  ASSERT_EQ(f.set(U, 1.0), fmi3OK);
  ASSERT_EQ(f.setBool(RESET, true), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);
  ASSERT_EQ(f.step(0.0, 1.0), fmi3OK);
  fmi3FMUState saved = nullptr;
  ASSERT_EQ(f.lib.fn<fmi3GetFMUStateTYPE>("fmi3GetFMUState")(f.inst, &saved), fmi3OK);
  ASSERT_EQ(f.step(1.0, 1.0), fmi3OK);
  const double y2 = f.get(Y);
  const int c2 = f.count();
  ASSERT_EQ(f.step(2.0, 1.0), fmi3OK);
  ASSERT_EQ(f.lib.fn<fmi3SetFMUStateTYPE>("fmi3SetFMUState")(f.inst, saved), fmi3OK);
  EXPECT_EQ(f.count(), 1);
  ASSERT_EQ(f.step(1.0, 1.0), fmi3OK);
  EXPECT_EQ(f.get(Y), y2);
  EXPECT_EQ(f.count(), c2);
  EXPECT_EQ(f.lib.fn<fmi3FreeFMUStateTYPE>("fmi3FreeFMUState")(f.inst, &saved), fmi3OK);
  EXPECT_EQ(saved, nullptr);
}

TEST(TestFmuFmi3, WrongTokenIsRefusedWithAMessage) {
  Fmu3 f;
  EXPECT_EQ(f.instantiateCs("{not-the-token}"), nullptr);
  EXPECT_NE(f.joinedLog().find("instantiationToken"), std::string::npos) << f.joinedLog();
  EXPECT_EQ(f.lib.fn<fmi3InstantiateScheduledExecutionTYPE>("fmi3InstantiateScheduledExecution")(
                "lag", tokenOf(3, "Lag").c_str(), nullptr, false, false, &f.log, log3, nullptr, nullptr, nullptr),
            nullptr);
}

TEST(TestFmuFmi3Cs, ArrayInputAndOutput) {
  Fmu3 f("LagArray");
  f.inst = f.instantiateCs(tokenOf(3, "LagArray"));
  ASSERT_NE(f.inst, nullptr) << f.joinedLog();
  const fmi3ValueReference v = V, kv = KV;
  double got[4] = {0, 0, 0, 0};
  ASSERT_EQ(f.getFloat64(f.inst, &v, 1, got, 3), fmi3OK);
  EXPECT_EQ(std::vector<double>(got, got + 3), (std::vector<double>{1, 2, 3}));  // start="1 2 3"
  const double in[3] = {4, -5, 0.5};
  ASSERT_EQ(f.setFloat64(f.inst, &v, 1, in, 3), fmi3OK);
  ASSERT_EQ(f.set(U, 1.0), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);
  ASSERT_EQ(f.step(0.0, 0.5), fmi3OK);
  ASSERT_EQ(f.getFloat64(f.inst, &kv, 1, got, 3), fmi3OK);
  EXPECT_EQ(std::vector<double>(got, got + 3), (std::vector<double>{8, -10, 1}));  // k v, k = 2
  ASSERT_EQ(f.set(K, -1.0), fmi3OK);
  // A scalar and an array in one call: 1 + 3 values.
  const fmi3ValueReference both[2] = {Y, KV};
  ASSERT_EQ(f.getFloat64(f.inst, both, 2, got, 4), fmi3OK);
  EXPECT_NEAR(got[0], 1.0 - std::exp(-0.5), 1e-14);
  EXPECT_EQ(std::vector<double>(got + 1, got + 4), (std::vector<double>{-4, 5, -0.5}));
  // nValues must be the elements' count, never more or less (the FMU writes no further).
  EXPECT_EQ(f.getFloat64(f.inst, &kv, 1, got, 2), fmi3Error);
  EXPECT_EQ(f.getFloat64(f.inst, &kv, 1, got, 4), fmi3Error);
  EXPECT_EQ(f.setFloat64(f.inst, &kv, 1, in, 3), fmi3Error);  // an output
}

// ================= FMI 3 model exchange =================

TEST(TestFmuFmi3Me, DerivativesIndicatorsAndEvents) {
  Fmu3 f;
  f.inst = f.instantiateMe(tokenOf(3, "Lag"));
  ASSERT_NE(f.inst, nullptr) << f.joinedLog();
  ASSERT_EQ(f.set(TAU, 2.0), fmi3OK);
  ASSERT_EQ(f.set(X0, 0.25), fmi3OK);
  ASSERT_EQ(f.set(U, 1.0), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);

  auto* update = f.lib.fn<fmi3UpdateDiscreteStatesTYPE>("fmi3UpdateDiscreteStates");
  auto* continuous = f.lib.fn<fmi3EnterContinuousTimeModeTYPE>("fmi3EnterContinuousTimeMode");
  auto* eventMode = f.lib.fn<fmi3EnterEventModeTYPE>("fmi3EnterEventMode");
  auto* setTime = f.lib.fn<fmi3SetTimeTYPE>("fmi3SetTime");
  auto* setStates = f.lib.fn<fmi3SetContinuousStatesTYPE>("fmi3SetContinuousStates");
  auto* getStates = f.lib.fn<fmi3GetContinuousStatesTYPE>("fmi3GetContinuousStates");
  auto* derivatives = f.lib.fn<fmi3GetContinuousStateDerivativesTYPE>("fmi3GetContinuousStateDerivatives");
  auto* indicators = f.lib.fn<fmi3GetEventIndicatorsTYPE>("fmi3GetEventIndicators");
  size_t nx = 0, nz = 0;
  ASSERT_EQ(f.lib.fn<fmi3GetNumberOfContinuousStatesTYPE>("fmi3GetNumberOfContinuousStates")(f.inst, &nx), fmi3OK);
  ASSERT_EQ(f.lib.fn<fmi3GetNumberOfEventIndicatorsTYPE>("fmi3GetNumberOfEventIndicators")(f.inst, &nz), fmi3OK);
  EXPECT_EQ(nx, 1u);
  EXPECT_EQ(nz, 1u);

  fmi3Boolean need = true, terminate = true, nominals = true, values = true, defined = false;
  fmi3Float64 next = 0;
  ASSERT_EQ(update(f.inst, &need, &terminate, &nominals, &values, &defined, &next), fmi3OK);
  EXPECT_FALSE(need);
  EXPECT_FALSE(values);
  EXPECT_TRUE(defined);
  EXPECT_EQ(next, 1.5);  // the time event at t_event
  ASSERT_EQ(continuous(f.inst), fmi3OK);

  double x = 0, dx = 0, z = 0;
  ASSERT_EQ(getStates(f.inst, &x, 1), fmi3OK);
  EXPECT_EQ(x, 0.25);
  ASSERT_EQ(derivatives(f.inst, &dx, 1), fmi3OK);
  EXPECT_EQ(dx, (1.0 - 0.25) / 2.0);
  ASSERT_EQ(indicators(f.inst, &z, 1), fmi3OK);
  EXPECT_EQ(z, 0.25 - 0.5);
  EXPECT_EQ(derivatives(f.inst, &dx, 2), fmi3Error);

  // The importer integrates past the crossing: z > 0, then the event.
  ASSERT_EQ(setTime(f.inst, 1.0), fmi3OK);
  const double x1 = 0.625;
  ASSERT_EQ(setStates(f.inst, &x1, 1), fmi3OK);
  ASSERT_EQ(indicators(f.inst, &z, 1), fmi3OK);
  EXPECT_EQ(z, 0.125);
  EXPECT_EQ(f.get(Y), 0.625);
  ASSERT_EQ(eventMode(f.inst), fmi3OK);
  ASSERT_EQ(update(f.inst, &need, &terminate, &nominals, &values, &defined, &next), fmi3OK);
  EXPECT_EQ(f.count(), 1);
  EXPECT_FALSE(values);
  EXPECT_FALSE(f.late());
  EXPECT_TRUE(defined);
  ASSERT_EQ(continuous(f.inst), fmi3OK);

  // The time event.
  ASSERT_EQ(setTime(f.inst, 1.5), fmi3OK);
  ASSERT_EQ(eventMode(f.inst), fmi3OK);
  ASSERT_EQ(update(f.inst, &need, &terminate, &nominals, &values, &defined, &next), fmi3OK);
  EXPECT_TRUE(f.late());
  EXPECT_FALSE(defined);
  EXPECT_EQ(f.count(), 1);
}

TEST(TestFmuFmi3Me, ResetChangesTheStateAtTheEvent) {
  Fmu3 f;
  f.inst = f.instantiateMe(tokenOf(3, "Lag"));
  ASSERT_NE(f.inst, nullptr);
  ASSERT_EQ(f.setBool(RESET, true), fmi3OK);
  ASSERT_EQ(f.set(U, 1.0), fmi3OK);
  ASSERT_EQ(f.init(), fmi3OK);
  auto* update = f.lib.fn<fmi3UpdateDiscreteStatesTYPE>("fmi3UpdateDiscreteStates");
  fmi3Boolean need, terminate, nominals, values = true, defined;
  fmi3Float64 next;
  ASSERT_EQ(update(f.inst, &need, &terminate, &nominals, &values, &defined, &next), fmi3OK);
  EXPECT_FALSE(values);
  ASSERT_EQ(f.lib.fn<fmi3EnterContinuousTimeModeTYPE>("fmi3EnterContinuousTimeMode")(f.inst), fmi3OK);
  const double past = 0.5 + 1e-9;
  ASSERT_EQ(f.lib.fn<fmi3SetContinuousStatesTYPE>("fmi3SetContinuousStates")(f.inst, &past, 1), fmi3OK);
  ASSERT_EQ(f.lib.fn<fmi3EnterEventModeTYPE>("fmi3EnterEventMode")(f.inst), fmi3OK);
  ASSERT_EQ(update(f.inst, &need, &terminate, &nominals, &values, &defined, &next), fmi3OK);
  EXPECT_TRUE(values);
  EXPECT_EQ(f.get(X), 0.0);
  EXPECT_EQ(f.count(), 1);
  // A level that the reset cannot get below is refused at initialization.
  Fmu3 g;
  g.inst = g.instantiateMe(tokenOf(3, "Lag"));
  ASSERT_EQ(g.setBool(RESET, true), fmi3OK);
  ASSERT_EQ(g.set(LEVEL, -1.0), fmi3OK);
  EXPECT_EQ(g.init(), fmi3Error);
  EXPECT_NE(g.joinedLog().find("needs level > 0"), std::string::npos) << g.joinedLog();
}

// ================= FMI 2 =================

TEST(TestFmuFmi2Cs, StepResponseIsTheAnalyticSolution) {
  Fmu2 f;
  f.inst = f.instantiate(fmi2CoSimulation, tokenOf(2, "Lag"));
  ASSERT_NE(f.inst, nullptr) << f.joinedLog();
  auto* doStep = f.lib.fn<fmi2DoStepTYPE>("fmi2DoStep");
  ASSERT_EQ(f.set(U, 1.0), fmi2OK);
  ASSERT_EQ(f.init(), fmi2OK);
  for (int n = 0; n < 30; ++n) {
    const double t_end = (n + 1) * 0.1;
    ASSERT_EQ(doStep(f.inst, n * 0.1, 0.1, fmi2True), fmi2OK) << f.joinedLog();
    SCOPED_TRACE("t = " + std::to_string(t_end));
    EXPECT_NEAR(f.get(Y), 1.0 - std::exp(-t_end), 1e-14);
    EXPECT_EQ(f.get(W), 2.0);
    EXPECT_EQ(f.count(), t_end > kLn2 ? 1 : 0);
    EXPECT_EQ(f.late(), n + 1 >= 15);
  }
  fmi2Real last = 0;
  EXPECT_EQ(f.lib.fn<fmi2GetRealStatusTYPE>("fmi2GetRealStatus")(f.inst, fmi2LastSuccessfulTime, &last), fmi2OK);
  EXPECT_NEAR(last, 3.0, 1e-12);
  // A model-exchange call on a co-simulation instance is an error, not a crash.
  EXPECT_EQ(f.lib.fn<fmi2NewDiscreteStatesTYPE>("fmi2NewDiscreteStates")(f.inst, nullptr), fmi2Error);
}

TEST(TestFmuFmi2Cs, ResetMakesASawtoothOfPeriodLn2) {
  Fmu2 f;
  f.inst = f.instantiate(fmi2CoSimulation, tokenOf(2, "Lag"));
  ASSERT_NE(f.inst, nullptr);
  const fmi2ValueReference reset = RESET;
  const fmi2Boolean on = fmi2True;
  ASSERT_EQ(f.setBoolean(f.inst, &reset, 1, &on), fmi2OK);
  ASSERT_EQ(f.set(U, 1.0), fmi2OK);
  ASSERT_EQ(f.init(), fmi2OK);
  ASSERT_EQ(f.lib.fn<fmi2DoStepTYPE>("fmi2DoStep")(f.inst, 0.0, 3.0, fmi2True), fmi2OK);
  EXPECT_EQ(f.count(), 4);
  EXPECT_NEAR(f.get(Y), 1.0 - std::exp(-(3.0 - 4 * kLn2)), 1e-12);
}

TEST(TestFmuFmi2Me, DerivativesIndicatorsAndEvents) {
  Fmu2 f;
  f.inst = f.instantiate(fmi2ModelExchange, tokenOf(2, "Lag"));
  ASSERT_NE(f.inst, nullptr) << f.joinedLog();
  ASSERT_EQ(f.set(TAU, 4.0), fmi2OK);
  ASSERT_EQ(f.set(T_EVENT, 0.75), fmi2OK);
  ASSERT_EQ(f.set(U, -1.0), fmi2OK);
  ASSERT_EQ(f.init(), fmi2OK);
  auto* newDiscrete = f.lib.fn<fmi2NewDiscreteStatesTYPE>("fmi2NewDiscreteStates");
  fmi2EventInfo info{};
  ASSERT_EQ(newDiscrete(f.inst, &info), fmi2OK);
  EXPECT_EQ(info.newDiscreteStatesNeeded, fmi2False);
  EXPECT_EQ(info.nextEventTimeDefined, fmi2True);
  EXPECT_EQ(info.nextEventTime, 0.75);
  ASSERT_EQ(f.lib.fn<fmi2EnterContinuousTimeModeTYPE>("fmi2EnterContinuousTimeMode")(f.inst), fmi2OK);
  double dx = 0, z = 0;
  ASSERT_EQ(f.lib.fn<fmi2GetDerivativesTYPE>("fmi2GetDerivatives")(f.inst, &dx, 1), fmi2OK);
  EXPECT_EQ(dx, -0.25);
  ASSERT_EQ(f.lib.fn<fmi2GetEventIndicatorsTYPE>("fmi2GetEventIndicators")(f.inst, &z, 1), fmi2OK);
  EXPECT_EQ(z, -0.5);
  fmi2Boolean enter = fmi2True, terminate = fmi2True;
  ASSERT_EQ(f.lib.fn<fmi2CompletedIntegratorStepTYPE>("fmi2CompletedIntegratorStep")(f.inst, fmi2True, &enter, &terminate), fmi2OK);
  EXPECT_EQ(enter, fmi2False);
  ASSERT_EQ(f.lib.fn<fmi2SetTimeTYPE>("fmi2SetTime")(f.inst, 0.75), fmi2OK);
  ASSERT_EQ(f.lib.fn<fmi2EnterEventModeTYPE>("fmi2EnterEventMode")(f.inst), fmi2OK);
  ASSERT_EQ(newDiscrete(f.inst, &info), fmi2OK);
  EXPECT_TRUE(f.late());
  EXPECT_EQ(info.nextEventTimeDefined, fmi2False);
  EXPECT_EQ(f.lib.fn<fmi2DoStepTYPE>("fmi2DoStep")(f.inst, 0.75, 0.1, fmi2True), fmi2Error);
}

TEST(TestFmuFmi2, WrongGuidIsRefusedWithAMessage) {
  Fmu2 f;
  EXPECT_EQ(f.instantiate(fmi2CoSimulation, "{not-the-guid}"), nullptr);
  EXPECT_NE(f.joinedLog().find("guid"), std::string::npos) << f.joinedLog();
}

// ================= the binaries and the archives =================

const char* const kFmi2Functions[] = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2EnterEventMode", "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep", "fmi2SetTime", "fmi2SetContinuousStates",
    "fmi2GetDerivatives", "fmi2GetEventIndicators", "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus"};

const char* const kFmi3Functions[] = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange", "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution", "fmi3FreeInstance", "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate", "fmi3Reset", "fmi3GetFloat32",
    "fmi3GetFloat64", "fmi3GetInt8", "fmi3GetUInt8", "fmi3GetInt16", "fmi3GetUInt16", "fmi3GetInt32",
    "fmi3GetUInt32", "fmi3GetInt64", "fmi3GetUInt64", "fmi3GetBoolean", "fmi3GetString", "fmi3GetBinary",
    "fmi3GetClock", "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt8", "fmi3SetUInt8", "fmi3SetInt16",
    "fmi3SetUInt16", "fmi3SetInt32", "fmi3SetUInt32", "fmi3SetInt64", "fmi3SetUInt64", "fmi3SetBoolean",
    "fmi3SetString", "fmi3SetBinary", "fmi3SetClock", "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies", "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState", "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode", "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction", "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates", "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep", "fmi3SetTime", "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates", "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode", "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition"};

TEST(TestFmuBinaries, ExportEveryStandardFunctionAndNothingElse) {
  for (const std::string name : {"Lag", "LagCrash", "LagHang", "LagOnce"}) {
    SCOPED_TRACE(name);
    Library l2(testFmuBinary(2, name)), l3(testFmuBinary(3, name));
    ASSERT_TRUE(l2.ok() && l3.ok());
    for (const char* f : kFmi2Functions) EXPECT_NE(l2.symbol(f), nullptr) << f;
    for (const char* f : kFmi3Functions) EXPECT_NE(l3.symbol(f), nullptr) << f;
    EXPECT_EQ(l3.symbol("lagInit"), nullptr);  // the model's own functions stay hidden
    EXPECT_EQ(l2.symbol("lagDoStep"), nullptr);
    EXPECT_STREQ(l2.fn<fmi2GetVersionTYPE>("fmi2GetVersion")(), "2.0");
    EXPECT_STREQ(l2.fn<fmi2GetTypesPlatformTYPE>("fmi2GetTypesPlatform")(), "default");
    EXPECT_STREQ(l3.fn<fmi3GetVersionTYPE>("fmi3GetVersion")(), "3.0");
  }
  Library array(testFmuBinary(3, "LagArray"));
  for (const char* f : kFmi3Functions) EXPECT_NE(array.symbol(f), nullptr) << f;
  EXPECT_EQ(std::size(kFmi2Functions), 44u);
  EXPECT_EQ(std::size(kFmi3Functions), 75u);
}

TEST(TestFmuArchives, HoldTheModelDescriptionAndThePlatformBinary) {
  for (const int fmi : {2, 3}) {
    std::vector<std::string> names{"Lag", "LagCrash", "LagHang", "LagOnce"};
    if (fmi == 3) names.push_back("LagArray");
    for (const std::string& name : names) {
      SCOPED_TRACE("fmi" + std::to_string(fmi) + "/" + name);
      const Archive a = readArchive(testFmu(fmi, name));
      const std::string binary = std::string("binaries/") + (fmi == 2 ? "linux64/" : "x86_64-linux/") + name + ".so";
      EXPECT_EQ(a.names, (std::set<std::string>{"modelDescription.xml", binary}));
      EXPECT_EQ(a.sizes.at(binary), fs::file_size(testFmuBinary(fmi, name)));
      EXPECT_NE(a.model_description.find(fmi == 2 ? "fmiVersion=\"2.0\"" : "fmiVersion=\"3.0\""), std::string::npos);
      EXPECT_NE(a.model_description.find("modelIdentifier=\"" + name + "\""), std::string::npos);
      const bool once = name == "LagOnce";
      EXPECT_NE(a.model_description.find(std::string("canBeInstantiatedOnlyOncePerProcess=\"") +
                                         (once ? "true" : "false") + "\""),
                std::string::npos);
      const bool trips = name == "LagCrash" || name == "LagHang";
      EXPECT_EQ(a.model_description.find("name=\"trip_time\"") != std::string::npos, trips);
      EXPECT_EQ(a.model_description.find("<Dimension start=\"3\"/>") != std::string::npos, name == "LagArray");
    }
  }
  EXPECT_FALSE(fs::exists(testFmu(2, "LagArray")));  // FMI 2 has no arrays
  EXPECT_NE(tokenOf(2, "Lag"), tokenOf(3, "Lag"));
  EXPECT_NE(tokenOf(3, "Lag"), tokenOf(3, "LagOnce"));
}

// ================= the variants =================

// Runs `body` in a child; returns its wait status.
template <class Body>
int inChild(Body body) {
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

void stepCrashFmuTo(double t_final) {
  Fmu3 f("LagCrash");
  f.inst = f.instantiateCs(tokenOf(3, "LagCrash"));
  if (!f.inst) _exit(3);
  f.set(TRIP, 0.5);
  if (f.init() != fmi3OK) _exit(4);
  for (int n = 0; (n + 1) * 0.1 <= t_final + 1e-9; ++n)
    if (f.step(n * 0.1, 0.1) != fmi3OK) _exit(5);
}

TEST(TestFmuVariants, CrashRaisesSigsegvAtTripTime) {
  const int before = inChild([] { stepCrashFmuTo(0.4); });
  EXPECT_TRUE(WIFEXITED(before) && WEXITSTATUS(before) == 0) << "status " << before;
  const int after = inChild([] { stepCrashFmuTo(0.6); });
  ASSERT_TRUE(WIFSIGNALED(after)) << "status " << after;
  EXPECT_EQ(WTERMSIG(after), SIGSEGV);
  // FMI 2, model exchange: the trip comes with fmi2SetTime.
  const int me = inChild([] {
    Fmu2 f("LagCrash");
    f.inst = f.instantiate(fmi2ModelExchange, tokenOf(2, "LagCrash"));
    if (!f.inst || f.set(TRIP, 0.25) != fmi2OK || f.init() != fmi2OK) _exit(3);
    auto* setTime = f.lib.fn<fmi2SetTimeTYPE>("fmi2SetTime");
    setTime(f.inst, 0.2);
    setTime(f.inst, 0.3);
  });
  ASSERT_TRUE(WIFSIGNALED(me)) << "status " << me;
  EXPECT_EQ(WTERMSIG(me), SIGSEGV);
}

TEST(TestFmuVariants, HangSleepsInDoStepAfterTripTime) {
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fd[0]);
    Fmu3 f("LagHang");
    f.inst = f.instantiateCs(tokenOf(3, "LagHang"));
    if (!f.inst || f.set(TRIP, 0.3) != fmi3OK || f.init() != fmi3OK || f.step(0.0, 0.2) != fmi3OK) _exit(3);
    if (write(pipe_fd[1], "s", 1) != 1) _exit(4);  // the step before the trip returned
    f.step(0.2, 0.2);
    _exit(0);
  }
  close(pipe_fd[1]);
  pollfd p{pipe_fd[0], POLLIN, 0};
  ASSERT_EQ(poll(&p, 1, 10000), 1);
  char c = 0;
  EXPECT_EQ(read(pipe_fd[0], &c, 1), 1);
  close(pipe_fd[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the child returned from the hanging doStep, status " << status;
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
}

TEST(TestFmuVariants, OnceRefusesASecondLiveInstance) {
  {
    Fmu3 f("LagOnce");
    const std::string token = tokenOf(3, "LagOnce");
    f.inst = f.instantiateCs(token);
    ASSERT_NE(f.inst, nullptr);
    EXPECT_EQ(f.instantiateMe(token), nullptr);
    EXPECT_NE(f.joinedLog().find("only once per process"), std::string::npos) << f.joinedLog();
    f.freeInstance(f.inst);
    f.inst = f.instantiateMe(token);  // the first one is gone
    EXPECT_NE(f.inst, nullptr);
  }
  {
    Fmu2 f("LagOnce");
    const std::string guid = tokenOf(2, "LagOnce");
    f.inst = f.instantiate(fmi2CoSimulation, guid);
    ASSERT_NE(f.inst, nullptr);
    EXPECT_EQ(f.instantiate(fmi2CoSimulation, guid), nullptr);
    EXPECT_NE(f.joinedLog().find("only once per process"), std::string::npos) << f.joinedLog();
  }
  // The plain Lag has no such limit.
  Fmu3 f;
  const std::string token = tokenOf(3, "Lag");
  f.inst = f.instantiateCs(token);
  fmi3Instance second = f.instantiateCs(token);
  EXPECT_NE(f.inst, nullptr);
  EXPECT_NE(second, nullptr);
  if (second) f.freeInstance(second);
}

}  // namespace
