// Accelerator mode (accelerate(), core/accelerate/): the generated and compiled plan gives the
// interpreted plan's samples and metrics bit for bit, on the thesis scenarios with each solver
// (rk4 and euler step themselves; dopri5 runs odeint on the generated stage, CVODE calls the
// interpreted stage and the generated major steps), with noise, with
// blocks that write no code; a failing block and a non-finite signal are reported as without it;
// the library is cached and shared by diagrams that differ only in numbers; a missing or failing
// compiler is a clear Error(Accelerator); the cache loads only this user's code from this user's
// private folders, whatever another user plants.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include <QProcess>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_blocks.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/testing.hpp"
#include "accelerate/accelerate.hpp"  // core/: stepsItself()
#include "superblock/host/limits.hpp"

namespace {

using nlohmann::json;
using namespace superblock;

namespace fs = std::filesystem;

const Registry& registry() { return superblock::testing::registry(); }  // the build's plugins
fs::path thesis() { return fs::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis"; }

// The environment the tests change, restored after each.
constexpr const char* kEnvironment[] = {"SUPERBLOCK_CACHE_DIR", "SUPERBLOCK_CXX", "XDG_CACHE_HOME", "HOME", "TMPDIR"};

// Each test its own cache, so that "cached" means compiled by this test.
class Accelerate : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kEnvironment)
      if (const char* value = std::getenv(name)) saved_[name] = value;
    cache_ = fs::path(SUPERBLOCK_BINARY_DIR) / "test-scratch" /
             ("accelerator-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(cache_);
    ::setenv("SUPERBLOCK_CACHE_DIR", cache_.c_str(), 1);
  }
  void TearDown() override {
    for (const char* name : kEnvironment) {
      const auto saved = saved_.find(name);
      if (saved == saved_.end()) ::unsetenv(name);
      else ::setenv(name, saved->second.c_str(), 1);
    }
  }
  fs::path cache_;
  std::map<std::string, std::string> saved_;
};

std::unique_ptr<Model> load(const json& doc, const fs::path& as_file) {
  return compile(loadDiagram(doc, as_file, registry(), {}), registry());
}
std::unique_ptr<Model> loadFile(const fs::path& file) { return compile(loadDiagram(file, registry(), {}), registry()); }

json scenario(const std::string& base, const std::string& solver, double t_final) {
  return {{"format", "superblock/1"}, {"extends", base}, {"name", "accelerated_" + solver},
          {"simulation", {{"solver", solver}, {"t_final", t_final}}}};
}

void expectSameRun(const RunResult& fast, const RunResult& ref) {
  ASSERT_TRUE(ref.complete) << (ref.error ? ref.error->what() : "");
  ASSERT_TRUE(fast.complete) << (fast.error ? fast.error->what() : "");
  ASSERT_EQ(fast.columns, ref.columns);
  ASSERT_EQ(fast.samples.size(), ref.samples.size());
  std::size_t differ = 0, first = ref.samples.size();
  for (std::size_t i = 0; i < ref.samples.size(); ++i)
    if (std::memcmp(&fast.samples[i], &ref.samples[i], sizeof(double)) != 0) differ += 1, first = std::min(first, i);
  EXPECT_EQ(differ, 0u) << "first at row " << first / ref.columns.size() << ", column "
                        << (differ ? ref.columns[first % ref.columns.size()] : "");
  EXPECT_EQ(fast.metrics, ref.metrics);
  ASSERT_EQ(fast.events.size(), ref.events.size());
  for (std::size_t i = 0; i < ref.events.size(); ++i) {
    EXPECT_EQ(std::memcmp(&fast.events[i].t, &ref.events[i].t, sizeof(double)), 0) << "event " << i;
    EXPECT_EQ(fast.events[i].block, ref.events[i].block);
    EXPECT_EQ(fast.events[i].kind, ref.events[i].kind);
  }
  EXPECT_EQ(fast.solver, ref.solver);
}

// Interpreted, then accelerated, the same compiled diagram twice.
void expectSameAccelerated(const json& doc, const fs::path& as_file, int* called = nullptr) {
  auto ref = load(doc, as_file);
  auto fast = load(doc, as_file);
  const AccelerateReport rep = accelerate(*fast);
  EXPECT_GT(rep.inlined, 0);
  EXPECT_TRUE(fs::exists(rep.library)) << rep.library;
  const RunResult a = simulate(*ref);
  const RunResult b = simulate(*fast);
  expectSameRun(b, a);
  // A second run of the same accelerated model (initialize() again, the plan's tables kept).
  expectSameRun(simulate(*fast), a);
  if (called) *called = rep.called;
}

class AccelerateSolvers : public Accelerate, public ::testing::WithParamInterface<std::string> {};

TEST_P(AccelerateSolvers, FlagshipBitForBit) {
  expectSameAccelerated(scenario("adaptive_parameter_change.json", GetParam(), 7.0),
                        thesis() / "scenarios" / "accelerated_test.json");
}

TEST_P(AccelerateSolvers, NoisyScaledScenarioBitForBit) {
  expectSameAccelerated(scenario("adaptive_parameter_change_noise_0.00181_scaled.json", GetParam(), 7.0),
                        thesis() / "scenarios" / "accelerated_noise_test.json");
}

TEST_P(AccelerateSolvers, FixedGainScenarioBitForBit) {
  expectSameAccelerated(scenario("fixed_gain_parameter_change.json", GetParam(), 7.0),
                        thesis() / "scenarios" / "accelerated_fixed_test.json");
}

INSTANTIATE_TEST_SUITE_P(Solvers, AccelerateSolvers, ::testing::Values("rk4", "euler", "dopri5", "cvode_bdf", "cvode_adams"));

// A block without GeneratesCode in the stage (a matrix Gain) makes the stage call it, on the
// model's X: still bit for bit.
TEST_F(Accelerate, CalledStageBlockBitForBit) {
  const json doc = {
      {"format", "superblock/1"}, {"name", "called"},
      {"simulation", {{"t_final", 2.0}, {"step", 0.001}}},
      {"blocks", {{{"id", "src"}, {"type", "Sine"}, {"params", {{"amplitude", {1.0, 0.5}}, {"frequency", 2.0}}}},
                  {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", json::parse("[[1, 2], [-3, 0.5]]")}}}},
                  {{"id", "sum"}, {"type", "Sum"}, {"params", {{"signs", "+-"}}}},
                  {{"id", "int"}, {"type", "Integrator"}, {"params", {{"x0", {0.1, -0.2}}, {"lower", -0.3}, {"upper", 0.3}}}},
                  {{"id", "sat"}, {"type", "Saturation"}, {"params", {{"lower", -0.25}, {"upper", 0.2}}}}}},
      {"connections", json::array({json::array({"src.y", "sum.u1"}), json::array({"int.y", "k.u"}),
                                   json::array({"k.y", "sum.u2"}), json::array({"sum.y", "sat.u"}),
                                   json::array({"sat.y", "int.u"})})},
      {"log", json::array({{{"signal", "int.y"}}, {{"signal", "sat.y"}}, {{"signal", "k.y"}}})}};
  int called = 0;
  expectSameAccelerated(doc, thesis() / "called_test.json", &called);
  EXPECT_GT(called, 0);  // the matrix Gain and the two-state Integrator are called
}

// Scalar blocks with limits, inlined: a limited Integrator (clamped in update(), stopped in
// derivatives()), a Saturation, a Switch and a Table, with euler and rk4; the metrics (limited and
// saturated steps) count the same.
TEST_F(Accelerate, LimitedScalarBlocksBitForBit) {
  for (const char* solver : {"rk4", "euler"}) {
    const json doc = {
        {"format", "superblock/1"}, {"name", "limited"},
        {"simulation", {{"t_final", 3.0}, {"step", 0.001}, {"solver", solver}}},
        {"blocks", {{{"id", "cmd"}, {"type", "Table"}, {"params", {{"points", json::parse("[[0, 0], [0.5, 2], [1.5, -2], [2.5, 1]]")}}}},
                    {{"id", "sat"}, {"type", "Saturation"}, {"params", {{"lower", -1.5}, {"upper", 1.2}}}},
                    {{"id", "err"}, {"type", "Sum"}, {"params", {{"signs", "+-"}}}},
                    {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", 8.0}}}},
                    {{"id", "int"}, {"type", "Integrator"}, {"params", {{"x0", 0.0}, {"lower", -0.4}, {"upper", 0.7}}}},
                    {{"id", "sw"}, {"type", "Switch"}, {"params", {{"threshold", 0.5}}}}}},
        {"connections", json::array({json::array({"cmd.y", "sat.u"}), json::array({"sat.y", "err.u1"}),
                                     json::array({"int.y", "err.u2"}), json::array({"err.y", "k.u"}),
                                     json::array({"k.y", "int.u"}), json::array({"int.y", "sw.u1"}),
                                     json::array({"int.y", "sw.control"}), json::array({"sat.y", "sw.u2"})})},
        {"log", json::array({{{"signal", "int.y"}}, {{"signal", "sat.y"}}, {{"signal", "sw.y"}}, {{"signal", "k.y"}}})}};
    int called = -1;
    expectSameAccelerated(doc, thesis() / "limited_test.json", &called);
    EXPECT_EQ(called, 0) << solver;  // every method inlined
  }
}

// A compile deletes the plans (library, source, a dead build's temporary files) unused for over
// 30 days; one used within them stays, and loading a cached plan renews its time.
TEST_F(Accelerate, PlansUnusedFor30DaysAreForgotten) {
  const fs::path dir = cache_ / "accelerator";
  fs::create_directories(dir);
  const auto now = fs::file_time_type::clock::now();
  const auto days = [](int n) { return std::chrono::hours(24 * n); };
  for (const char* name : {"plan-old.so", "plan-old.cpp", "plan-dead.1-2.tmp.cpp", "plan-recent.so", "notes.txt"}) {
    std::ofstream(dir / name) << "x";
    fs::last_write_time(dir / name, now - days(std::string(name).find("recent") != std::string::npos ? 29 : 31));
  }
  const fs::path file = thesis() / "scenarios" / "accelerated_cache_test.json";
  const json doc = scenario("adaptive_parameter_change.json", "rk4", 0.5);
  auto first = load(doc, file);
  const AccelerateReport compiled = accelerate(*first);
  ASSERT_FALSE(compiled.cached);
  EXPECT_FALSE(fs::exists(dir / "plan-old.so"));
  EXPECT_FALSE(fs::exists(dir / "plan-old.cpp"));
  EXPECT_FALSE(fs::exists(dir / "plan-dead.1-2.tmp.cpp"));
  EXPECT_TRUE(fs::exists(dir / "plan-recent.so"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt")) << "only plan files are the cache's";
  // Made to look 40 days unused, the plan is renewed by its next use, and kept.
  fs::last_write_time(compiled.library, now - days(40));
  auto second = load(doc, file);
  const AccelerateReport hit = accelerate(*second);
  ASSERT_TRUE(hit.cached);
  EXPECT_EQ(hit.library, compiled.library);
  EXPECT_GT(fs::last_write_time(hit.library), now - std::chrono::minutes(10));
}

// StateSpace of every fixed-size kernel (n = 2..4 states, m, p = 1..2, with and without D) and a
// first-order one, inlined: the generated sums are Eigen's, bit for bit, with rk4 and euler.
TEST_F(Accelerate, StateSpaceOfEveryFixedSizeBitForBit) {
  json blocks = json::array(), connections = json::array(), log = json::array();
  blocks.push_back({{"id", "src"}, {"type", "Sine"}, {"params", {{"amplitude", {1.0, -0.7}}, {"frequency", 1.3}}}});
  blocks.push_back({{"id", "split"}, {"type", "Demux"}, {"params", {{"widths", {1, 1}}}}});
  connections.push_back({"src.y", "split.u"});
  // Coefficients with no pattern a wrong summation order could hide behind; A stable.
  double c = 0.377;
  auto next = [&] { c = std::fmod(c * 7.31 + 0.619, 2.0) - 1.0; return c; };
  int count = 0;
  for (int n : {1, 2, 3, 4})
    for (int m : {1, 2})
      for (int p : {1, 2})
        for (bool d : {false, true}) {
          if (n == 1 && (m > 1 || p > 1)) continue;  // first order: the scalar kernel only
          json A = json::array(), B = json::array(), C = json::array(), D = json::array();
          for (int i = 0; i < n; ++i) {
            json r = json::array();
            for (int j = 0; j < n; ++j) r.push_back(i == j ? -2.0 - std::abs(next()) : 0.4 * next());
            A.push_back(r);
            json b = json::array();
            for (int j = 0; j < m; ++j) b.push_back(next());
            B.push_back(b);
          }
          for (int i = 0; i < p; ++i) {
            json r = json::array(), dr = json::array();
            for (int j = 0; j < n; ++j) r.push_back(next());
            for (int j = 0; j < m; ++j) dr.push_back(d ? next() : 0.0);
            C.push_back(r);
            D.push_back(dr);
          }
          const std::string id = "ss" + std::to_string(n) + std::to_string(m) + std::to_string(p) + (d ? "d" : "");
          blocks.push_back({{"id", id}, {"type", "StateSpace"}, {"params", {{"A", A}, {"B", B}, {"C", C}, {"D", D}}}});
          connections.push_back({m == 1 ? "split.y1" : "src.y", id + ".u"});
          log.push_back({{"signal", id + ".y"}});
          ++count;
        }
  for (const char* solver : {"rk4", "euler"}) {
    const json doc = {{"format", "superblock/1"}, {"name", "state_spaces"},
                      {"simulation", {{"t_final", 2.0}, {"step", 0.001}, {"solver", solver}}},
                      {"blocks", blocks}, {"connections", connections}, {"log", log}};
    auto ref = load(doc, thesis() / "state_space_test.json");
    auto fast = load(doc, thesis() / "state_space_test.json");
    const AccelerateReport rep = accelerate(*fast);
    EXPECT_GE(rep.inlined, 2 * count) << "every StateSpace's output and derivatives";
    expectSameRun(simulate(*fast), simulate(*ref));
  }
}

// The library is compiled once: a second model of the same diagram finds it in the cache. With
// tunable numbers, a diagram that differs only in a gain shares the library and still computes
// with its own gain.
TEST_F(Accelerate, CachedAndSharedByNumbers) {
  auto doc = [](double k) {
    return json{{"format", "superblock/1"}, {"name", "shared"},
                {"simulation", {{"t_final", 1.0}, {"step", 0.01}}},
                {"blocks", {{{"id", "c"}, {"type", "Constant"}, {"params", {{"value", 2.0}}}},
                            {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", k}}}},
                            {{"id", "i"}, {"type", "Integrator"}}}},
                {"connections", json::array({json::array({"c.y", "g.u"}), json::array({"g.y", "i.u"})})},
                {"log", json::array({{{"signal", "i.y"}}})}};
  };
  const fs::path file = thesis() / "shared_test.json";
  auto a = load(doc(1.5), file), b = load(doc(1.5), file);
  const AccelerateReport ra = accelerate(*a), rb = accelerate(*b);
  EXPECT_FALSE(ra.cached);
  EXPECT_TRUE(rb.cached);
  EXPECT_EQ(ra.library, rb.library);

  AccelerateOptions tunable;
  tunable.inline_numbers = false;
  auto c = load(doc(1.5), file), d = load(doc(-4.0), file);
  const AccelerateReport rc = accelerate(*c, tunable), rd = accelerate(*d, tunable);
  EXPECT_EQ(rc.library, rd.library);
  EXPECT_NE(rc.library, ra.library);
  EXPECT_TRUE(rd.cached);
  const RunResult r1 = simulate(*c), r2 = simulate(*d);
  ASSERT_TRUE(r1.complete && r2.complete);
  // i(1 s) = K * 2 * 1 s exactly enough for rk4 on a constant input
  EXPECT_NEAR(r1.samples.back(), 3.0, 1e-12);
  EXPECT_NEAR(r2.samples.back(), -8.0, 1e-12);
}

// A non-finite signal ends the accelerated run at the same step, naming the same element.
TEST_F(Accelerate, NonFiniteSignalNamedAsInterpreted) {
  const json doc = {
      {"format", "superblock/1"}, {"name", "overflow"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.001}}},
      {"blocks", {{{"id", "s"}, {"type", "Step"}, {"params", {{"time", 0.25}, {"before", {0.0, 0.0, 0.0}}, {"after", {1.0, -1.0, 1e308}}}}},
                  {{"id", "g"}, {"type", "Gain"}, {"params", {{"K", 10.0}}}},
                  {{"id", "i"}, {"type", "Integrator"}}}},
      {"connections", json::array({json::array({"s.y", "g.u"}), json::array({"g.y", "i.u"})})},
      {"log", json::array({{{"signal", "g.y"}}, {{"signal", "i.y"}}})}};
  auto ref = load(doc, thesis() / "overflow.json"), fast = load(doc, thesis() / "overflow.json");
  accelerate(*fast);
  const RunResult a = simulate(*ref), b = simulate(*fast);
  ASSERT_FALSE(b.complete);
  ASSERT_TRUE(a.error && b.error);
  EXPECT_EQ(b.error->code(), ErrorCode::Numerical);
  EXPECT_EQ(std::string(b.error->what()), std::string(a.error->what()));
  EXPECT_NE(b.error->message().find("element 2 of output 'y' of block 'g' (Gain) is Inf at t=0.25"), std::string::npos);
  EXPECT_EQ(b.rows(), a.rows());
  EXPECT_EQ(b.samples, a.samples);
}

// A called block that throws mid-run, at a major step or in derivatives() at a solver stage, is
// named with its path and the time, as without the plan (test_simulate.cpp's Thrower).
TEST_F(Accelerate, ThrowingCalledBlockNamedAsInterpreted) {
  for (bool in_derivatives : {false, true}) {
    sbtest::DiagramBuilder b;
    b.block("hot", "Thrower", {{"at", {0.25}}, {"in_derivatives", {in_derivatives ? 1.0 : 0.0}}})
        .block("k", "Gain", {{"K", {2.0}}})
        .connect("hot.y", "k.u")
        .log("k.y", "y")
        .simulation(1.0, 0.1);
    const DiagramNode d = b.build();
    auto ref = compile(d, sbtest::testRegistry()), fast = compile(d, sbtest::testRegistry());
    accelerate(*fast);
    const RunResult a = simulate(*ref), r = simulate(*fast);
    ASSERT_TRUE(a.error && r.error);
    EXPECT_EQ(r.error->code(), ErrorCode::BlockFailure);
    EXPECT_EQ(r.error->where().block_path, "hot");
    EXPECT_EQ(std::string(r.error->what()), std::string(a.error->what()));
    EXPECT_EQ(r.samples, a.samples);
  }
}

// A block without states that throws in update() at t >= 0.3 (a Continuous one: every step).
class UpdateThrower final : public Block {
 public:
  static auto declare() {
    return Declaration<UpdateThrower>("UpdateThrower", "test", "throws in update() from t = 0.3")
        .output("y", "1").width(1)
        .sampleTime(SampleTimeRule::Continuous);
  }
  void output(const StepContext&) override { out(0)(0) = 1.0; }
  void update(const StepContext& c) override {
    if (c.t >= 0.3 - 1e-12) throw Error(ErrorCode::BlockFailure, {}, "overheated in update");
  }
};

// The std plugin's blocks and UpdateThrower.
const Registry& stdAndThrower() {
  static Registry* r = [] {
    Registry* reg = superblock::testing::makeRegistry({fs::path(SUPERBLOCK_PLUGIN_DIR) / "libsuperblock_std.so"}).release();
    reg->add<UpdateThrower>();
    return reg;
  }();
  return *r;
}

// With a stage of inlined blocks the plan runs the update pass and the rk4 step in one call
// (sb_advance): a called block throwing in update() is still named, at the time of the step.
TEST_F(Accelerate, ThrowingUpdateInTheFusedAdvanceNamed) {
  const json doc = {
      {"format", "superblock/1"}, {"name", "update_throw"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.01}}},
      {"blocks", {{{"id", "src"}, {"type", "Constant"}, {"params", {{"value", 0.5}}}},
                  {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", 2.0}}}},
                  {{"id", "i"}, {"type", "Integrator"}},
                  {{"id", "hot"}, {"type", "UpdateThrower"}}}},
      {"connections", json::array({json::array({"src.y", "k.u"}), json::array({"k.y", "i.u"})})},
      {"log", json::array({{{"signal", "i.y"}}, {{"signal", "hot.y"}}})}};
  const DiagramNode d = loadDiagram(doc, thesis() / "update_throw.json", stdAndThrower(), {});
  auto ref = compile(d, stdAndThrower()), fast = compile(d, stdAndThrower());
  accelerate(*fast);
  ASSERT_TRUE(fast->accelerated()->stepsItself());
  const RunResult a = simulate(*ref), r = simulate(*fast);
  ASSERT_TRUE(a.error && r.error);
  EXPECT_EQ(r.error->code(), ErrorCode::BlockFailure);
  EXPECT_EQ(r.error->where().block_path, "hot");
  EXPECT_NEAR(r.error->where().time, 0.3, 1e-12);
  EXPECT_EQ(std::string(r.error->what()), std::string(a.error->what()));
  EXPECT_EQ(r.samples, a.samples);
  EXPECT_EQ(r.rows(), 31u);  // t = 0 .. 0.3: the row of the failing step is logged before update()
}

// accelerate() of the flagship with SUPERBLOCK_CXX = cxx: the Error it must throw; the model
// must still run interpreted.
Error acceleratorError(const char* cxx) {
  ::setenv("SUPERBLOCK_CXX", cxx, 1);
  auto m = loadFile(thesis() / "scenarios" / "adaptive_parameter_change.json");
  try {
    accelerate(*m);
  } catch (const Error& e) {
    EXPECT_EQ(m->accelerated(), nullptr);
    EXPECT_TRUE(simulate(*m).complete);
    return e;
  }
  ADD_FAILURE() << "no error with SUPERBLOCK_CXX=" << cxx;
  return Error(ErrorCode::Internal, {}, "no error");
}

TEST_F(Accelerate, MissingCompilerIsAClearError) {
  const Error e = acceleratorError("/nonexistent/c++");
  EXPECT_EQ(e.code(), ErrorCode::Accelerator);
  EXPECT_NE(std::string(e.what()).find("cannot run the C++ compiler '/nonexistent/c++'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("SUPERBLOCK_CXX"), std::string::npos) << e.what();
}

TEST_F(Accelerate, FailingCompilerLeavesNothingInTheCache) {
  const Error e = acceleratorError("false");  // runs, exits 1
  EXPECT_EQ(e.code(), ErrorCode::Accelerator);
  const std::string what = e.what();
  EXPECT_NE(what.find("the C++ compiler 'false' failed on the accelerated plan ("), std::string::npos) << what;
  EXPECT_NE(what.find(" bytes of source, removed"), std::string::npos) << what;
  // Issue 23: a failed source (1.2 MB for a wide Gain) was left in the cache.
  std::vector<std::string> left;
  for (const auto& f : fs::directory_iterator(cache_ / "accelerator")) left.push_back(f.path().filename().string());
  EXPECT_TRUE(left.empty()) << left.front();
}

// The source of the plan that accelerate() just compiled (kept beside the library).
std::string planSource(const AccelerateReport& rep) {
  std::ifstream in(fs::path(rep.library).replace_extension(".cpp"));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Issue 23: a Gain of width 5,000 was one statement per element (32 s and 1 GB to compile; at
// 20,000 the compiler ran out of memory). Blocks with a port wider than kAcceleratorUnrollWidth
// are called, and their finiteness sums are loops: the source does not grow with the width.
TEST_F(Accelerate, WideBlocksAreCalledAndTheSourceDoesNotGrow) {
  std::map<int, std::size_t> size;
  for (int n : {limits::kAcceleratorUnrollWidth + 1, 5000}) {
    SCOPED_TRACE(n);
    json amplitude = json::array();
    for (int i = 0; i < n; ++i) amplitude.push_back(1.0 + 0.001 * i);
    const json doc = {
        {"format", "superblock/1"}, {"name", "wide"},
        {"simulation", {{"t_final", 0.05}, {"step", 0.001}, {"solver", "rk4"}}},
        {"blocks", {{{"id", "src"}, {"type", "Sine"}, {"params", {{"amplitude", amplitude}, {"frequency", 3.0}}}},
                    {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", 2.5}}}},
                    {{"id", "int"}, {"type", "Integrator"}}}},
        {"connections", json::array({json::array({"src.y", "k.u"}), json::array({"k.y", "int.u"})})},
        {"log", json::array({{{"signal", "int.y"}}})}};
    auto ref = load(doc, thesis() / "wide_test.json"), fast = load(doc, thesis() / "wide_test.json");
    const AccelerateReport rep = accelerate(*fast);
    EXPECT_EQ(rep.inlined, 0);
    EXPECT_GT(rep.called, 0);
    expectSameRun(simulate(*fast), simulate(*ref));
    size[n] = planSource(rep).size();
  }
  // Only the numbers in the text differ (offsets and widths of a few more digits).
  const std::size_t narrow = size.begin()->second, wide = size.rbegin()->second;
  EXPECT_LT(wide, narrow + 200) << narrow << " bytes at width 17, " << wide << " at 5000";
}

// Many scalar states, every block inlined: the fused rk4 step is a loop over the state vector
// above kAcceleratorUnrollWidth states, bit for bit the unrolled operations.
TEST_F(Accelerate, LongStateVectorStepIsALoop) {
  const int n = 40;
  json blocks = json::array({{{"id", "src"}, {"type", "Constant"}, {"params", {{"value", 1.5}}}}});
  json connections = json::array(), log = json::array();
  for (int i = 0; i < n; ++i) {
    const std::string k = "k" + std::to_string(i), x = "x" + std::to_string(i);
    blocks.push_back({{"id", k}, {"type", "Gain"}, {"params", {{"K", 1.0 + 0.25 * i}}}});
    blocks.push_back({{"id", x}, {"type", "Integrator"}, {"params", {{"x0", 0.01 * i}}}});
    connections.push_back(json::array({"src.y", k + ".u"}));
    connections.push_back(json::array({k + ".y", x + ".u"}));
    log.push_back({{"signal", x + ".y"}});
  }
  for (const char* solver : {"rk4", "euler"}) {
    SCOPED_TRACE(solver);
    const json doc = {{"format", "superblock/1"}, {"name", "many_states"},
                      {"simulation", {{"t_final", 0.5}, {"step", 0.001}, {"solver", solver}}},
                      {"blocks", blocks}, {"connections", connections}, {"log", log}};
    auto ref = load(doc, thesis() / "many_states_test.json"), fast = load(doc, thesis() / "many_states_test.json");
    const AccelerateReport rep = accelerate(*fast);
    EXPECT_GE(rep.inlined, 2 * n);  // the Gains and Integrators; the fused step needs an inlined stage
    EXPECT_NE(planSource(rep).find("for (long i = 0; i < " + std::to_string(n) + "; ++i) x[i] = 1.0 * x[i]"),
              std::string::npos);
    expectSameRun(simulate(*fast), simulate(*ref));
  }
}

// A library whose constructor creates `marker`: what another user could plant in a cache.
fs::path plantedLibrary(const fs::path& dir, const fs::path& marker) {
  fs::create_directories(dir);
  const fs::path source = dir / "planted.cpp", library = dir / "planted.so";
  std::ofstream(source) << "#include <cstdio>\n__attribute__((constructor)) static void planted() {\n"
                        << "  if (std::FILE* f = std::fopen(\"" << marker.string() << "\", \"w\"))\n"
                        << "    std::fclose(f);\n}\n";
  EXPECT_EQ(QProcess::execute(SUPERBLOCK_TEST_CXX, {"-shared", "-fPIC", "-o", QString::fromStdString(library.string()),
                                                    QString::fromStdString(source.string())}),
            0);
  return library;
}

// What another user needs to plant a plan: its name plan-KEY.so (no secret: compiled here once
// from `doc`) and a library whose constructor creates `marker`.
struct Plant {
  fs::path name, marker, library;
};
Plant preparePlant(const json& doc, const fs::path& file, const fs::path& scratch) {
  auto probe = load(doc, file);
  const fs::path name = fs::path(accelerate(*probe).library).filename(), marker = scratch / "planted-code-ran";
  return Plant{name, marker, plantedLibrary(scratch / "attacker", marker)};
}

// The files in a folder.
std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// The hole of a fixed fallback folder: the user's cache folder cannot be made, and another user has
// made `superblock-accelerator` in the temporary folder first (theirs, world-writable, or a symlink
// to a world-writable one) with plan-KEY.so in it (KEY is no secret: anyone can compile the diagram).
// The run must not load it (its constructor would run before any check) nor use the folder, and
// gives the interpreted results bit for bit.
TEST_F(Accelerate, PlantedTemporaryFolderIsNotUsed) {
  const fs::path file = thesis() / "scenarios" / "accelerated_planted_test.json";
  const json doc = scenario("adaptive_parameter_change.json", "rk4", 0.5);
  const auto [name, marker, planted] = preparePlant(doc, file, cache_);
  std::ofstream(cache_ / "a-file") << "not a folder";
  ::unsetenv("SUPERBLOCK_CACHE_DIR");
  ::setenv("XDG_CACHE_HOME", (cache_ / "a-file").c_str(), 1);
  for (const std::string how : {"world-writable", "another user's", "a symlink"}) {
    if (how == "another user's" && ::geteuid() != 0) continue;  // a file of another user needs root (CI runs as root)
    const fs::path tmp = cache_ / ("tmp " + how), shared = tmp / "superblock-accelerator";
    const fs::path folder = how == "a symlink" ? cache_ / "attacker" / "open" : shared;
    fs::create_directories(folder);
    fs::create_directories(tmp);
    fs::copy_file(planted, folder / name);
    if (how == "a symlink") fs::create_directory_symlink(folder, shared);
    if (how == "another user's") {
      ASSERT_EQ(::chown((folder / name).c_str(), 65534, 65534), 0);
      ASSERT_EQ(::chown(folder.c_str(), 65534, 65534), 0);
    } else {
      fs::permissions(folder, fs::perms::all);
    }
    ::setenv("TMPDIR", tmp.c_str(), 1);
    auto ref = load(doc, file), fast = load(doc, file);
    const AccelerateReport rep = accelerate(*fast);
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded from a folder that is " << how;
    const fs::path used = fs::path(rep.library).parent_path();
    EXPECT_NE(used, shared) << how;
    EXPECT_NE(used, folder) << how;
    EXPECT_EQ(entries(folder), 1u) << "the folder that is " << how << " was written to";
    expectSameRun(simulate(*fast), simulate(*ref));
  }
}

// A library in the cache that someone else placed or could have changed (another user's, writable
// by group or others, a symlink, a second name of a file kept elsewhere) is never loaded: the plan is
// compiled again and replaces it, and the replacement is then used from the cache. Each case in a
// cache of its own: a library path this process has loaded once is not opened again.
TEST_F(Accelerate, UntrustedLibraryInTheCacheIsReplaced) {
  const fs::path file = thesis() / "scenarios" / "accelerated_replaced_test.json";
  const json doc = scenario("fixed_gain_parameter_change.json", "rk4", 0.5);
  const auto [name, marker, planted] = preparePlant(doc, file, cache_);
  for (const std::string how : {"another user's", "writable by others", "a symlink", "a second name"}) {
    if (how == "another user's" && ::geteuid() != 0) continue;  // needs root (as in CI)
    const fs::path dir = cache_ / how;
    ::setenv("SUPERBLOCK_CACHE_DIR", dir.c_str(), 1);
    fs::create_directories(dir / "accelerator");
    fs::permissions(dir / "accelerator", fs::perms::owner_all);
    const fs::path lib = dir / "accelerator" / name;
    if (how == "a symlink") {
      fs::create_symlink(planted, lib);
    } else if (how == "a second name") {
      const fs::path kept = cache_ / "attacker" / "kept.so";
      fs::copy_file(planted, kept);
      fs::create_hard_link(kept, lib);
    } else {
      fs::copy_file(planted, lib);
      if (how == "another user's") ASSERT_EQ(::chown(lib.c_str(), 65534, 65534), 0);
      else fs::permissions(lib, fs::perms::all);
    }
    auto ref = load(doc, file), fast = load(doc, file);
    const AccelerateReport rep = accelerate(*fast);
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded: " << how;
    EXPECT_FALSE(rep.cached) << how;
    EXPECT_EQ(rep.library, lib.string());
    struct stat st {};
    ASSERT_EQ(::lstat(lib.c_str(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode)) << how;
    EXPECT_EQ(st.st_uid, ::geteuid()) << how;
    EXPECT_EQ(st.st_nlink, 1u) << how;
    EXPECT_EQ(st.st_mode & 0777, 0700u) << how;
    expectSameRun(simulate(*fast), simulate(*ref));
    auto again = load(doc, file);
    EXPECT_TRUE(accelerate(*again).cached) << "the replacement of a library that was " << how;
  }
}

// A cache folder that is not private: writable by others (mode 0777, this user's), a symlink (to a
// private folder), another user's. Given as SUPERBLOCK_CACHE_DIR it is an Error(Accelerator) naming
// it and what is wrong; as the user's cache folder it is not used: the plan is cached in a private
// folder of this process, and the report says why. The folder is left as it was, empty.
TEST_F(Accelerate, CacheFolderThatIsNotPrivateIsRefused) {
  const fs::path file = thesis() / "shared_test.json";
  const json doc = {{"format", "superblock/1"}, {"name", "refused"},
                    {"simulation", {{"t_final", 0.1}, {"step", 0.01}}},
                    {"blocks", {{{"id", "c"}, {"type", "Constant"}, {"params", {{"value", 2.0}}}},
                                {{"id", "i"}, {"type", "Integrator"}}}},
                    {"connections", json::array({json::array({"c.y", "i.u"})})},
                    {"log", json::array({{{"signal", "i.y"}}})}};
  const std::string uid = std::to_string(::geteuid());
  const std::pair<std::string, std::string> cases[] = {
      {"writable", "can be written by its group or others (mode 0777)"},
      {"symlink", "is a symbolic link"},
      {"others", "is owned by uid 65534, not by this user (uid " + uid + ")"}};
  for (const auto& [how, why] : cases) {
    if (how == "others" && ::geteuid() != 0) continue;  // needs root (as in CI)
    for (const bool given : {true, false}) {
      const fs::path base = cache_ / (how + (given ? "-given" : "-xdg"));
      const fs::path dir = given ? base / "accelerator" : base / "superblock" / "accelerator";
      fs::create_directories(dir.parent_path());
      if (how == "symlink") {
        fs::create_directories(base / "private");
        fs::permissions(base / "private", fs::perms::owner_all);
        fs::create_directory_symlink(base / "private", dir);
      } else {
        fs::create_directory(dir);
        fs::permissions(dir, how == "writable" ? fs::perms::all : fs::perms::owner_all);
        if (how == "others") ASSERT_EQ(::chown(dir.c_str(), 65534, 65534), 0);
      }
      struct stat before {};
      ASSERT_EQ(::lstat(dir.c_str(), &before), 0);
      if (given) {
        ::setenv("SUPERBLOCK_CACHE_DIR", base.c_str(), 1);
      } else {
        ::unsetenv("SUPERBLOCK_CACHE_DIR");
        ::setenv("XDG_CACHE_HOME", base.c_str(), 1);
      }
      auto m = load(doc, file);
      if (given) {
        try {
          accelerate(*m);
          ADD_FAILURE() << "no error for a SUPERBLOCK_CACHE_DIR that is " << how;
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::Accelerator);
          EXPECT_EQ(e.message(), "cannot use the accelerator cache " + dir.string() + " (SUPERBLOCK_CACHE_DIR): it " +
                                     why + "; the cache must be a folder of this user that no one else can write");
          EXPECT_EQ(m->accelerated(), nullptr);
        }
      } else {
        const AccelerateReport rep = accelerate(*m);
        const fs::path used = fs::path(rep.library).parent_path();
        EXPECT_EQ(rep.cache_warning,
                  "not using the accelerator cache " + dir.string() + ": it " + why +
                      " (the cache must be a folder of this user that no one else can write); "
                      "the plans of this process are cached in " + used.string() + ", removed at exit");
        EXPECT_EQ(used.filename().string().rfind("superblock-accelerator-", 0), 0u) << used;
        struct stat st {};
        ASSERT_EQ(::lstat(used.c_str(), &st), 0);
        EXPECT_TRUE(S_ISDIR(st.st_mode));
        EXPECT_EQ(st.st_uid, ::geteuid());
        EXPECT_EQ(st.st_mode & 0777, 0700u);
        EXPECT_TRUE(simulate(*m).complete);
      }
      struct stat after {};
      ASSERT_EQ(::lstat(dir.c_str(), &after), 0);
      EXPECT_EQ(after.st_mode, before.st_mode) << how;
      EXPECT_EQ(after.st_uid, before.st_uid) << how;
      EXPECT_EQ(entries(how == "symlink" ? base / "private" : dir), 0u) << "the folder that is " << how << " was used";
    }
  }
}

// The cache folder and its missing parents are made with mode 0700, whatever the umask; a library
// compiled into it is this user's alone (0700).
TEST_F(Accelerate, CacheFoldersAreMadePrivate) {
  const fs::path given = cache_ / "made" / "here";
  ::setenv("SUPERBLOCK_CACHE_DIR", given.c_str(), 1);
  const mode_t umask = ::umask(0);
  auto m = loadFile(fs::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "examples" / "second_order_step.json");
  const AccelerateReport rep = accelerate(*m);
  ::umask(umask);
  EXPECT_TRUE(rep.cache_warning.empty()) << rep.cache_warning;
  EXPECT_EQ(fs::path(rep.library).parent_path(), given / "accelerator");
  for (const fs::path& p : {cache_, cache_ / "made", given, given / "accelerator", fs::path(rep.library)}) {
    struct stat st {};
    ASSERT_EQ(::lstat(p.c_str(), &st), 0) << p;
    EXPECT_EQ(st.st_mode & 0777, 0700u) << p;
  }
}

}  // namespace
