// The "simulation" section: its table of keys, and every check of it.
#include "load/simulation.hpp"

#include "load/units.hpp"
#include "superblock/host/limits.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <type_traits>

namespace superblock {

namespace detail {

namespace {

using limits::kMaxSteps;  // a guard against t_final / step overflowing the counters

struct Rule {
  double minimum = 0.0;
  bool exclusive = false;
  bool on_step_grid = false;
  ErrorCode code = ErrorCode::ParamValue;
};
Rule above(double minimum, ErrorCode code = ErrorCode::ParamValue) { return {minimum, true, false, code}; }
Rule atLeast(double minimum, ErrorCode code = ErrorCode::ParamValue) { return {minimum, false, false, code}; }
Rule onStepGrid(Rule r) {
  r.on_step_grid = true;
  return r;
}
SimulationKey inSeconds(SimulationKey k) {
  k.unit = "s";
  return k;
}

template <class T>
SimulationKey number(std::string name, T SimulationSpec::*field, std::type_identity_t<T> default_value, Rule rule,
                     std::string doc) {
  return {std::move(name), field, default_value, rule.minimum, rule.exclusive, rule.on_step_grid, {}, rule.code,
          std::move(doc)};
}

SimulationKey added(SimulationKey k) {
  k.omit_default = true;
  return k;
}

SimulationKey flag(std::string name, bool SimulationSpec::*field, bool default_value, std::string doc) {
  return {std::move(name), field, default_value, 0.0, false, false, {}, ErrorCode::ParamValue, std::move(doc)};
}

SimulationKey choice(std::string name, std::string SimulationSpec::*field, std::string default_value,
                     std::vector<std::string> choices, std::string doc) {
  return {std::move(name), field, std::move(default_value), 0.0, false, false, std::move(choices),
          ErrorCode::ParamValue, std::move(doc)};
}

std::string what(const SimulationKey& k) { return "simulation." + k.name; }

Location keyWhere(const Location& section, const std::string& name) {
  return section.pointer.empty() ? section : withPointer(section, section.pointer + "/" + name);
}

double numberOf(const SimulationValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  return std::holds_alternative<double>(v) ? std::get<double>(v) : static_cast<double>(std::get<std::uint64_t>(v));
}

// Numbers. `as_written`: also whole for an integer key, and exactly representable.
void checkNumber(const SimulationKey& k, double x, const Location& where, bool as_written) {
  bool ok = std::isfinite(x) && (k.exclusive ? x > k.minimum : x >= k.minimum);
  if (k.isInteger() && as_written) ok = ok && x == std::floor(x) && x <= kMaxSimulationInteger;
  if (ok) return;
  std::string rule = (k.exclusive ? "> " : ">= ") + formatNumber(k.minimum);
  if (k.isInteger()) rule = "an integer " + rule + " and <= " + formatNumber(kMaxSimulationInteger);
  throw Error(k.code, where, what(k) + " must be " + rule + ", got " + formatNumber(x) + " (" + k.doc + ")");
}

void checkChoice(const SimulationKey& k, const std::string& s, const Location& where) {
  if (std::find(k.choices.begin(), k.choices.end(), s) != k.choices.end()) return;
  std::string list;
  for (std::size_t i = 0; i < k.choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == k.choices.size() ? " or " : ", ") + k.choices[i];
  throw Error(k.code, where, "unknown " + k.name + " '" + s + "'" + didYouMean(s, k.choices) + "; expected " + list);
}

const SimulationKey& keyNamed(const std::string& name) {
  const auto& keys = simulationKeys();
  return *std::find_if(keys.begin(), keys.end(), [&](const SimulationKey& k) { return k.name == name; });
}

}  // namespace

const std::vector<SimulationKey>& simulationKeys() {
  static const std::vector<SimulationKey> keys = {
      inSeconds(number("t_final", &SimulationSpec::t_final, 10.0, onStepGrid(above(0.0)), "end time, s; a multiple of step")),
      choice("solver", &SimulationSpec::solver, "rk4", {"rk4", "euler", "dopri5", "cvode_bdf", "cvode_adams"},
             "rk4 and euler fixed-step; dopri5, cvode_adams variable-step; cvode_bdf variable-step for stiff models"),
      inSeconds(number("step", &SimulationSpec::step, 0.001, above(0.0, ErrorCode::SampleTime),
                       "base step h, s; the grid of all sample hits")),
      number("rtol", &SimulationSpec::rtol, 1e-6, above(0.0), "relative tolerance of the variable-step solvers"),
      number("atol", &SimulationSpec::atol, 1e-9, above(0.0), "absolute tolerance of the variable-step solvers"),
      added(inSeconds(number("max_step", &SimulationSpec::max_step, 0.0, atLeast(0.0),
                             "largest step of a variable-step solver, s; 0: no bound beyond the next hit"))),
      added(inSeconds(number("initial_step", &SimulationSpec::initial_step, 0.0, atLeast(0.0),
                             "first step of a variable-step solver, s; 0: the solver's choice"))),
      added(choice("jacobian", &SimulationSpec::jacobian, "dense", {"dense", "band"},
                   "cvode_bdf's Newton matrix, by finite differences: dense, or band (upper_bandwidth, lower_bandwidth)")),
      added(number("upper_bandwidth", &SimulationSpec::upper_bandwidth, 0, atLeast(0.0),
                   "jacobian band: nonzero diagonals above the main one")),
      added(number("lower_bandwidth", &SimulationSpec::lower_bandwidth, 0, atLeast(0.0),
                   "jacobian band: nonzero diagonals below the main one")),
      number("seed", &SimulationSpec::seed, 1, atLeast(0.0),
             "run seed; each random block's stream is derived from it and the block's path"),
      inSeconds(number("log_interval", &SimulationSpec::log_interval, 0.0, onStepGrid(atLeast(0.0, ErrorCode::SampleTime)),
                       "0: log every base step, else a multiple of step, s")),
      added(flag("zero_crossing", &SimulationSpec::zero_crossing, true,
                 "variable-step solvers locate the zero crossings of the blocks that declare them")),
      added(flag("log_events", &SimulationSpec::log_events, false,
                 "signals.csv also gets a row just before and just after each event")),
      added(number("max_consecutive_events", &SimulationSpec::max_consecutive_events, 1000, above(0.0),
                   "events without time advancing by more than min_event_spacing that stop the run (Zeno)")),
      added(inSeconds(number("min_event_spacing", &SimulationSpec::min_event_spacing, 0.0, atLeast(0.0),
                             "s; 0: 10 * 128 * eps * max(1, |t|), as Simulink's"))),
      added(choice("algebraic_loops", &SimulationSpec::algebraic_loops, "error", {"error", "solve"},
                   "error: an algebraic loop is an error; solve: Newton on the loop's signals at every evaluation")),
  };
  return keys;
}

std::vector<std::string> simulationKeyNames() {
  std::vector<std::string> names;
  for (const auto& k : simulationKeys()) names.push_back(k.name);
  return names;
}

SimulationSpec readSimulation(const Json* section, const Location& where, const Env& env,
                              const std::filesystem::path& dir, const LoadOptions& options) {
  SimulationSpec spec;
  spec.where = where;
  if (section) {
    if (!section->is_object())
      throw Error(ErrorCode::ParamKind, where, "\"simulation\" must be an object, got " + jsonTypeName(*section));
    checkKeys(*section, simulationKeyNames(), where, "\"simulation\"");
    for (const auto& [name, value] : section->items()) {
      const SimulationKey& k = keyNamed(name);
      const Location w = keyWhere(where, name);
      if (const auto* flag_field = std::get_if<bool SimulationSpec::*>(&k.field)) {
        if (!value.is_boolean())
          throw Error(ErrorCode::ParamKind, w, what(k) + " must be true or false, got " + jsonTypeName(value));
        spec.*(*flag_field) = value.get<bool>();
        continue;
      }
      if (const auto* text_field = std::get_if<std::string SimulationSpec::*>(&k.field)) {
        const std::string text = evalText(value, env, dir, w, what(k)).text;
        checkChoice(k, text, w);
        spec.*(*text_field) = text;
        continue;
      }
      const double x = evalScalar(value, env, w, what(k));
      if (!k.unit.empty()) units::checkBareName(value, env.vars, k.unit, what(k), w);
      checkNumber(k, x, w, true);
      if (const auto* real_field = std::get_if<double SimulationSpec::*>(&k.field))
        spec.*(*real_field) = x;
      else
        spec.*std::get<std::uint64_t SimulationSpec::*>(k.field) = static_cast<std::uint64_t>(x);
    }
  }
  if (options.t_final) {
    try {
      checkNumber(keyNamed("t_final"), *options.t_final, where, true);
    } catch (const Error& e) {
      throw Error(ErrorCode::Usage, where, "--t-final: " + e.message());
    }
    spec.t_final = *options.t_final;
  }
  if (options.seed) spec.seed = *options.seed;
  // The command line's solver settings, each checked by its key's rule and named by its flag.
  const auto flagged = [&](const char* flag, const std::function<void()>& check) {
    try {
      check();
    } catch (const Error& e) {
      throw Error(ErrorCode::Usage, where, std::string(flag) + ": " + e.message());
    }
  };
  if (options.solver) {
    flagged("--solver", [&] { checkChoice(keyNamed("solver"), *options.solver, where); });
    spec.solver = *options.solver;
  }
  const std::pair<const char*, const std::optional<double>*> numbers[] = {
      {"step", &options.step}, {"rtol", &options.rtol}, {"atol", &options.atol}};
  for (const auto& [name, value] : numbers) {
    if (!*value) continue;
    const SimulationKey& k = keyNamed(name);
    flagged(name == std::string("step") ? "--step" : name == std::string("rtol") ? "--rtol" : "--atol",
            [&] { checkNumber(k, **value, where, true); });
    spec.*std::get<double SimulationSpec::*>(k.field) = **value;
  }
  if (options.step) {
    // A t_final or log_interval off the new grid: say that --step made it so.
    flagged("--step", [&] { checkSimulation(spec, where); });
  }
  checkSimulation(spec, where);
  return spec;
}

void checkSimulation(const SimulationSpec& spec, const Location& where) {
  for (const auto& k : simulationKeys()) {
    const SimulationValue v = simulationValue(spec, k);
    if (const auto* text = std::get_if<std::string>(&v))
      checkChoice(k, *text, keyWhere(where, k.name));
    else if (!std::holds_alternative<bool>(v))
      checkNumber(k, numberOf(v), keyWhere(where, k.name), false);
  }
  for (const auto& k : simulationKeys()) {
    const double x = k.on_step_grid ? numberOf(simulationValue(spec, k)) : 0.0;
    if (!(x > 0.0)) continue;
    const std::optional<double> n = stepsOf(x, spec.step);
    if (!n || *n < 1.0)
      throw Error(ErrorCode::SampleTime, keyWhere(where, k.name),
                  notOnStepGrid(what(k) + " " + formatNumber(x), spec.step, true));
    if (*n > kMaxSteps)
      throw Error(ErrorCode::ParamValue, keyWhere(where, k.name),
                  what(k) + " / simulation.step is too large (" + formatNumber(*n) + " steps, at most " +
                      formatNumber(kMaxSteps) + ")");
  }
}

std::optional<double> stepsOf(double x, double h) {
  const double n = std::round(x / h);
  if (!std::isfinite(n) || std::abs(x - n * h) > 1e-9 * std::max(std::abs(x), h)) return std::nullopt;
  return n;
}

std::string notOnStepGrid(const std::string& subject, double h, bool positive) {
  return subject + " is not " + (positive ? "a positive" : "an") + " integer multiple of the base step " +
         formatNumber(h);
}

SimulationValue simulationValue(const SimulationSpec& spec, const SimulationKey& key) {
  return std::visit([&](auto field) { return SimulationValue(spec.*field); }, key.field);
}

Json simulationJson(const SimulationSpec& spec) {
  Json j = Json::object();
  for (const auto& k : simulationKeys()) {
    const SimulationValue v = simulationValue(spec, k);
    if (k.omit_default && v == k.default_value) continue;
    j[k.name] = std::visit([](const auto& x) { return Json(x); }, v);
  }
  return j;
}

}  // namespace detail

SimulationSpec::SimulationSpec() {
  for (const auto& k : detail::simulationKeys())
    std::visit(
        [&](auto field) {
          using T = std::remove_reference_t<decltype(this->*field)>;
          this->*field = std::get<T>(k.default_value);
        },
        k.field);
}

}  // namespace superblock
