// Test-only block types and a builder for DiagramNode values, so the engine tests depend on
// neither the loader nor the standard block plugin.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "superblock/host/block_type.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/registry.hpp"

namespace sbtest {

using namespace superblock;

// ---------------------------------------------------------------- blocks

// y = K u (any width; y and u the same width).
class Gain final : public Block {
 public:
  explicit Gain(const Params& p) : k_(p.scalar("K")) {
    addInput("u");
    addOutput("y");
  }
  void inferWidths(Widths& w) override {
    if (w.in(0) >= 0) w.setOut(0, w.in(0));
    if (w.out(0) >= 0) w.setIn(0, w.out(0));
  }
  void output(const StepContext&) override { out(0) = k_ * in(0); }

 private:
  double k_;
};

// y = u1 + u2, all the same width.
class Sum final : public Block {
 public:
  explicit Sum(const Params&) {
    addInput("u1");
    addInput("u2");
    addOutput("y");
  }
  void inferWidths(Widths& w) override {
    int k = std::max({w.in(0), w.in(1), w.out(0)});
    if (k < 0) return;
    w.setIn(0, k);
    w.setIn(1, k);
    w.setOut(0, k);
  }
  void output(const StepContext&) override { out(0) = in(0) + in(1); }
};

// dx/dt = u, y = x, x(0) = x0 (scalar). With "upper" given, update() clamps x to <= upper.
class Integrator final : public Block {
 public:
  explicit Integrator(const Params& p)
      : x0_(p.scalar("x0")), clamp_(p.given("upper")), upper_(p.scalar("upper")) {
    addInput("u", 1);
    addOutput("y", 1);
  }
  bool feedthrough(int, int) const override { return false; }
  int continuousStates() const override { return 1; }
  void initialize(const InitContext&) override { x()(0) = x0_; }
  void output(const StepContext&) override { out(0) = x(); }
  void update(const StepContext&) override {
    if (clamp_ && x()(0) > upper_) x()(0) = upper_;
  }
  void derivatives(const StepContext&) override { dx() = in(0); }

 private:
  double x0_;
  bool clamp_;
  double upper_;
};

// y(k) = u(k-1), x(0) = 0 (any width).
class UnitDelay final : public Block {
 public:
  explicit UnitDelay(const Params&) {
    addInput("u");
    addOutput("y");
  }
  void inferWidths(Widths& w) override {
    if (w.in(0) >= 0) w.setOut(0, w.in(0));
    if (w.out(0) >= 0) w.setIn(0, w.out(0));
  }
  bool feedthrough(int, int) const override { return false; }
  int discreteStates() const override { return inputWidth(0); }
  void output(const StepContext&) override { out(0) = xd(); }
  void update(const StepContext&) override { xd() = in(0); }
};

// y = value (a vector), once.
class Constant final : public Block {
 public:
  explicit Constant(const Params& p) : v_(p.vector("value")) { addOutput("y", static_cast<int>(v_.size())); }
  void output(const StepContext&) override { out(0) = v_; }

 private:
  Eigen::VectorXd v_;
};

// x(k+1) = x(k) + 1, y = x, x(0) = 0.
class Counter final : public Block {
 public:
  explicit Counter(const Params&) { addOutput("y", 1); }
  int discreteStates() const override { return 1; }
  void output(const StepContext&) override { out(0) = xd(); }
  void update(const StepContext&) override { xd()(0) += 1.0; }
};

// A sink of fixed width that counts its calls; metrics {"outputs": n, "finished": bool,
// "last": u[0] at its last output()}.
class Probe final : public Block {
 public:
  explicit Probe(const Params& p) { addInput("u", static_cast<int>(p.integer("width"))); }
  void output(const StepContext&) override {
    ++outputs_;
    last_ = in(0)(0);
  }
  void finish(const StepContext&) override { finished_ = true; }
  nlohmann::json metrics() const override {
    return {{"outputs", outputs_}, {"finished", finished_}, {"last", last_}};
  }

 private:
  long outputs_ = 0;
  double last_ = 0.0;
  bool finished_ = false;
};

// y = t until t >= at, then NaN (or +Inf with inf = true).
class Poison final : public Block {
 public:
  explicit Poison(const Params& p) : at_(p.scalar("at")), inf_(p.boolean("inf")) { addOutput("y", 1); }
  void output(const StepContext& c) override {
    out(0)(0) = c.t >= at_ - 1e-12 ? (inf_ ? std::numeric_limits<double>::infinity()
                                           : std::numeric_limits<double>::quiet_NaN())
                                   : c.t;
  }

 private:
  double at_;
  bool inf_;
};

// Throws at major steps with t >= at: Error(BlockFailure) or, with plain = true, std::runtime_error.
// With in_derivatives = true it throws from derivatives() instead (a solver stage).
class Thrower final : public Block {
 public:
  explicit Thrower(const Params& p)
      : at_(p.scalar("at")), plain_(p.boolean("plain")), deriv_(p.boolean("in_derivatives")) {
    addOutput("y", 1);
  }
  int continuousStates() const override { return 1; }
  void output(const StepContext& c) override {
    out(0) = x();
    if (!deriv_ && c.major && c.t >= at_ - 1e-12) fail();
  }
  void derivatives(const StepContext& c) override {
    dx()(0) = 1.0;
    if (deriv_ && c.t > at_) fail();
  }

 private:
  [[noreturn]] void fail() const {
    if (plain_) throw std::runtime_error("overheated");
    throw Error(ErrorCode::BlockFailure, {}, "overheated");
  }
  double at_;
  bool plain_;
  bool deriv_;
};

// y uniform in [0, 1) from its InitContext seed (splitmix64 stream).
class Noise final : public Block {
 public:
  explicit Noise(const Params&) { addOutput("y", 1); }
  void initialize(const InitContext& c) override { s_ = c.seed; }
  void output(const StepContext&) override {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    out(0)(0) = static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t s_ = 0;
};

// Passes u through; metrics() throws.
class BadMetrics final : public Block {
 public:
  explicit BadMetrics(const Params&) { addOutput("y", 1); }
  void output(const StepContext&) override { out(0)(0) = 1.0; }
  nlohmann::json metrics() const override { throw std::runtime_error("no metrics today"); }
};

inline ParamSpec param(std::string name, ParamKind kind, nlohmann::json def) {
  return {std::move(name), kind, std::move(def), "", "", {}};
}

// A registry with the builtins plus the test types above, registered in-process.
inline Registry& testRegistry() {
  static Registry r = [] {
    Registry reg;
    auto add = [&reg](std::string type, SampleTimeRule rule, std::vector<ParamSpec> params,
                      std::function<std::unique_ptr<Block>(const Params&)> make) {
      BlockTypeInfo info;
      info.type = std::move(type);
      info.category = "test";
      info.doc = "test block";
      info.sample_time = rule;
      info.params = std::move(params);
      info.create = std::move(make);
      reg.add(std::move(info));
    };
    using R = SampleTimeRule;
    using K = ParamKind;
    add("Gain", R::Inherited, {param("K", K::Scalar, 1.0)},
        [](const Params& p) { return std::make_unique<Gain>(p); });
    add("Sum", R::Inherited, {}, [](const Params& p) { return std::make_unique<Sum>(p); });
    add("Integrator", R::Continuous, {param("x0", K::Scalar, 0.0), param("upper", K::Scalar, 0.0)},
        [](const Params& p) { return std::make_unique<Integrator>(p); });
    add("UnitDelay", R::Discrete, {}, [](const Params& p) { return std::make_unique<UnitDelay>(p); });
    add("Constant", R::Constant, {param("value", K::Vector, nullptr)},
        [](const Params& p) { return std::make_unique<Constant>(p); });
    add("Counter", R::Discrete, {}, [](const Params& p) { return std::make_unique<Counter>(p); });
    add("Probe", R::Inherited, {param("width", K::Integer, 1)},
        [](const Params& p) { return std::make_unique<Probe>(p); });
    add("Poison", R::Source, {param("at", K::Scalar, 0.0), param("inf", K::Boolean, false)},
        [](const Params& p) { return std::make_unique<Poison>(p); });
    add("Thrower", R::Continuous,
        {param("at", K::Scalar, 0.0), param("plain", K::Boolean, false),
         param("in_derivatives", K::Boolean, false)},
        [](const Params& p) { return std::make_unique<Thrower>(p); });
    add("Noise", R::Discrete, {}, [](const Params& p) { return std::make_unique<Noise>(p); });
    add("BadMetrics", R::Constant, {}, [](const Params& p) { return std::make_unique<BadMetrics>(p); });
    add("FailsWithError", R::Constant, {}, [](const Params&) -> std::unique_ptr<Block> {
      throw Error(ErrorCode::ParamValue, {}, "value out of range");
    });
    add("FailsWithException", R::Constant, {}, [](const Params&) -> std::unique_ptr<Block> {
      throw std::runtime_error("boom");
    });
    return reg;
  }();
  return r;
}

// ---------------------------------------------------------------- diagrams

// Builds a DiagramNode as the loader would: paths, pointers (as if every sub-diagram were written
// inline under /blocks/i/diagram of the same file), and params evaluated with defaults filled.
class DiagramBuilder {
 public:
  using Values = std::vector<std::pair<std::string, std::vector<double>>>;

  explicit DiagramBuilder(std::string name = "test") : name_(std::move(name)) {}

  DiagramBuilder& block(std::string id, std::string type, Values params = {},
                        std::optional<SampleTime> st = std::nullopt) {
    blocks_.push_back({std::move(id), std::move(type), std::move(params), st, nullptr});
    return *this;
  }
  DiagramBuilder& superblock(std::string id, DiagramBuilder sub,
                             std::optional<SampleTime> st = std::nullopt) {
    blocks_.push_back({std::move(id), "SuperBlock", {}, st,
                       std::make_shared<DiagramBuilder>(std::move(sub))});
    return *this;
  }
  DiagramBuilder& connect(std::string from, std::string to) {
    connections_.emplace_back(std::move(from), std::move(to));
    return *this;
  }
  DiagramBuilder& log(std::string signal, std::string name = {}, std::string group = {}) {
    logs_.push_back({std::move(signal), std::move(name), std::move(group)});
    return *this;
  }
  DiagramBuilder& simulation(double t_final, double step, std::string solver = "rk4") {
    sim_.t_final = t_final;
    sim_.step = step;
    sim_.solver = std::move(solver);
    return *this;
  }
  SimulationSpec& sim() { return sim_; }

  DiagramNode build(const Registry& reg = testRegistry(), const std::string& file = "test.json") const {
    DiagramNode d = buildLevel(reg, file, "", "");
    SimulationSpec s = sim_;
    s.where = {file, "/simulation", "", -1.0};
    d.simulation = s;
    d.resolved = {{"format", "superblock/1"}, {"name", name_}};
    return d;
  }

 private:
  struct BlockSpec {
    std::string id, type;
    Values params;
    std::optional<SampleTime> st;
    std::shared_ptr<DiagramBuilder> sub;
  };
  struct LogSpec {
    std::string signal, name, group;
  };

  DiagramNode buildLevel(const Registry& reg, const std::string& file, const std::string& pointer,
                         const std::string& path_prefix) const {
    DiagramNode d;
    d.name = name_;
    d.file = file;
    d.pointer = pointer;
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      const BlockSpec& b = blocks_[i];
      const std::string bp = pointer + "/blocks/" + std::to_string(i);
      BlockNode n;
      n.id = b.id;
      n.type = b.type;
      n.path = path_prefix + b.id;
      n.where = {file, bp, n.path, -1.0};
      n.sample_time = b.st;
      if (b.st) n.sample_time_where = {file, bp + "/sample_time", n.path, -1.0};
      if (b.sub) {
        n.sub = std::make_unique<DiagramNode>(
            b.sub->buildLevel(reg, file, bp + "/diagram", n.path + "/"));
      } else if (const BlockTypeInfo* info = reg.find(b.type)) {
        std::map<std::string, ParamValue> values;
        for (const ParamSpec& spec : info->params) {
          ParamValue v;
          v.kind = spec.kind;
          v.where = {file, bp + "/params/" + spec.name, n.path, -1.0};
          std::vector<double> given;
          bool has = false;
          for (const auto& [k, val] : b.params)
            if (k == spec.name) {
              given = val;
              has = true;
            }
          if (!has && spec.default_value.is_null()) continue;  // required and missing
          if (!has) {
            if (spec.default_value.is_array())
              for (const auto& e : spec.default_value) given.push_back(e.get<double>());
            else
              given.push_back(spec.default_value.is_boolean()
                                  ? (spec.default_value.get<bool>() ? 1.0 : 0.0)
                                  : spec.default_value.get<double>());
          }
          v.number = Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
          v.given = has;
          values.emplace(spec.name, std::move(v));
        }
        n.params = Params(b.type, n.where, std::move(values));
      }
      d.blocks.push_back(std::move(n));
    }
    for (std::size_t k = 0; k < connections_.size(); ++k)
      d.connections.push_back({connections_[k].first, connections_[k].second,
                               {file, pointer + "/connections/" + std::to_string(k), "", -1.0}});
    for (std::size_t k = 0; k < logs_.size(); ++k)
      d.logs.push_back({logs_[k].signal, logs_[k].name, logs_[k].group,
                        {file, pointer + "/logs/" + std::to_string(k), "", -1.0}});
    return d;
  }

  std::string name_;
  std::vector<BlockSpec> blocks_;
  std::vector<std::pair<std::string, std::string>> connections_;
  std::vector<LogSpec> logs_;
  SimulationSpec sim_;
};

// Compiles and expects an Error; returns it.
inline Error compileError(const DiagramBuilder& b) {
  DiagramNode d = b.build();
  try {
    compile(d, testRegistry());
  } catch (const Error& e) {
    return e;
  }
  throw std::runtime_error("compile() did not throw");
}

// The values of one log column, by name.
inline std::vector<double> column(const RunResult& r, const std::string& name) {
  std::size_t c = 0;
  while (c < r.columns.size() && r.columns[c] != name) ++c;
  if (c == r.columns.size()) throw std::runtime_error("no column " + name);
  std::vector<double> v;
  for (std::size_t row = 0; row < r.rows(); ++row) v.push_back(r.samples[row * r.columns.size() + c]);
  return v;
}

// Inport / Outport param helper: width.
inline DiagramBuilder::Values width(int w) { return {{"width", {static_cast<double>(w)}}}; }

}  // namespace sbtest
