// The step laws of the std blocks that accelerator mode inlines (blocks/kernels): the plan calls the
// same kernels as the interpreted methods, so every size and branch of each law gives the
// interpreted samples and metrics bit for bit (numbers inlined or read from the plan's table, and
// in a second run of the accelerated model); and the interpreted sums of StateSpace are still in
// the order of Eigen's fixed-size products, which terms that cancel tell apart.
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blocks_support.hpp"
#include "superblock/host/model.hpp"

namespace blocks_test {
namespace {

namespace fs = std::filesystem;
using superblock::RunResult;

// Each test its own accelerator cache.
class Laws : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = fs::path(SUPERBLOCK_BINARY_DIR) / "test-scratch" /
             ("laws-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(cache_);
    ::setenv("SUPERBLOCK_CACHE_DIR", cache_.c_str(), 1);
  }
  void TearDown() override { ::unsetenv("SUPERBLOCK_CACHE_DIR"); }
  fs::path cache_;
};

std::unique_ptr<superblock::Model> load(const json& doc, const fs::path& file) {
  return superblock::compile(superblock::loadDiagram(doc, file, registry()), registry());
}

void expectSameRun(const RunResult& fast, const RunResult& ref) {
  ASSERT_TRUE(ref.complete) << (ref.error ? ref.error->what() : "");
  ASSERT_TRUE(fast.complete) << (fast.error ? fast.error->what() : "");
  ASSERT_EQ(fast.columns, ref.columns);
  ASSERT_EQ(fast.samples.size(), ref.samples.size());
  std::size_t differ = 0, first = 0;
  for (std::size_t i = 0; i < ref.samples.size(); ++i)
    if (std::memcmp(&fast.samples[i], &ref.samples[i], sizeof(double)) != 0 && differ++ == 0) first = i;
  EXPECT_EQ(differ, 0u) << "first at row " << first / ref.columns.size() << ", column "
                        << ref.columns[first % ref.columns.size()];
  EXPECT_EQ(fast.metrics, ref.metrics);
}

// How the plan runs the entries of block `path` (one per pass it is in): its kernels' statements,
// or a call of the block.
struct Entries {
  int inlined = 0, called = 0;
};
Entries entriesOf(const std::string& source, const std::string& path) {
  Entries e;
  const std::string mark = " " + path + " (";  // the entry's comment: "  // <index> <path> (<type>)"
  for (std::size_t at = source.find(mark); at != std::string::npos; at = source.find(mark, at + 1)) {
    const std::string body = source.substr(at, source.find("\n  }\n", at) - at);
    if (body.find("C[") != std::string::npos) ++e.called;
    else if (body.find("::sbstd::") != std::string::npos) ++e.inlined;
  }
  return e;
}

// `doc` interpreted and accelerated, with the numbers inlined (and, `tunable`, from the plan's
// table): the same samples and metrics, also in a second accelerated run. Returns the interpreted
// run and the source of the plan with inlined numbers.
struct Compared {
  SimRun interpreted;
  std::string source;  // of the plan with inlined numbers
};
Compared expectSameAccelerated(const json& doc, bool tunable) {
  const fs::path file = fs::path(SUPERBLOCK_BINARY_DIR) / "laws.json";
  Compared out;
  out.interpreted.result = simulate(*load(doc, file));
  for (bool inline_numbers : {true, false}) {
    if (!inline_numbers && !tunable) break;
    SCOPED_TRACE(inline_numbers ? "numbers inlined" : "numbers from the table");
    auto fast = load(doc, file);
    superblock::AccelerateOptions options;
    options.inline_numbers = inline_numbers;
    const superblock::AccelerateReport rep = superblock::accelerate(*fast, options);
    EXPECT_GT(rep.inlined, 0);
    expectSameRun(simulate(*fast), out.interpreted.result);
    expectSameRun(simulate(*fast), out.interpreted.result);  // initialize() again: counters, cursors, states
    if (inline_numbers) {
      std::ifstream in(fs::path(rep.library).replace_extension(".cpp"));
      std::stringstream text;
      text << in.rdbuf();
      out.source = text.str();
    }
  }
  return out;
}

// [from, to] pairs (a braced list of pairs would be a JSON object).
json connections(std::initializer_list<std::array<const char*, 2>> pairs) {
  json out = json::array();
  for (const auto& c : pairs) out.push_back(json::array({c[0], c[1]}));
  return out;
}

json block(const std::string& id, const std::string& type, const json& params, const json& sample_time = nullptr) {
  json b = {{"id", id}, {"type", type}, {"params", params}};
  if (!sample_time.is_null()) b["sample_time"] = sample_time;
  return b;
}

// Rows at which the logged columns `a` and `b` are equal.
std::size_t equalRows(const SimRun& r, const std::string& a, const std::string& b) {
  const std::vector<double> x = r.series(a), y = r.series(b);
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) n += x[i] == y[i];
  return n;
}

// Saturation, scalar and per element, continuous and at hits, clipping and not; its counters.
TEST_F(Laws, SaturationBitForBit) {
  for (const char* solver : {"rk4", "euler"}) {
    SCOPED_TRACE(solver);
    const json blocks = {
        block("w", "Sine", {{"amplitude", {2.0, 1.0, 0.5}}, {"frequency", {3.0, 5.0, 7.0}}, {"phase", {0.0, 1.0, 2.0}}}),
        block("w1", "Sine", {{"amplitude", 1.5}, {"frequency", 4.0}}),
        block("sat3", "Saturation", {{"lower", {-1.0, -0.5, -0.1}}, {"upper", 0.7}}),
        block("sat1", "Saturation", {{"lower", -1.0}, {"upper", 1.0}}),
        block("satd", "Saturation", {{"lower", -0.3}, {"upper", 0.3}}, 0.02),
        block("wide", "Saturation", {{"lower", -10.0}, {"upper", 10.0}}),
        // in a loop with a state, so that the limits act at solver stages too
        block("err", "Sum", {{"signs", "+-"}}),
        block("k", "Gain", {{"K", 20.0}}),
        block("lim", "Saturation", {{"lower", -2.0}, {"upper", 3.0}}),
        block("int", "Integrator", {{"x0", 0.0}})};
    const json conns = connections({{"w.y", "sat3.u"}, {"w1.y", "sat1.u"}, {"w1.y", "satd.u"}, {"w1.y", "wide.u"},
                        {"w1.y", "err.u1"}, {"int.y", "err.u2"}, {"err.y", "k.u"}, {"k.y", "lim.u"},
                        {"lim.y", "int.u"}});
    const Compared c = expectSameAccelerated(
        diagram(blocks, conns, {"sat3.y", "sat1.y", "satd.y", "wide.y", "int.y"}, 2.0, 1e-3, solver),
        std::string(solver) == "rk4");
    for (const char* b : {"sat3", "sat1", "satd", "wide", "lim"}) {
      SCOPED_TRACE(b);
      const Entries e = entriesOf(c.source, b);
      EXPECT_EQ(e.called, 0);
      EXPECT_GE(e.inlined, 2);  // output and update
      const json& metrics = c.interpreted.result.metrics;
      ASSERT_TRUE(metrics.contains(b));
      const long clipped = metrics[b]["saturated_steps"].get<long>();
      if (std::string(b) == "wide") EXPECT_EQ(clipped, 0);
      else EXPECT_GT(clipped, 0);
    }
    EXPECT_EQ(entriesOf(c.source, "lim").inlined, 3);  // and at the solver stages
    const double fraction = c.interpreted.result.metrics["satd"]["saturated_fraction"].get<double>();
    EXPECT_GT(fraction, 0.0);
    EXPECT_LT(fraction, 1.0);
  }
}

// Switch, scalar and vector, with the control on both sides of the threshold.
TEST_F(Laws, SwitchBitForBit) {
  const json blocks = {block("w", "Sine", {{"amplitude", {2.0, 1.0}}, {"frequency", {3.0, 5.0}}}),
                       block("v", "Sine", {{"amplitude", {0.5, -0.5}}, {"frequency", 2.0}, {"bias", 0.1}}),
                       block("c", "Sine", {{"amplitude", 1.0}, {"frequency", 4.0}}),
                       block("sw2", "Switch", {{"threshold", 0.25}}),
                       block("sw1", "Switch", json::object()),
                       block("a", "Demux", {{"widths", {1, 1}}}),
                       block("b", "Demux", {{"widths", {1, 1}}}),
                       block("s", "Demux", {{"widths", {1, 1}}})};
  const json conns = connections({{"w.y", "sw2.u1"}, {"c.y", "sw2.control"}, {"v.y", "sw2.u2"}, {"w.y", "a.u"}, {"v.y", "b.u"},
                      {"sw2.y", "s.u"},  {"a.y1", "sw1.u1"},      {"s.y2", "sw1.control"}, {"b.y1", "sw1.u2"}});
  const Compared c = expectSameAccelerated(
      diagram(blocks, conns, {"sw2.y", "sw1.y", "a.y1", "b.y1", "s.y1"}, 2.0, 1e-3), true);
  for (const char* b : {"sw1", "sw2"}) EXPECT_EQ(entriesOf(c.source, b).called, 0) << b;
  EXPECT_GT(entriesOf(c.source, "sw2").inlined, 0);
  // Both branches of each switch were taken.
  for (const char* y : {"sw1.y", "s.y1"}) {
    EXPECT_GT(equalRows(c.interpreted, y, "a.y1"), 100u) << y;
    EXPECT_GT(equalRows(c.interpreted, y, "b.y1"), 100u) << y;
  }
}

// Table: linear and held, before its first time and after its last, one row, several columns,
// from a CSV file, discrete; at solver stages (it drives an Integrator) with each solver.
TEST_F(Laws, TableBitForBit) {
  TempDir dir;
  const fs::path csv = dir.write("t.csv", "t,a,b\n0.1, 1, 2\n0.35, -1, 0.5\n0.9, 3, 3\n1.3, 0, -2\n");
  const json points = json::parse("[[0.2, 0, 1], [0.5, 1, 0], [0.7, -1, 2], [1.4, 0.3, 0.1]]");
  for (const char* solver : {"rk4", "euler", "dopri5"}) {
    SCOPED_TRACE(solver);
    const json blocks = {block("lin", "Table", {{"points", points}}),
                         block("hold", "Table", {{"points", points}, {"interpolation", "hold"}}),
                         block("one", "Table", {{"points", json::parse("[[0.5, 3, -3]]")}}),
                         block("csv", "Table", {{"file", csv.string()}}),
                         block("disc", "Table", {{"points", json::parse("[[0, 0], [0.45, 2], [1, -1]]")}}, 0.03),
                         block("d", "Demux", {{"widths", {1, 1}}}),
                         block("h", "Demux", {{"widths", {1, 1}}}),
                         block("sum", "Sum", {{"signs", "+++"}}),
                         block("int", "Integrator", json::object())};
    const json conns = connections({{"lin.y", "d.u"},   {"hold.y", "h.u"},  {"d.y1", "sum.u1"},
                        {"h.y2", "sum.u2"}, {"disc.y", "sum.u3"}, {"sum.y", "int.u"}});
    const Compared c = expectSameAccelerated(
        diagram(blocks, conns, {"lin.y", "hold.y", "one.y", "csv.y", "disc.y", "int.y"}, 1.6, 0.01, solver),
        std::string(solver) == "rk4");
    for (const char* b : {"lin", "hold", "one", "csv", "disc"}) {
      EXPECT_EQ(entriesOf(c.source, b).called, 0) << b;
      EXPECT_GT(entriesOf(c.source, b).inlined, 0) << b;
    }
    EXPECT_EQ(entriesOf(c.source, "lin").inlined, 2);  // major steps and solver stages
  }
}

// UnitDelay: a vector with a sample offset, and a scalar one in a loop.
TEST_F(Laws, UnitDelayBitForBit) {
  const json blocks = {block("w", "Sine", {{"amplitude", {2.0, 1.0, 0.5}}, {"frequency", {3.0, 5.0, 7.0}}}),
                       block("ud3", "UnitDelay", {{"x0", {1.0, 2.0, 3.0}}}, {0.05, 0.01}),
                       block("acc", "Sum", {{"signs", "++"}}),
                       block("u1", "Sine", {{"amplitude", 1.0}, {"frequency", 1.0}}),
                       block("ud1", "UnitDelay", {{"x0", 0.0}}, 0.02)};
  const json conns = connections({{"w.y", "ud3.u"}, {"u1.y", "acc.u1"}, {"ud1.y", "acc.u2"}, {"acc.y", "ud1.u"}});
  const Compared c = expectSameAccelerated(diagram(blocks, conns, {"ud3.y", "ud1.y"}, 1.0, 1e-3), true);
  for (const char* b : {"ud3", "ud1"}) {
    EXPECT_EQ(entriesOf(c.source, b).called, 0) << b;
    EXPECT_EQ(entriesOf(c.source, b).inlined, 2) << b;  // output and update
  }
}

// A coefficient with no pattern a wrong summation order could hide behind.
class Coefficients {
 public:
  double next() { return c_ = std::fmod(c_ * 7.31 + 0.619, 2.0) - 1.0; }
  json matrix(int rows, int cols, bool stable = false) {
    json m = json::array();
    for (int i = 0; i < rows; ++i) {
      json r = json::array();
      for (int j = 0; j < cols; ++j) r.push_back(stable ? (i == j ? -2.0 - std::abs(next()) : 0.4 * next()) : next());
      m.push_back(r);
    }
    return m;
  }

 private:
  double c_ = 0.377;
};

// StateSpace of every kernel size (first order SISO; n = 2..4 with m, p = 1..2; with and without
// D) inlined, and of sizes with Eigen's dynamic products called; with rk4 and euler.
TEST_F(Laws, StateSpaceOfEveryKernelSizeBitForBit) {
  json blocks = {block("src", "Sine", {{"amplitude", {1.0, -0.7, 0.4}}, {"frequency", {1.3, 2.1, 0.7}}}),
                 block("split", "Demux", {{"widths", {1, 1, 1}}}), block("two", "Mux", {{"widths", {1, 1}}})};
  json conns = connections({{"src.y", "split.u"}, {"split.y1", "two.u1"}, {"split.y2", "two.u2"}});
  json log = json::array();
  std::vector<std::pair<std::string, bool>> systems;  // id, inlined
  Coefficients k;
  for (int n : {1, 2, 3, 4, 5})
    for (int m : {1, 2, 3})
      for (int p : {1, 2, 3})
        for (bool d : {false, true}) {
          const bool kernel = (n == 1 && m == 1 && p == 1) || (n >= 2 && n <= 4 && m <= 2 && p <= 2);
          if (!kernel && (n + m + p) % 3 != 0) continue;  // some dynamic sizes suffice
          const std::string id = "ss" + std::to_string(n) + std::to_string(m) + std::to_string(p) + (d ? "d" : "");
          json D = k.matrix(p, m);
          if (!d) D = 0.0;
          blocks.push_back(block(id, "StateSpace", {{"A", k.matrix(n, n, true)}, {"B", k.matrix(n, m)}, {"C", k.matrix(p, n)},
                                                    {"D", D}, {"x0", k.matrix(1, n)[0]}}));
          conns.push_back({m == 1 ? "split.y1" : m == 2 ? "two.y" : "src.y", id + ".u"});
          log.push_back(id + ".y");
          systems.emplace_back(id, kernel);
        }
  for (const char* solver : {"rk4", "euler"}) {
    SCOPED_TRACE(solver);
    const Compared c = expectSameAccelerated(diagram(blocks, conns, log, 2.0, 1e-3, solver), std::string(solver) == "rk4");
    for (const auto& [id, kernel] : systems) {
      const Entries e = entriesOf(c.source, id);
      EXPECT_EQ(e.inlined, kernel ? 3 : 0) << id;  // output at major steps and stages, derivatives
      EXPECT_EQ(e.called, kernel ? 0 : 3) << id;
    }
  }
}

// TransferFunction of orders 1..4 (kernels), strictly proper and with a direct term, and of order 5
// and a pure gain (called); with rk4 and euler.
TEST_F(Laws, TransferFunctionOfEveryOrderBitForBit) {
  json blocks = {block("src", "Sine", {{"amplitude", 1.0}, {"frequency", 2.3}, {"bias", 0.2}})};
  json conns = json::array(), log = json::array();
  Coefficients k;
  for (int n = 0; n <= 5; ++n)
    for (bool direct : {false, true}) {
      if (n == 0 && !direct) continue;
      json den = {1.0};  // prod (s + a_i), a_i in [1, 4): stable
      for (int i = 0; i < n; ++i) {
        const double a = 1.0 + 3.0 * std::abs(k.next());
        json next = json::array();
        for (int j = 0; j <= i + 1; ++j)
          next.push_back((j <= i ? den[j].get<double>() : 0.0) + (j > 0 ? a * den[j - 1].get<double>() : 0.0));
        den = next;
      }
      for (auto& x : den) x = 2.0 * x.get<double>();  // a leading coefficient to normalise
      const std::string id = "tf" + std::to_string(n) + (direct ? "d" : "");
      blocks.push_back(block(id, "TransferFunction", {{"num", k.matrix(1, direct ? n + 1 : std::max(n, 1))[0]}, {"den", den}}));
      conns.push_back({"src.y", id + ".u"});
      log.push_back(id + ".y");
    }
  for (const char* solver : {"rk4", "euler"}) {
    SCOPED_TRACE(solver);
    const Compared c = expectSameAccelerated(diagram(blocks, conns, log, 3.0, 1e-3, solver), std::string(solver) == "rk4");
    for (int n = 1; n <= 4; ++n)
      for (const std::string id : {"tf" + std::to_string(n), "tf" + std::to_string(n) + "d"}) {
        EXPECT_EQ(entriesOf(c.source, id).inlined, 3) << id;
        EXPECT_EQ(entriesOf(c.source, id).called, 0) << id;
      }
    for (const char* id : {"tf5", "tf5d", "tf0d"}) EXPECT_EQ(entriesOf(c.source, id).inlined, 0) << id;
  }
}

// The interpreted sums of the kernels are those of Eigen's fixed-size products that StateSpace
// computed before: with x = 1 and terms 1e16 that cancel, each other order gives another number.
TEST_F(Laws, StateSpaceSumsInEigensOrder) {
  const json blocks = {
      block("ones", "Constant", {{"value", {1.0, 1.0}}}),
      block("one", "Constant", {{"value", 1.0}}),
      // C row 0: (1e16 + -1e16) + (1 + 1) = 2, where ((1e16 + 1) + -1e16) + 1 = 1; A row 0 likewise,
      // so one euler step of h = 1 takes x0 from 1 to 3.
      block("ord4", "StateSpace", {{"A", json::parse("[[1e16, 1, -1e16, 1], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]")},
                                   {"B", json::parse("[[0, 0], [0, 0], [0, 0], [0, 0]]")},
                                   {"C", json::parse("[[1e16, 1, -1e16, 1], [1, 0, 0, 0]]")},
                                   {"x0", {1.0, 1.0, 1.0, 1.0}}}),
      // (1 + 1e16) + -1e16 = 0, where 1 + (1e16 + -1e16) = 1.
      block("ord3", "StateSpace", {{"A", json::parse("[[0, 0, 0], [0, 0, 0], [0, 0, 0]]")}, {"B", json::parse("[[0], [0], [0]]")},
                                   {"C", json::parse("[[1, 1e16, -1e16]]")}, {"x0", {1.0, 1.0, 1.0}}}),
      // (C x) + (D u) = (1e16 + 1) + (-1e16 + 1) = 0, where one sum of the four terms is 2 or 1.
      block("cd", "StateSpace", {{"A", json::parse("[[0, 0], [0, 0]]")}, {"B", json::parse("[[0, 0], [0, 0]]")},
                                 {"C", json::parse("[[1e16, 1]]")}, {"D", json::parse("[[-1e16, 1]]")}, {"x0", {1.0, 1.0}}})};
  const json conns = connections({{"ones.y", "ord4.u"}, {"one.y", "ord3.u"}, {"ones.y", "cd.u"}});
  const Compared c = expectSameAccelerated(diagram(blocks, conns, {"ord4.y", "ord3.y", "cd.y"}, 1.0, 1.0, "euler"), true);
  const SimRun& r = c.interpreted;
  ASSERT_EQ(r.rows(), 2u);
  EXPECT_EQ(r.at("ord4.y[0]", 0.0), 2.0);
  EXPECT_EQ(r.at("ord4.y[1]", 0.0), 1.0);
  EXPECT_EQ(r.at("ord4.y[1]", 1.0), 3.0);  // x0 = 1 + 1 * 2
  EXPECT_EQ(r.at("ord3.y", 0.0), 0.0);
  EXPECT_EQ(r.at("cd.y", 0.0), 0.0);
  for (const char* b : {"ord4", "ord3", "cd"}) EXPECT_EQ(entriesOf(c.source, b).called, 0) << b;
}

}  // namespace
}  // namespace blocks_test
