// Reading a sweep file (superblock-sweep/1): every field checked, every error at its JSON pointer.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "load/loader_json.hpp"
#include "load/loader_values.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/limits.hpp"
#include "superblock/host/sweep.hpp"

namespace superblock::sweep {

namespace {

using detail::childPointer;
using detail::Json;
using detail::jsonTypeName;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(ErrorCode code, const std::string& pointer, const std::string& msg) const {
    throw Error(code, {file_, pointer, "", -1.0}, msg);
  }

  void keys(const Json& obj, const std::string& pointer, const std::vector<std::string>& allowed,
            const std::string& what) const {
    for (const auto& [k, v] : obj.items()) {
      if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(ErrorCode::UnknownKey, childPointer(pointer, k),
           "unknown key '" + k + "' in " + what + didYouMean(k, allowed) + " (expected one of: " +
               list + ")");
    }
  }

  const Json& object(const Json& v, const std::string& pointer, const std::string& what) const {
    if (!v.is_object()) fail(ErrorCode::ParamKind, pointer, what + " must be an object, got " + jsonTypeName(v));
    return v;
  }

  std::string text(const Json& v, const std::string& pointer, const std::string& what) const {
    if (!v.is_string()) fail(ErrorCode::ParamKind, pointer, what + " must be a string, got " + jsonTypeName(v));
    return v.get<std::string>();
  }

  double number(const Json& v, const std::string& pointer, const std::string& what) const {
    if (!v.is_number()) fail(ErrorCode::ParamKind, pointer, what + " must be a number, got " + jsonTypeName(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(ErrorCode::ParamValue, pointer, what + " must be finite");
    return d;
  }

  std::uint64_t count(const Json& v, const std::string& pointer, const std::string& what,
                      std::uint64_t min) const {
    if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0))
      fail(ErrorCode::ParamKind, pointer,
           what + " must be an integer >= " + std::to_string(min) + ", got " +
               (v.is_number() ? v.dump() : jsonTypeName(v)));
    const std::uint64_t n = v.get<std::uint64_t>();
    if (n < min)
      fail(ErrorCode::ParamValue, pointer, what + " must be an integer >= " + std::to_string(min) + ", got " + v.dump());
    return n;
  }

  // A value handed to a diagram variable: a number or a string (an expression, or the text of a
  // string variable).
  nlohmann::json value(const Json& v, const std::string& pointer, const std::string& what) const {
    if (v.is_number()) {
      if (!std::isfinite(v.get<double>())) fail(ErrorCode::ParamValue, pointer, what + " must be finite");
      return nlohmann::json::parse(v.dump());
    }
    if (v.is_string() && !v.get<std::string>().empty()) return v.get<std::string>();
    fail(ErrorCode::ParamKind, pointer,
         what + " must be a number or a non-empty string, got " + (v.is_string() ? "\"\"" : jsonTypeName(v)));
  }

  std::vector<std::string> names(const Json& v, const std::string& pointer, const std::string& what,
                                 std::vector<std::string>& pointers) const {
    if (!v.is_array()) fail(ErrorCode::ParamKind, pointer, what + " must be an array of strings, got " + jsonTypeName(v));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = childPointer(pointer, i);
      std::string s = text(v[i], p, what + " element " + std::to_string(i));
      if (s.empty()) fail(ErrorCode::ParamValue, p, what + " element " + std::to_string(i) + " must not be empty");
      if (std::find(out.begin(), out.end(), s) != out.end())
        fail(ErrorCode::ParamValue, p, what + " lists '" + s + "' twice");
      out.push_back(std::move(s));
      pointers.push_back(p);
    }
    return out;
  }

 private:
  std::string file_;
};

std::string variableName(const Reader& r, const std::string& name, const std::string& pointer) {
  bool ok = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok)
    r.fail(ErrorCode::ParamValue, pointer,
           "'" + name + "' is not a variable name: expected an identifier [A-Za-z_][A-Za-z0-9_]*");
  return name;
}

}  // namespace

SweepSpec loadSweep(const std::filesystem::path& file) {
  const std::string shown = file.string();
  const Reader r(shown);
  std::string why;
  const auto text = detail::readTextFile(file, &why);
  if (!text) r.fail(ErrorCode::Io, "", "cannot read the sweep file " + shown + ": it " + why);
  const Json doc = detail::parseJsonText(*text, shown);

  SweepSpec spec;
  spec.file = file;
  r.object(doc, "", "a sweep file");
  r.keys(doc, "",
         {"$schema", "format", "name", "description", "diagram", "set", "t_final", "grid",
          "monte_carlo", "collect", "signals"},
         "the sweep file");
  if (!doc.contains("format"))
    r.fail(ErrorCode::MissingKey, "", std::string("missing \"format\": expected \"") + kFormat + "\"");
  if (!doc["format"].is_string() || doc["format"].get<std::string>() != kFormat)
    r.fail(ErrorCode::Format, "/format",
           "format " + doc["format"].dump() + " is not supported; expected \"" + kFormat + "\"");
  if (doc.contains("name")) spec.name = r.text(doc["name"], "/name", "\"name\"");
  if (doc.contains("description")) spec.description = r.text(doc["description"], "/description", "\"description\"");

  if (!doc.contains("diagram"))
    r.fail(ErrorCode::MissingKey, "", "missing \"diagram\": expected the diagram file, relative to the sweep file");
  const std::string diagram = r.text(doc["diagram"], "/diagram", "\"diagram\"");
  if (diagram.empty()) r.fail(ErrorCode::ParamValue, "/diagram", "\"diagram\" must name a diagram file");
  spec.diagram = (file.parent_path() / diagram).lexically_normal();
  if (!std::filesystem::is_regular_file(spec.diagram))
    r.fail(ErrorCode::Include, "/diagram",
           "diagram file " + spec.diagram.string() + " not found; expected a path relative to the sweep file");

  std::set<std::string> used;
  auto claim = [&](const std::string& name, const std::string& pointer) {
    if (!used.insert(name).second)
      r.fail(ErrorCode::ParamValue, pointer,
             "variable '" + name + "' is already given elsewhere in the sweep (set, grid and monte_carlo must not overlap)");
  };

  if (doc.contains("set")) {
    for (const auto& [name, v] : r.object(doc["set"], "/set", "\"set\"").items()) {
      const std::string p = childPointer("/set", name);
      claim(variableName(r, name, p), p);
      spec.set.emplace_back(name, r.value(v, p, "set value of '" + name + "'"));
    }
  }
  if (doc.contains("t_final")) {
    const double t = r.number(doc["t_final"], "/t_final", "\"t_final\"");
    if (!(t > 0.0)) r.fail(ErrorCode::ParamValue, "/t_final", "\"t_final\" must be a positive number of seconds");
    spec.t_final = t;
  }

  if (doc.contains("grid")) {
    const Json& grid = r.object(doc["grid"], "/grid", "\"grid\"");
    if (grid.empty()) r.fail(ErrorCode::ParamValue, "/grid", "\"grid\" must name at least one variable");
    for (const auto& [name, values] : grid.items()) {
      const std::string p = childPointer("/grid", name);
      claim(variableName(r, name, p), p);
      if (!values.is_array() || values.empty())
        r.fail(ErrorCode::ParamKind, p,
               "grid variable '" + name + "' must be a non-empty array of values, got " +
                   (values.is_array() ? std::string("[]") : jsonTypeName(values)));
      SweepVariable var{name, {}, {}, p};
      for (std::size_t i = 0; i < values.size(); ++i)
        var.values.push_back(r.value(values[i], childPointer(p, i), "grid value " + std::to_string(i) + " of '" + name + "'"));
      spec.grid.push_back(std::move(var));
    }
  }

  if (doc.contains("monte_carlo")) {
    const Json& mc = r.object(doc["monte_carlo"], "/monte_carlo", "\"monte_carlo\"");
    r.keys(mc, "/monte_carlo", {"runs", "base_seed", "variables"}, "\"monte_carlo\"");
    if (!mc.contains("runs")) r.fail(ErrorCode::MissingKey, "/monte_carlo", "missing \"runs\": expected the number of runs (an integer >= 1)");
    if (!mc.contains("base_seed")) r.fail(ErrorCode::MissingKey, "/monte_carlo", "missing \"base_seed\": expected an integer >= 0");
    spec.monte_carlo = true;
    spec.runs = static_cast<std::size_t>(r.count(mc["runs"], "/monte_carlo/runs", "\"runs\"", 1));
    spec.base_seed = r.count(mc["base_seed"], "/monte_carlo/base_seed", "\"base_seed\"", 0);
    if (mc.contains("variables")) {
      for (const auto& [name, d] : r.object(mc["variables"], "/monte_carlo/variables", "\"variables\"").items()) {
        const std::string p = childPointer("/monte_carlo/variables", name);
        claim(variableName(r, name, p), p);
        r.object(d, p, "Monte Carlo variable '" + name + "'");
        r.keys(d, p, {"uniform", "normal"}, "Monte Carlo variable '" + name + "'");
        if (d.size() != 1)
          r.fail(ErrorCode::MissingKey, p,
                 "Monte Carlo variable '" + name + "' needs exactly one of {\"uniform\": [low, high]} or {\"normal\": [mean, stddev]}");
        const bool uniform = d.contains("uniform");
        const std::string key = uniform ? "uniform" : "normal";
        const std::string kp = childPointer(p, key);
        const Json& pair = d[key];
        const std::string expected = uniform ? "[low, high]" : "[mean, stddev]";
        if (!pair.is_array() || pair.size() != 2)
          r.fail(ErrorCode::ParamKind, kp, "\"" + key + "\" of '" + name + "' must be " + expected + ", got " + pair.dump());
        SweepVariable var{name, {}, {}, p};
        var.draw.kind = uniform ? Draw::Kind::Uniform : Draw::Kind::Normal;
        var.draw.a = r.number(pair[0], childPointer(kp, std::size_t{0}), "\"" + key + "\"[0] of '" + name + "'");
        var.draw.b = r.number(pair[1], childPointer(kp, std::size_t{1}), "\"" + key + "\"[1] of '" + name + "'");
        if (uniform && var.draw.b < var.draw.a)
          r.fail(ErrorCode::ParamValue, kp, "\"uniform\" of '" + name + "' is " + pair.dump() + "; expected [low, high] with low <= high");
        if (!uniform && var.draw.b < 0.0)
          r.fail(ErrorCode::ParamValue, childPointer(kp, std::size_t{1}),
                 "\"normal\" of '" + name + "' has stddev " + pair[1].dump() + "; expected a stddev >= 0");
        spec.random.push_back(std::move(var));
      }
    }
  }
  if (spec.grid.empty() && !spec.monte_carlo)
    r.fail(ErrorCode::MissingKey, "", "a sweep needs \"grid\" (a cartesian grid of variables) or \"monte_carlo\" (runs with drawn variables and seeds), or both");

  if (doc.contains("collect")) {
    const Json& c = r.object(doc["collect"], "/collect", "\"collect\"");
    r.keys(c, "/collect", {"metrics", "final", "max_abs"}, "\"collect\"");
    if (c.contains("metrics")) {
      spec.metrics = r.names(c["metrics"], "/collect/metrics", "\"metrics\"", spec.metrics_ptr);
      for (std::size_t i = 0; i < spec.metrics.size(); ++i)
        if (spec.metrics[i].find('/') == std::string::npos)
          r.fail(ErrorCode::ParamValue, spec.metrics_ptr[i],
                 "metric '" + spec.metrics[i] + "' must be \"block/path/metric\" (the block path, '/', the metric name)");
    }
    if (c.contains("final")) spec.final = r.names(c["final"], "/collect/final", "\"final\"", spec.final_ptr);
    if (c.contains("max_abs")) spec.max_abs = r.names(c["max_abs"], "/collect/max_abs", "\"max_abs\"", spec.max_abs_ptr);
  }
  // The case count without overflow (a product of counts wraps silently).
  double cases = static_cast<double>(spec.runs);
  for (const auto& g : spec.grid) cases *= static_cast<double>(g.values.size());
  if (cases > static_cast<double>(limits::kMaxSweepCases))
    r.fail(ErrorCode::ParamValue, spec.monte_carlo ? "/monte_carlo/runs" : "/grid",
           "the sweep has " + detail::formatNumber(cases) + " cases, above the limit of " +
               std::to_string(limits::kMaxSweepCases) + " cases of one sweep");
  if (doc.contains("signals")) {
    if (!doc["signals"].is_boolean())
      r.fail(ErrorCode::ParamKind, "/signals", "\"signals\" must be true or false, got " + jsonTypeName(doc["signals"]));
    spec.case_signals = doc["signals"].get<bool>();
  }
  spec.hash = jsonHash(nlohmann::json::parse(doc.dump()));
  return spec;
}

std::size_t caseCount(const SweepSpec& spec) {
  std::size_t n = spec.runs;
  for (const auto& g : spec.grid) n *= g.values.size();
  return n;
}

}  // namespace superblock::sweep
