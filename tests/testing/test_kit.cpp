// The test kit (superblock/testing.hpp): input signals, the bench and its errors, results and their
// statistics, the comparison of runs, the registries, errorOf and the scratch folder.
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "superblock/sdk.hpp"
#include "superblock/testing.hpp"

namespace {

using namespace superblock;
namespace sbt = superblock::testing;
namespace fs = std::filesystem;

double value(const sbt::Signal& s, double t) {
  double y = 0.0;
  s(t, &y);
  return y;
}

TEST(Signals, Shapes) {
  EXPECT_EQ(value(sbt::constant(2.5), 7.0), 2.5);
  const sbt::Signal v = sbt::constant({1.0, 2.0, 3.0});
  EXPECT_EQ(v.width(), 3);
  double y[3];
  v(0.0, y);
  EXPECT_EQ(y[2], 3.0);
  const sbt::Signal s = sbt::step(0.5, 1.0, -1.0);
  EXPECT_EQ(value(s, 0.49), 1.0);
  EXPECT_EQ(value(s, 0.5), -1.0);
  EXPECT_TRUE(s.held());
  EXPECT_EQ(value(sbt::function([](double t) { return 3 * t; }), 2.0), 6.0);
  EXPECT_FALSE(sbt::function([](double t) { return t; }).held());
}

TEST(Signals, TableInterpolatesHoldsAndJumps) {
  const sbt::Signal t = sbt::table({{0.0, 0.0}, {1.0, 2.0}, {1.0, 5.0}, {2.0, 5.0}});
  EXPECT_EQ(value(t, -1.0), 0.0);
  EXPECT_EQ(value(t, 0.5), 1.0);
  EXPECT_EQ(value(t, 0.999), 1.998);
  EXPECT_EQ(value(t, 1.0), 5.0);  // the second point at a time holds from it on
  EXPECT_EQ(value(t, 9.0), 5.0);
  EXPECT_FALSE(t.held());
  const Error e = sbt::errorOf([] { sbt::table({{1.0, 0.0}, {0.5, 1.0}}); }, ErrorCode::Usage);
  EXPECT_EQ(e.message(), "table(): the times decrease at point 1 (1 then 0.5)");
  sbt::errorOf([] { sbt::table({}); }, ErrorCode::Usage);
}

TEST(Signals, ConcatIsSideBySide) {
  const sbt::Signal c = sbt::concat({sbt::constant({1.0, 2.0}), sbt::step(1.0, 0.0, 4.0)});
  EXPECT_EQ(c.width(), 3);
  EXPECT_TRUE(c.held());
  double y[3];
  c(1.0, y);
  EXPECT_EQ(y[0], 1.0);
  EXPECT_EQ(y[2], 4.0);
  EXPECT_FALSE(sbt::concat({sbt::constant(1.0), sbt::function([](double t) { return t; })}).held());
  EXPECT_EQ(sbt::errorOf([] { sbt::step(0.0, std::vector<double>{1.0}, std::vector<double>{1.0, 2.0}); }).message(),
            "step(): before has 1 elements but after has 2");
}

// dx/dt = u, y = x: what a signal is at the solver stages shows in x.
class Accumulator final : public Block {
 public:
  static auto declare() {
    return Declaration<Accumulator>("Accumulator", "continuous", "dx/dt = u, y = x")
        .input("u", "rate")
        .output("y", "the integral").sameWidthAs("u")
        .feedthrough(none)
        .continuousStates("one per element", [](const Accumulator& b) { return b.inputWidth(0); })
        .metric("width", "the width", [](const Accumulator& b) { return nlohmann::json(b.inputWidth(0)); })
        .sampleTime(SampleTimeRule::Continuous);
  }
  void output(const StepContext&) override { out(0) = x(); }
  void derivatives(const StepContext&) override { dx() = in(0); }
};

// Throws at construction, or at t >= 0.25 in output().
class Fragile final : public Block {
 public:
  static auto declare() {
    return Declaration<Fragile>("Fragile", "test", "fails")
        .param("at_setup", &Fragile::at_setup_, false, "throw in setup()")
        .output("y", "t").width(1)
        .sampleTime(SampleTimeRule::Source);
  }
  void setup(const Params&) {
    if (at_setup_) throw std::runtime_error("boom");
  }
  void output(const StepContext& c) override {
    if (c.t >= 0.25) throw Error(ErrorCode::BlockFailure, {}, "broke");
    out(0)(0) = c.t;
  }

 private:
  bool at_setup_ = false;
};

// y(k) = u(k-1): a discrete block, for the bench's sample_time.
class Delay final : public Block {
 public:
  static auto declare() {
    return Declaration<Delay>("Delay", "discrete", "y(k) = u(k-1)")
        .input("u", "in")
        .output("y", "u one hit ago").sameWidthAs("u")
        .feedthrough(none)
        .discreteStates("one per element", [](const Delay& b) { return b.inputWidth(0); })
        .sampleTime(SampleTimeRule::Discrete);
  }
  void output(const StepContext&) override { out(0) = xd(); }
  void update(const StepContext&) override { xd() = in(0); }
};

const Registry& blocks() {
  static const Registry r = [] {
    Registry reg;
    reg.add<Accumulator>();
    reg.add<Fragile>();
    reg.add<Delay>();
    return reg;
  }();
  return r;
}
const sbt::Options kTest{.registry = &blocks()};

TEST(Bench, HeldSignalsJumpBetweenSteps) {
  sbt::Bench bench("Accumulator", {}, kTest);
  const sbt::Result held = bench.run({{"u", sbt::step(0.5, 0.0, 1.0)}}, 1.0, 0.1);
  EXPECT_EQ(held.at("y", 0.5), 0.0);  // the step ending at 0.5 saw u = 0 at every stage
  EXPECT_NEAR(held.at("y", 1.0), 0.5, 1e-15);
  // The same jump in a table is seen by the last stages of the step that ends at 0.5.
  const sbt::Result seen = bench.run({{"u", sbt::table({{0.0, 0.0}, {0.5, 0.0}, {0.5, 1.0}})}}, 1.0, 0.1);
  EXPECT_NEAR(seen.at("y", 0.5), 0.1 / 6.0, 1e-15);
  EXPECT_EQ(seen.metrics(), nlohmann::json({{"width", 1}}));
}

TEST(Bench, WideInputsAndOutputsByElement) {
  sbt::Bench bench("Accumulator", {}, {.registry = &blocks(), .solver = "euler"});  // x + h u: exact here
  const sbt::Result r = bench.run({{"u", sbt::constant({1.0, -2.0})}}, 1.0, 0.25);
  EXPECT_EQ(r.columns(), (std::vector<std::string>{"time", "y[0]", "y[1]"}));
  EXPECT_EQ(r.at("y", 1.0, 1), -2.0);
  EXPECT_EQ(r.series("y", 1).values, (std::vector<double>{0.0, -0.5, -1.0, -1.5, -2.0}));
  EXPECT_EQ(r.time(), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(r.rows(), 5u);
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.tEnd(), 1.0);
}

TEST(Bench, TheBenchDiagram) {
  sbt::Bench bench("Delay", {}, {.registry = &blocks(), .sample_time = 0.2, .solver = "euler", .seed = 7});
  const nlohmann::json d = bench.diagram({{"u", sbt::constant({1.0, 2.0})}}, 1.0, 0.1);
  EXPECT_EQ(d["simulation"], nlohmann::json({{"t_final", 1.0}, {"step", 0.1}, {"solver", "euler"}, {"seed", 7}}));
  EXPECT_EQ(d["blocks"][0], nlohmann::json({{"id", "block"}, {"type", "Delay"}, {"params", nlohmann::json::object()},
                                            {"sample_time", 0.2}}));
  EXPECT_EQ(d["blocks"][1]["id"], "in_u");
  EXPECT_EQ(d["blocks"][1]["params"], nlohmann::json({{"width", 2}}));
  EXPECT_EQ(d["connections"], nlohmann::json::array({nlohmann::json::array({"in_u.y", "block.u"})}));
  EXPECT_EQ(d["log"], nlohmann::json::array({{{"signal", "block.y"}, {"name", "y"}}}));
  // Discrete at 0.2: the output changes at the hits only.
  const sbt::Result r = bench.run({{"u", sbt::function([](double t) { return t; })}}, 1.0, 0.1);
  const double h = 0.1;  // t = n h
  EXPECT_EQ(r.column("y"), (std::vector<double>{0.0, 0.0, 0.0, 0.0, 2 * h, 2 * h, 4 * h, 4 * h, 6 * h, 6 * h, 8 * h}));
}

TEST(Bench, ErrorsAreTheEnginesLocatedAtTheBenchDiagram) {
  Error e = sbt::errorOf([] { sbt::Bench("Acumulator", {}, kTest); }, ErrorCode::UnknownBlockType);
  EXPECT_NE(e.message().find("did you mean 'Accumulator'?"), std::string::npos) << e.message();
  EXPECT_EQ(e.where().pointer, "/blocks/0/type");
  e = sbt::errorOf([] { sbt::Bench("Accumulator", {{"k", 1}}, kTest); }, ErrorCode::UnknownKey);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/k");
  e = sbt::errorOf([] { sbt::Bench("Fragile", {{"at_setup", true}}, kTest); }, ErrorCode::Plugin);
  EXPECT_EQ(e.message(), "block type 'Fragile' (plugin 'builtin') failed to create: boom");
  EXPECT_EQ(e.where().pointer, "/blocks/0");
  EXPECT_EQ(e.where().file, "test.json");
  sbt::Bench bench("Accumulator", {}, kTest);
  e = sbt::errorOf([&] { bench.run({}, 1.0, 0.1); }, ErrorCode::Connection);
  EXPECT_EQ(e.message(), "input 'block.u' is not connected");
  e = sbt::errorOf([&] { bench.run({{"v", sbt::constant(1.0)}}, 1.0, 0.1); }, ErrorCode::UnknownPort);
  EXPECT_NE(e.message().find("has no input 'v'; did you mean 'u'?"), std::string::npos) << e.message();
}

TEST(Bench, AFailureDuringTheRunEndsItWithTheRowsBefore) {
  const sbt::Result r = sbt::Bench("Fragile", {}, kTest).run({}, 1.0, 0.1);
  EXPECT_FALSE(r.complete());
  ASSERT_TRUE(r.error());
  EXPECT_EQ(r.error()->code(), ErrorCode::BlockFailure);
  EXPECT_EQ(r.error()->where().block_path, "block");
  EXPECT_EQ(r.column("y"), (std::vector<double>{0.0, 0.1, 0.2}));
  const Error e = sbt::errorOf([&] { r.at("y", 0.5); }, ErrorCode::Usage);
  EXPECT_EQ(e.message(), "no row of 'y' was logged at t=0.5 (rows from t=0 to t=0.2)");
}

TEST(Results, ColumnsSeriesAndMetricsByName) {
  const sbt::Result r = sbt::Bench("Accumulator", {}, kTest).run({{"u", sbt::constant(1.0)}}, 1.0, 0.5);
  EXPECT_TRUE(r.has("y"));
  Error e = sbt::errorOf([&] { r.column("yy"); }, ErrorCode::UnknownPort);
  EXPECT_EQ(e.message(), "no column 'yy' in the run; did you mean 'y'? (columns: time, y)");
  e = sbt::errorOf([&] { r.series("y", 1); }, ErrorCode::UnknownPort);
  EXPECT_EQ(e.message(), "'y' has width 1: no element 1");
  EXPECT_EQ(r.metrics("block")["width"], 1);
  e = sbt::errorOf([&] { r.metrics("blok"); }, ErrorCode::UnknownPort);
  EXPECT_EQ(e.message(), "block 'blok' has no metrics in the run; did you mean 'block'? (blocks with metrics: block)");
}

TEST(Results, SeriesStatistics) {
  const sbt::Series s{"s", {0.0, 0.1, 0.2, 0.3}, {1.0, -3.0, 2.0, 4.0}};
  EXPECT_EQ(s.at(0.2), 2.0);
  EXPECT_EQ(s.at(0.1 + 0.2), 4.0);  // 0.30000000000000004: within the slack
  EXPECT_EQ(s.nearest(0.26), 4.0);
  EXPECT_EQ(s.min(), -3.0);
  EXPECT_EQ(s.max(), 4.0);
  EXPECT_EQ(s.maxAbs(), 4.0);
  EXPECT_EQ(s.mean(), 1.0);
  EXPECT_EQ(s.rms(), std::sqrt(7.5));
  const sbt::Series w = s.window(0.1, 0.2);
  EXPECT_EQ(w.values, (std::vector<double>{-3.0, 2.0}));
  EXPECT_EQ(w.time, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(sbt::errorOf([&] { s.window(5.0, 6.0).max(); }, ErrorCode::Usage).message(), "no rows of 's' to take a statistic of");
}

TEST(Results, DifferenceIsBitForBit) {
  sbt::Bench bench("Accumulator", {}, kTest);
  const sbt::Result a = bench.run({{"u", sbt::constant(1.0)}}, 1.0, 0.1);
  EXPECT_EQ(sbt::difference(a, bench.run({{"u", sbt::constant(1.0)}}, 1.0, 0.1)), "");
  const sbt::Result b = bench.run({{"u", sbt::step(0.3, 1.0, 1.0 + 1e-15)}}, 1.0, 0.1);
  EXPECT_EQ(sbt::difference(a, b).rfind("column 'y' differs first at row 4 (t=0.40000000000000002): ", 0), 0u)
      << sbt::difference(a, b);
  EXPECT_EQ(sbt::difference(a, bench.run({{"u", sbt::constant(1.0)}}, 0.5, 0.1)), "the first run logged 11 rows, the second 6");
  RunResult other = a.raw();
  other.metrics["block"]["width"] = 2;
  EXPECT_EQ(sbt::difference(a, sbt::Result(other)).rfind("the metrics differ: ", 0), 0u);
}

TEST(Registries, FromFoldersFilesOrTheDefault) {
  const fs::path dir = SUPERBLOCK_PLUGIN_DIR;
  EXPECT_EQ(fs::canonical(sbt::defaultPluginFolders().back()), fs::canonical(dir));
  ::setenv("SUPERBLOCK_PLUGIN_PATH", "/a:/b", 1);
  const std::vector<fs::path> folders = sbt::defaultPluginFolders();
  ::unsetenv("SUPERBLOCK_PLUGIN_PATH");
  ASSERT_EQ(folders.size(), 3u);
  EXPECT_EQ(folders[0], "/a");
  EXPECT_EQ(folders[1], "/b");

  const auto file = sbt::makeRegistry({dir / "libsuperblock_std.so"});
  EXPECT_NE(file->find("Gain"), nullptr);
  EXPECT_EQ(file->pluginOf("Gain"), "std");
  EXPECT_NO_THROW(sbt::makeRegistry({dir, dir / "."}));  // one folder named twice is loaded once
  const Error e = sbt::errorOf([] { sbt::makeRegistry({"/nonexistent/plugins"}); }, ErrorCode::Plugin);
  EXPECT_EQ(e.message(), "no plugin folder or plugin file '/nonexistent/plugins'");
  EXPECT_EQ(&sbt::registry({dir}), &sbt::registry({dir / "."}));  // made once per list
  EXPECT_NE(&sbt::registry({dir}), &sbt::registry());
  EXPECT_NE(sbt::registry().find("Sum"), nullptr);
}

TEST(Diagrams, LoadCompileAndRun) {
  const sbt::TempDir dir("superblock-kit");
  const fs::path file = dir.write("sub/d.json", R"({"format": "superblock/1", "variables": {"k": 1.0},
      "simulation": {"t_final": 1.0, "step": 0.5},
      "blocks": [{"id": "g", "type": "Gain", "params": {"K": "k"}}, {"id": "i", "type": "Integrator", "params": {"x0": 0.0}}],
      "connections": [["i.y", "g.u"], ["g.y", "i.u"]],
      "log": [{"signal": "g.y", "name": "v"}]})");
  EXPECT_TRUE(fs::is_regular_file(file));
  const sbt::Options std_only{.plugins = {fs::path(SUPERBLOCK_PLUGIN_DIR) / "libsuperblock_std.so"}};
  sbt::Diagram d = sbt::Diagram::fromFile(file, std_only);
  EXPECT_EQ(d.node().blocks.size(), 2u);
  EXPECT_EQ(d.model().blocks().size(), 2u);
  // x' = 0 from x(0) = 0
  EXPECT_EQ(d.run().column("v"), (std::vector<double>{0.0, 0.0, 0.0}));
  sbt::Options set = std_only;
  set.load.set = {{"k", "3"}};
  EXPECT_EQ(sbt::load(nlohmann::json::parse(sbt::readText(file)), set).blocks.at(0).params.matrix("K")(0, 0), 3.0);
  EXPECT_EQ(sbt::errorOf([&] { sbt::readText(dir.path() / "none.json"); }, ErrorCode::Io).message(),
            "cannot read " + (dir.path() / "none.json").string());
}

TEST(Helpers, TempDirIsRemoved) {
  fs::path p;
  {
    const sbt::TempDir dir;
    p = dir.path();
    dir.write("a/b.txt", "x");
    EXPECT_EQ(sbt::readText(p / "a" / "b.txt"), "x");
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(Helpers, ErrorOfSaysWhatItGot) {
  const Error e = sbt::errorOf([] { throw Error(ErrorCode::Width, {}, "w"); });
  EXPECT_EQ(e.code(), ErrorCode::Width);
  try {
    sbt::errorOf([] {}, ErrorCode::ParamValue);
    ADD_FAILURE() << "no logic_error";
  } catch (const std::logic_error& l) {
    EXPECT_STREQ(l.what(), "expected superblock::Error(param-value), nothing was thrown");
  }
  try {
    sbt::errorOf([] { throw Error(ErrorCode::Width, {}, "w"); }, ErrorCode::ParamValue);
    ADD_FAILURE() << "no logic_error";
  } catch (const std::logic_error& l) {
    EXPECT_STREQ(l.what(), "expected superblock::Error(param-value), got superblock::Error(width): w");
  }
  std::ostringstream s;
  s << ErrorCode::UnknownPort;
  EXPECT_EQ(s.str(), "unknown-port");
}

}  // namespace
