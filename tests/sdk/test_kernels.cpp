// One step law for both modes (sdk/codegen.hpp): the std plugin's Gain, Sum and Integrator run
// their kernels through Interpreter in the interpreted plan and through the CodeWriter, with the
// text of the plugin's KERNELS, in the accelerated one, bit for bit; a block registered
// in-process has no KERNELS, and writing a kernel call is then a clear error.
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "superblock/sdk.hpp"
#include "superblock/testing.hpp"

namespace sdktest {
inline void twice(const double* u, double* y, long n) {
  for (long i = 0; i < n; ++i) y[i] = 2.0 * u[i];
}
}  // namespace sdktest

namespace {

using namespace superblock;
namespace sbt = superblock::testing;
namespace fs = std::filesystem;

const fs::path kStd = fs::path(SUPERBLOCK_PLUGIN_DIR) / "libsuperblock_std.so";

// Each test its own accelerator cache.
class Kernels : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path cache = fs::path(SUPERBLOCK_BINARY_DIR) / "test-scratch" /
                           ("sdk-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(cache);
    ::setenv("SUPERBLOCK_CACHE_DIR", cache.c_str(), 1);
  }
  void TearDown() override { ::unsetenv("SUPERBLOCK_CACHE_DIR"); }
};

// The same bench run interpreted and accelerated: the same bits, and what accelerate() inlined.
AccelerateReport sameInBothModes(const std::string& type, const nlohmann::json& params,
                                 const std::map<std::string, sbt::Signal>& inputs, const std::string& solver = "rk4") {
  const sbt::Result a = sbt::Bench(type, params, {.plugins = {kStd}, .solver = solver}).run(inputs, 1.0, 0.01);
  const sbt::Result b = sbt::Bench(type, params, {.plugins = {kStd}, .solver = solver, .accelerate = true}).run(inputs, 1.0, 0.01);
  EXPECT_TRUE(a.complete());
  EXPECT_EQ(sbt::difference(a, b), "") << type;
  EXPECT_FALSE(a.accelerated);
  return b.accelerated.value_or(AccelerateReport{});
}

TEST_F(Kernels, ScalarGainInlined) {
  const AccelerateReport r = sameInBothModes("Gain", {{"K", -2.5}}, {{"u", sbt::function([](double t) { return std::sin(7 * t); })}});
  EXPECT_EQ(r.inlined, 1);  // the Gain's output; the bench's source is called
  EXPECT_EQ(r.called, 1);
}

TEST_F(Kernels, MatrixGainDeclinesAndIsCalled) {
  const AccelerateReport r = sameInBothModes("Gain", {{"K", {{1.0, 2.0}, {-3.0, 0.5}}}},
                                             {{"u", sbt::concat({sbt::function([](double t) { return t; }), sbt::constant(2.0)})}});
  EXPECT_EQ(r.inlined, 0);
  EXPECT_EQ(r.called, 2);
}

TEST_F(Kernels, SumOfWideAndScalarInputsInlined) {
  const AccelerateReport r = sameInBothModes(
      "Sum", {{"signs", "+-+"}},
      {{"u1", sbt::constant({1.0, 2.0, 3.0})}, {"u2", sbt::function([](double t) { return 0.1 * t; })},
       {"u3", sbt::table({{0.0, 0.0}, {0.5, 1.0}, {0.5, -1.0}, {1.0, 0.0}})}});
  EXPECT_EQ(r.inlined, 1);
}

TEST_F(Kernels, LimitedIntegratorInlinedWithItsMetric) {
  for (const char* solver : {"rk4", "euler"}) {
    const auto u = sbt::concat({sbt::function([](double t) { return 2 * std::cos(5 * t); }), sbt::step(0.3, 1.0, -2.0)});
    const nlohmann::json limited = {{"x0", {0.1, -0.2}}, {"lower", -0.3}, {"upper", 0.3}};
    const AccelerateReport r = sameInBothModes("Integrator", limited, {{"u", u}}, solver);
    EXPECT_EQ(r.inlined, 4) << solver;  // output at major steps and at stages, derivatives, update
    const sbt::Result y = sbt::Bench("Integrator", limited, {.plugins = {kStd}, .solver = solver}).run({{"u", u}}, 1.0, 0.01);
    EXPECT_GT(y.metrics()["limited_steps"].get<long>(), 10) << solver;
    EXPECT_EQ(y.series("y", 0).max(), 0.3) << solver;  // x0 + 0.4 sin(5 t), clamped
  }
}

// A loop of inlined blocks only: the plan steps itself, nothing is called; x' = -3 x.
TEST_F(Kernels, LoopOfInlinedBlocksCallsNothing) {
  const nlohmann::json doc = {
      {"format", "superblock/1"},
      {"simulation", {{"t_final", 1.0}, {"step", 0.001}}},
      {"blocks", {{{"id", "i"}, {"type", "Integrator"}, {"params", {{"x0", 1.0}}}},
                  {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", 2.0}}}},
                  {{"id", "s"}, {"type", "Sum"}, {"params", {{"signs", "--"}}}}}},
      {"connections", nlohmann::json::array({nlohmann::json::array({"i.y", "k.u"}), nlohmann::json::array({"k.y", "s.u1"}),
                                             nlohmann::json::array({"i.y", "s.u2"}), nlohmann::json::array({"s.y", "i.u"})})},
      {"log", {{{"signal", "i.y"}, {"name", "x"}}}}};
  const sbt::Result a = sbt::run(doc, {.plugins = {kStd}});
  const sbt::Result b = sbt::run(doc, {.plugins = {kStd}, .accelerate = true});
  EXPECT_EQ(sbt::difference(a, b), "");
  EXPECT_NEAR(a.at("x", 1.0), std::exp(-3.0), 1e-12);
  ASSERT_TRUE(b.accelerated);
  EXPECT_EQ(b.accelerated->called, 0);
  EXPECT_GT(b.accelerated->inlined, 4);
}

// y = 2 u through a kernel of the test: interpreted it runs; its accelerated plan cannot be
// written, the type having no kernel text (KERNELS are a plugin's).
class Twice final : public Block, public GeneratesCode {
 public:
  static auto declare() {
    return Declaration<Twice>("Twice", "math", "y = 2 u").input("u", "in").output("y", "2 u").sameWidthAs("u");
  }
  void initialize(const InitContext&) override { n_ = outputWidth(0); }
  template <class L>
  void law(L& l) {
    l.call(SUPERBLOCK_KERNEL(sdktest::twice), l.inputs(0), l.outputs(0), l.constant(n_));
  }
  bool writeCode(Method m, CodeWriter& w) override { return m == Method::Output && (law(w), true); }
  void output(const StepContext& ctx) override {
    Interpreter l(*this, ctx);
    law(l);
  }

 private:
  long n_ = 0;
};

TEST_F(Kernels, InProcessBlockHasNoKernelText) {
  Registry registry;
  registry.add<Twice>();
  const auto u = sbt::constant({1.5, -4.0});
  const sbt::Result y = sbt::Bench("Twice", {}, {.registry = &registry}).run({{"u", u}}, 0.1, 0.1);
  EXPECT_EQ(y.at("y", 0.1, 1), -8.0);
  const Error e = sbt::errorOf([&] { sbt::Bench("Twice", {}, {.registry = &registry, .accelerate = true}).run({{"u", u}}, 0.1, 0.1); },
                               ErrorCode::Internal);
  EXPECT_EQ(e.message(), "block type 'Twice' wrote code with a kernel call, but its plugin has no KERNELS");
  EXPECT_EQ(e.where().block_path, sbt::Bench::kBlock);
}

}  // namespace
