// The block types the loader tests load against: fakes declared as plugins declare theirs, one per
// parameter shape the loader evaluates, registered in-process; and diagrams written inline, loaded
// with the test kit.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/sdk.hpp"
#include "superblock/testing.hpp"

namespace loader_test {

using superblock::testing::errorOf;
using superblock::testing::TempDir;

namespace fake {

using namespace superblock;

// Every fake: no ports, no behaviour, parameters without docs (the messages name the kind only).
template <class T>
class Fake : public Block {
 public:
  void output(const StepContext&) override {}
};

// Gain {K: Scalar, required}
struct Gain final : Fake<Gain> {
  static auto declare() { return Declaration<Gain>("Gain", "test", "").param("K", &Gain::k, required, ""); }
  double k = 0;
};
// Step {time: Scalar = 1 (s), before: Scalar = 0, after: Scalar = 1}
struct Step final : Fake<Step> {
  static auto declare() {
    return Declaration<Step>("Step", "test", "")
        .param("time", &Step::time, 1.0, "").unit("s")
        .param("before", &Step::before, 0.0, "")
        .param("after", &Step::after, 1.0, "");
  }
  double time = 0, before = 0, after = 0;
};
// TF {num: Vector, required; den: Vector, required}
struct TF final : Fake<TF> {
  static auto declare() {
    return Declaration<TF>("TF", "test", "").param("num", &TF::num, required, "").param("den", &TF::den, required, "");
  }
  Eigen::VectorXd num, den;
};
// SS {A: Matrix, required; x0: Vector = [0]}
struct SS final : Fake<SS> {
  static auto declare() {
    return Declaration<SS>("SS", "test", "").param("A", &SS::A, required, "").param("x0", &SS::x0, {0.0}, "");
  }
  Eigen::MatrixXd A;
  Eigen::VectorXd x0;
};
// Table {file: Path, required; method: String = "linear", choices linear|nearest|cubic}
struct Table final : Fake<Table> {
  static auto declare() {
    return Declaration<Table>("Table", "test", "")
        .param("file", &Table::file, required, "").file()
        .param("method", &Table::method, "linear", "").choices({"linear", "nearest", "cubic"});
  }
  std::string file, method;
};
// Kinds {s: Scalar = 1.5, n: Integer = 3, b: Boolean = false, v: Vector = [1, 2],
//        m: Matrix = [[1, 0], [0, 1]], str: String = "abc", p: Path = "default.csv"}
struct Kinds final : Fake<Kinds> {
  static auto declare() {
    return Declaration<Kinds>("Kinds", "test", "")
        .param("s", &Kinds::s, 1.5, "")
        .param("n", &Kinds::n, 3, "")
        .param("b", &Kinds::b, false, "")
        .param("v", &Kinds::v, {1, 2}, "")
        .param("m", &Kinds::m, nlohmann::json::parse("[[1, 0], [0, 1]]"), "")
        .param("str", &Kinds::str, "abc", "")
        .param("p", &Kinds::p, "default.csv", "").file();
  }
  double s = 0;
  long n = 0;
  bool b = false;
  Eigen::VectorXd v;
  Eigen::MatrixXd m;
  std::string str, p;
};
// Sink {}
struct Sink final : Fake<Sink> {
  static auto declare() { return Declaration<Sink>("Sink", "test", ""); }
};

// Sine {frequency: Scalar = 1 (rad/s), phase: Scalar = 0 (rad)}
struct Sine final : Fake<Sine> {
  static auto declare() {
    return Declaration<Sine>("Sine", "test", "")
        .param("frequency", &Sine::frequency, 1.0, "").unit("rad/s")
        .param("phase", &Sine::phase, 0.0, "").unit("rad");
  }
  double frequency = 0, phase = 0;
};
// Limit {angle: Scalar = 0 (deg)}
struct Limit final : Fake<Limit> {
  static auto declare() { return Declaration<Limit>("Limit", "test", "").param("angle", &Limit::angle, 0.0, "").unit("deg"); }
  double angle = 0;
};
// Schedule {rows: Matrix = [[0, 0, 0, 1]] (s, s, -, -)}
struct Schedule final : Fake<Schedule> {
  static auto declare() {
    return Declaration<Schedule>("Schedule", "test", "")
        .param("rows", &Schedule::rows, nlohmann::json::parse("[[0, 0, 0, 1]]"), "").unit("s, s, -, -");
  }
  Eigen::MatrixXd rows;
};

}  // namespace fake

// The core's types and the fakes.
inline const superblock::Registry& testRegistry() {
  static const superblock::Registry registry = [] {
    superblock::Registry r;
    r.add<fake::Gain>();
    r.add<fake::Step>();
    r.add<fake::TF>();
    r.add<fake::SS>();
    r.add<fake::Table>();
    r.add<fake::Kinds>();
    r.add<fake::Sink>();
    r.add<fake::Sine>();
    r.add<fake::Limit>();
    r.add<fake::Schedule>();
    return r;
  }();
  return registry;
}

// A diagram written inline (JSON text), loaded as if it were the file `file`.
inline superblock::DiagramNode loadText(const std::string& json, const superblock::LoadOptions& options = {},
                                        const std::string& file = "mem.json") {
  return superblock::testing::load(nlohmann::json::parse(json), {.registry = &testRegistry(), .file = file, .load = options});
}

inline std::filesystem::path dataDir() { return LOADER_DATA_DIR; }

inline const superblock::BlockNode& blockById(const superblock::DiagramNode& d, const std::string& id) {
  for (const auto& b : d.blocks)
    if (b.id == id) return b;
  throw std::runtime_error("no block " + id);
}

}  // namespace loader_test
