// loadDiagram(): walks a superblock/1 document, checks its structure, evaluates variables and
// parameters, and inlines sub-diagrams. Value evaluation lives in loader_values.cpp, variables in
// loader_variables.cpp, JSON reading in loader_json.cpp.
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "load/expression.hpp"
#include "load/loader_json.hpp"
#include "load/loader_values.hpp"
#include "load/loader_variables.hpp"
#include "load/units.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/registry.hpp"

namespace superblock {

namespace {

namespace fs = std::filesystem;
using detail::childPointer;
using detail::Env;
using detail::Json;
using detail::jsonTypeName;
using detail::VariableDef;

constexpr const char* kFormat = "superblock/1";
constexpr const char* kSuperBlock = "SuperBlock";

// Where one diagram object was written.
struct Source {
  std::string file;        // Location.file: the path as given (sub-diagrams: as resolved)
  fs::path dir;            // relative paths written in it are relative to this
  std::string prefix;      // pointer of the diagram object in its file ("" at a file root)
  std::string block_path;  // path of the enclosing superblock ("" at the top)

  Location at(const std::string& relative) const { return {file, prefix + relative, block_path}; }
};

// Files being loaded, outermost first, to refuse a file that includes itself.
struct ChainEntry {
  fs::path canonical;
  std::string display;
};

// Builds the overrides of a diagram's variables once its declarations are known.
using OverrideBuilder = std::function<std::vector<VariableDef>(const std::vector<VariableDef>&)>;

Location withPointer(Location l, std::string pointer) {
  l.pointer = std::move(pointer);
  return l;
}

void checkKeys(const Json& obj, const std::vector<std::string>& allowed, const Location& where,
               const std::string& what) {
  for (const auto& [key, value] : obj.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw Error(ErrorCode::UnknownKey, withPointer(where, childPointer(where.pointer, key)),
                "unknown key '" + key + "'" + (what.empty() ? "" : " in " + what) +
                    didYouMean(key, allowed) + " (allowed: " + list + ")");
  }
}

const std::string& requireString(const Json& obj, const std::string& key, const Location& where,
                                 const std::string& what) {
  if (!obj.contains(key))
    throw Error(ErrorCode::MissingKey, where, what + " needs \"" + key + "\"");
  const Json& v = obj[key];
  if (!v.is_string())
    throw Error(ErrorCode::ParamKind, withPointer(where, childPointer(where.pointer, key)),
                "\"" + key + "\" must be a string, got " + jsonTypeName(v));
  return v.get_ref<const std::string&>();
}

fs::path canonicalOf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

// did-you-mean over a block type's parameters; with no close match, a lone parameter is still the
// likely intent, and a short list is worth showing.
std::string suggestion(const std::string& key, const std::vector<std::string>& declared,
                       const std::string& noun = "parameters") {
  if (declared.empty()) return " (it has no " + noun + ")";
  std::string s = didYouMean(key, declared);
  if (!s.empty()) return s;
  if (declared.size() == 1) return "; did you mean '" + declared.front() + "'?";
  std::string list;
  for (const auto& d : declared) list += (list.empty() ? "" : ", ") + d;
  return " (its " + noun + ": " + list + ")";
}

// "block.port": exactly one dot between non-empty parts.
bool isEndpoint(const std::string& s) {
  const auto dot = s.find('.');
  return dot != std::string::npos && dot > 0 && dot + 1 < s.size() &&
         s.find('.', dot + 1) == std::string::npos;
}

// "a.b.c": two or more non-empty parts.
bool isSignalPath(const std::string& s) {
  if (s.find('.') == std::string::npos) return false;
  std::size_t start = 0;
  while (true) {
    const auto dot = s.find('.', start);
    const auto end = dot == std::string::npos ? s.size() : dot;
    if (end == start) return false;
    if (dot == std::string::npos) return true;
    start = dot + 1;
  }
}

class Loader {
 public:
  Loader(const Registry& registry, const LoadOptions& options)
      : registry_(registry), options_(options) {}

  DiagramNode loadTop(const Json& doc, const std::string& file) {
    const Source top{file, fs::path(file).parent_path(), "", ""};
    Json effective = doc;
    std::string effective_file = file;
    std::vector<std::string> extended;  // files that extend, outermost first
    std::vector<std::vector<VariableDef>> levels = resolveExtends(effective, effective_file, extended);

    Source src{effective_file, fs::path(effective_file).parent_path(), "", ""};
    std::vector<ChainEntry> chain;
    if (!effective_file.empty()) chain.push_back({canonicalOf(effective_file), effective_file});
    Json resolved;
    DiagramNode node = load(effective, src, [&](const std::vector<VariableDef>& declared) {
      std::vector<std::string> names;
      for (const auto& d : declared) names.push_back(d.name);
      std::vector<VariableDef> out;
      // Innermost extension first, so the file the user named wins, and --set over all of them.
      for (auto level = levels.rbegin(); level != levels.rend(); ++level)
        for (const auto& def : *level) {
          if (std::none_of(declared.begin(), declared.end(),
                           [&](const VariableDef& d) { return d.name == def.name; }))
            throw Error(ErrorCode::UnknownVariable, def.where,
                        "variable '" + def.name + "' is not a variable of the extended diagram " +
                            effective_file + didYouMean(def.name, names));
          out.push_back(def);
        }
      for (auto& def : setOverrides(declared, extended.empty() ? src : top)) out.push_back(std::move(def));
      return out;
    }, chain, true, resolved);
    // Converted once here: every level's resolved stays an ordered Json until it is inlined.
    node.resolved = nlohmann::json(std::move(resolved));
    if (!extended.empty()) node.resolved["extended_by"] = extended;
    return node;
  }

 private:
  // "extends": BASE makes this document BASE with its variables and simulation keys overridden
  // (and its name and description replaced). Replaces `doc`/`file` by the base, repeatedly for a
  // chain, and returns each extending level's variable overrides, outermost first.
  std::vector<std::vector<VariableDef>> resolveExtends(Json& doc, std::string& file,
                                                       std::vector<std::string>& extended) const {
    std::vector<std::vector<VariableDef>> levels;
    std::vector<fs::path> seen;
    while (doc.is_object() && doc.contains("extends")) {
      const Location here{file, "", ""};
      checkKeys(doc, {"$schema", "format", "extends", "name", "description", "variables", "simulation"},
                here, "a diagram that extends another");
      if (!doc.contains("format") || !doc["format"].is_string() || doc["format"].get<std::string>() != kFormat)
        throw Error(doc.contains("format") ? ErrorCode::Format : ErrorCode::MissingKey,
                    {file, doc.contains("format") ? "/format" : "", ""},
                    std::string("expected \"format\": \"") + kFormat + "\"");
      const Json& ext = doc["extends"];
      if (!ext.is_string() || ext.get<std::string>().empty())
        throw Error(ErrorCode::ParamKind, {file, "/extends", ""},
                    "\"extends\" must name the base diagram file, got " + jsonTypeName(ext));
      fs::path base = ext.get<std::string>();
      if (base.is_relative()) base = fs::path(file).parent_path() / base;
      const std::string base_display = base.lexically_normal().string();
      if (!file.empty()) seen.push_back(canonicalOf(file));
      if (std::find(seen.begin(), seen.end(), canonicalOf(base)) != seen.end())
        throw Error(ErrorCode::Include, {file, "/extends", ""},
                    "\"extends\" chain returns to " + base_display);
      const auto text = detail::readTextFile(base);
      if (!text)
        throw Error(ErrorCode::Include, {file, "/extends", ""},
                    "cannot read the extended diagram " + base_display);
      Json base_doc = detail::parseJsonText(*text, base_display);
      if (!base_doc.is_object())
        throw Error(ErrorCode::ParamKind, {base_display, "", ""},
                    "a diagram must be a JSON object, got " + jsonTypeName(base_doc));

      levels.push_back(doc.contains("variables")
                           ? detail::parseVariables(doc["variables"], here, "/variables",
                                                    fs::path(file).parent_path())
                           : std::vector<VariableDef>{});
      for (const char* key : {"name", "description"})
        if (doc.contains(key)) base_doc[key] = doc[key];
      if (doc.contains("simulation")) {
        if (!doc["simulation"].is_object())
          throw Error(ErrorCode::ParamKind, {file, "/simulation", ""},
                      "\"simulation\" must be an object, got " + jsonTypeName(doc["simulation"]));
        if (!base_doc.contains("simulation")) base_doc["simulation"] = Json::object();
        for (const auto& [key, value] : doc["simulation"].items()) base_doc["simulation"][key] = value;
      }
      extended.push_back(file);
      doc = std::move(base_doc);
      file = base_display;
    }
    return levels;
  }

 
  // --set VAR=VALUE: a string variable takes the raw text (relative to the current directory);
  // a numeric one takes VALUE as JSON, else as an expression over the diagram's variables.
  std::vector<VariableDef> setOverrides(const std::vector<VariableDef>& declared,
                                        const Source& src) const {
    std::vector<VariableDef> out;
    std::vector<std::string> names;
    for (const auto& d : declared) names.push_back(d.name);
    for (const auto& [name, text] : options_.set) {
      auto it = std::find_if(declared.begin(), declared.end(),
                             [&n = name](const VariableDef& d) { return d.name == n; });
      if (it == declared.end())
        throw Error(ErrorCode::UnknownVariable, src.at("/variables"),
                    "--set " + name + "=" + text + ": the diagram has no variable '" + name + "'" +
                        didYouMean(name, names));
      VariableDef def;
      def.name = name;
      def.source = "--set " + name + "=" + text;
      def.where = src.at(childPointer("/variables", name));
      if (it->isString()) {
        Variable v;
        v.is_string = true;
        v.text = text;
        v.where = def.where;  // base_dir empty: relative to the current directory
        def.ready = std::move(v);
      } else {
        Json parsed = Json::parse(text, nullptr, /*allow_exceptions=*/false);
        def.numeric = (parsed.is_number() || parsed.is_array()) ? parsed : Json(text);
      }
      out.push_back(std::move(def));
    }
    return out;
  }

  // `resolved_out`: this level's resolved JSON (DiagramNode::resolved is set on the top only).
  DiagramNode load(const Json& doc, const Source& src, const OverrideBuilder& overrides,
                   std::vector<ChainEntry>& chain, bool top, Json& resolved_out) {
    const Location here = src.at("");
    if (!doc.is_object())
      throw Error(ErrorCode::ParamKind, here,
                  "a diagram must be a JSON object, got " + jsonTypeName(doc));
    checkKeys(doc, {"$schema", "format", "name", "description", "variables", "simulation",
                    "blocks", "connections", "log"},
              here, "");
    if (!doc.contains("format"))
      throw Error(ErrorCode::MissingKey, here,
                  std::string("missing \"format\": expected \"") + kFormat + "\"");
    if (!doc["format"].is_string() || doc["format"].get<std::string>() != kFormat)
      throw Error(ErrorCode::Format, src.at("/format"),
                  "format " + doc["format"].dump() + " is not supported; expected \"" + kFormat +
                      "\"");

    DiagramNode node;
    node.file = src.file;
    node.pointer = src.prefix;
    node.name = src.block_path.empty() ? fs::path(src.file).stem().string()
                                       : src.block_path.substr(src.block_path.rfind('/') + 1);
    Json resolved = Json::object();
    resolved["format"] = kFormat;
    for (const char* key : {"name", "description"}) {
      if (!doc.contains(key)) continue;
      if (!doc[key].is_string())
        throw Error(ErrorCode::ParamKind, src.at(std::string("/") + key),
                    std::string("\"") + key + "\" must be a string, got " + jsonTypeName(doc[key]));
      resolved[key] = doc[key];
    }
    if (doc.contains("name")) node.name = doc["name"].get<std::string>();
    resolved["name"] = node.name;

    // Variables: declarations, overrides in place of the declarations, evaluation.
    std::vector<VariableDef> defs;
    if (doc.contains("variables"))
      defs = detail::parseVariables(doc["variables"], here, src.prefix + "/variables", src.dir);
    for (auto& o : overrides(defs)) {
      auto it = std::find_if(defs.begin(), defs.end(),
                             [&](const VariableDef& d) { return d.name == o.name; });
      detail::applyOverride(*it, std::move(o), src.file);
    }
    Env env = detail::evaluateVariables(defs);
    Json vars = Json::object();
    for (const auto& d : defs)
      vars[d.name] = detail::variableJson(env.vars.at(d.name), env.flat.count(d.name) != 0);
    resolved["variables"] = std::move(vars);

    if (top) {
      node.simulation = simulation(doc, src, env);
      resolved["simulation"] = simulationJson(*node.simulation);
    }

    // Blocks.
    if (!doc.contains("blocks"))
      throw Error(ErrorCode::MissingKey, here, "missing \"blocks\": expected an array of blocks");
    const Json& blocks = doc["blocks"];
    if (!blocks.is_array())
      throw Error(ErrorCode::ParamKind, src.at("/blocks"),
                  "\"blocks\" must be an array of block objects, got " + jsonTypeName(blocks));
    if (blocks.empty())
      throw Error(ErrorCode::ParamValue, src.at("/blocks"),
                  "\"blocks\" is empty; a diagram needs at least one block");
    std::map<std::string, std::string> ids;  // id -> pointer of its first definition
    Json resolved_blocks = Json::array();
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      Json rb;
      node.blocks.push_back(block(blocks[i], childPointer("/blocks", i), src, env, ids, chain, rb));
      resolved_blocks.push_back(std::move(rb));
    }
    resolved["blocks"] = std::move(resolved_blocks);

    resolved["connections"] = connections(doc, src, node);
    resolved["log"] = logs(doc, src, node);

    node.variables = std::move(env.vars);
    resolved_out = std::move(resolved);
    return node;
  }

  SimulationSpec simulation(const Json& doc, const Source& src, const Env& env) const {
    SimulationSpec spec;
    spec.where = src.at("/simulation");
    Location log_where = spec.where;
    if (doc.contains("simulation")) {
      const Json& s = doc["simulation"];
      if (!s.is_object())
        throw Error(ErrorCode::ParamKind, spec.where,
                    "\"simulation\" must be an object, got " + jsonTypeName(s));
      static const std::vector<std::string> solvers = {"rk4", "euler", "dopri5"};
      checkKeys(s, {"t_final", "solver", "step", "rtol", "atol", "seed", "log_interval"},
                spec.where, "\"simulation\"");
      for (const auto& [key, value] : s.items()) {
        const Location w = src.at("/simulation/" + key);
        const std::string what = "simulation." + key;
        if (key == "solver") {
          const std::string solver = detail::evalText(value, env, src.dir, w, what).text;
          if (std::find(solvers.begin(), solvers.end(), solver) == solvers.end())
            throw Error(ErrorCode::ParamValue, w,
                        "unknown solver '" + solver + "'" + didYouMean(solver, solvers) +
                            "; expected rk4, euler or dopri5");
          spec.solver = solver;
          continue;
        }
        const double x = detail::evalScalar(value, env, w, what);
        if (key == "t_final" || key == "step" || key == "log_interval")
          units::checkBareName(value, env.vars, "s", what, w);
        const auto positive = [&](ErrorCode code) {
          if (!(x > 0.0))
            throw Error(code, w, what + " must be > 0, got " + detail::formatNumber(x));
          return x;
        };
        if (key == "t_final") spec.t_final = positive(ErrorCode::ParamValue);
        if (key == "step") spec.step = positive(ErrorCode::SampleTime);
        if (key == "rtol") spec.rtol = positive(ErrorCode::ParamValue);
        if (key == "atol") spec.atol = positive(ErrorCode::ParamValue);
        if (key == "seed") {
          if (x < 0.0 || x != std::floor(x) || x > 9.0e15)
            throw Error(ErrorCode::ParamValue, w,
                        "simulation.seed must be an integer >= 0, got " + value.dump());
          spec.seed = static_cast<std::uint64_t>(x);
        }
        if (key == "log_interval") {
          if (x < 0.0)
            throw Error(ErrorCode::SampleTime, w,
                        "simulation.log_interval must be 0 (every step) or a positive multiple "
                        "of simulation.step, got " + detail::formatNumber(x));
          spec.log_interval = x;
          log_where = w;
        }
      }
    }
    if (options_.t_final) {
      if (!(*options_.t_final > 0.0) || !std::isfinite(*options_.t_final))
        throw Error(ErrorCode::Usage, spec.where,
                    "--t-final must be a finite time > 0, got " + detail::formatNumber(*options_.t_final));
      spec.t_final = *options_.t_final;
    }
    if (options_.seed) spec.seed = *options_.seed;
    if (spec.log_interval > 0.0) {
      const double k = spec.log_interval / spec.step;
      if (std::round(k) < 1.0 || std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k))
        throw Error(ErrorCode::SampleTime, log_where,
                    "simulation.log_interval " + detail::formatNumber(spec.log_interval) +
                        " is not a positive integer multiple of simulation.step " +
                        detail::formatNumber(spec.step));
    }
    return spec;
  }

  static Json simulationJson(const SimulationSpec& s) {
    Json j = Json::object();
    j["t_final"] = s.t_final;
    j["solver"] = s.solver;
    j["step"] = s.step;
    j["rtol"] = s.rtol;
    j["atol"] = s.atol;
    j["seed"] = s.seed;
    j["log_interval"] = s.log_interval;
    return j;
  }

  BlockNode block(const Json& b, const std::string& rel, const Source& src, const Env& env,
                  std::map<std::string, std::string>& ids, std::vector<ChainEntry>& chain,
                  Json& resolved) {
    Location where = src.at(rel);
    if (!b.is_object())
      throw Error(ErrorCode::ParamKind, where,
                  "a block must be an object with \"id\" and \"type\", got " + jsonTypeName(b));
    const std::string& id = requireString(b, "id", where, "a block");
    if (!detail::isIdentifier(id, /*allow_dash=*/true))
      throw Error(ErrorCode::ParamValue, src.at(rel + "/id"),
                  "block id '" + id + "' must match [A-Za-z_][A-Za-z0-9_-]*");
    if (auto [it, fresh] = ids.emplace(id, src.prefix + rel); !fresh)
      throw Error(ErrorCode::ParamValue, src.at(rel + "/id"),
                  "duplicate block id '" + id + "' (first defined at " + it->second + ")");

    BlockNode node;
    node.id = id;
    node.path = src.block_path.empty() ? id : src.block_path + "/" + id;
    where.block_path = node.path;
    node.where = where;
    const auto loc = [&](const std::string& sub) { return withPointer(where, where.pointer + sub); };

    checkKeys(b, {"id", "type", "params", "sample_time", "diagram", "doc"}, where,
              "block '" + id + "'");
    node.type = requireString(b, "type", where, "block '" + id + "'");
    const BlockTypeInfo& info = registry_.get(node.type, loc("/type"));
    if (b.contains("doc") && !b["doc"].is_string())
      throw Error(ErrorCode::ParamKind, loc("/doc"), "\"doc\" must be a string");

    const Json empty = Json::object();
    const Json& params = b.contains("params") ? b["params"] : empty;
    if (!params.is_object())
      throw Error(ErrorCode::ParamKind, loc("/params"),
                  "\"params\" must be an object of name: value, got " + jsonTypeName(params));

    resolved = Json::object();
    resolved["id"] = id;
    resolved["type"] = node.type;
    if (b.contains("doc")) resolved["doc"] = b["doc"];

    // sample_time: on the block, or among its params.
    if (b.contains("sample_time") && params.contains("sample_time"))
      throw Error(ErrorCode::SampleTime, loc("/params/sample_time"),
                  "sample_time is given both on the block and in its params; give it once");
    if (b.contains("sample_time") || params.contains("sample_time")) {
      const bool on_block = b.contains("sample_time");
      node.sample_time_where = loc(on_block ? "/sample_time" : "/params/sample_time");
      const Json& st = on_block ? b["sample_time"] : params["sample_time"];
      node.sample_time = detail::evalSampleTime(st, env, node.sample_time_where);
      units::checkBareName(st, env.vars, "s", "sample_time", node.sample_time_where);
      resolved["sample_time"] = detail::sampleTimeJson(*node.sample_time);
    }

    if (node.type == kSuperBlock) {
      superBlock(b, params, src, env, node, chain, resolved);
      return node;
    }
    if (b.contains("diagram"))
      throw Error(ErrorCode::UnknownKey, loc("/diagram"),
                  "\"diagram\" is only allowed on SuperBlock blocks, not on " + node.type);

    std::vector<std::string> declared;
    for (const auto& spec : info.params) declared.push_back(spec.name);
    for (const auto& [key, value] : params.items()) {
      if (key == "sample_time" || std::find(declared.begin(), declared.end(), key) != declared.end())
        continue;
      throw Error(ErrorCode::UnknownKey, loc(childPointer("/params", key)),
                  "unknown parameter '" + key + "' of " + node.type + suggestion(key, declared));
    }
    std::map<std::string, ParamValue> values;
    Json resolved_params = Json::object();
    for (const auto& spec : info.params) {
      ParamValue v;
      if (params.contains(spec.name)) {
        const Location w = loc(childPointer("/params", spec.name));
        v = detail::evalParam(spec, node.type, params[spec.name], env, src.dir, w, true);
        units::checkBareName(params[spec.name], env.vars, spec.unit, "'" + spec.name + "' of " + node.type, w);
      } else if (spec.default_value.is_null()) {
        throw Error(ErrorCode::MissingKey, loc(b.contains("params") ? "/params" : ""),
                    "missing required parameter '" + spec.name + "' of " + node.type + " (" +
                        toString(spec.kind) + (spec.doc.empty() ? "" : ": " + spec.doc) + ")");
      } else {
        try {
          v = detail::evalParam(spec, node.type, Json(spec.default_value), env, src.dir,
                                loc("/params"), false);
        } catch (const Error& e) {
          throw Error(e.code(), e.where(),
                      e.message() + " (in the default value that block type " + node.type +
                          " declares)");
        }
      }
      resolved_params[spec.name] = detail::paramJson(v);
      values.emplace(spec.name, std::move(v));
    }
    resolved["params"] = std::move(resolved_params);
    node.params = Params(node.type, where, std::move(values));
    return node;
  }

  void superBlock(const Json& b, const Json& params, const Source& src, const Env& env,
                  BlockNode& node, std::vector<ChainEntry>& chain, Json& resolved) {
    const Location& where = node.where;
    const auto loc = [&](const std::string& sub) { return withPointer(where, where.pointer + sub); };
    node.params = Params(node.type, where, {});
    if (!b.contains("diagram"))
      throw Error(ErrorCode::MissingKey, where,
                  "SuperBlock '" + node.id +
                      "' needs \"diagram\": a file name or an inline diagram object");
    const Json& d = b["diagram"];
    const Location dwhere = loc("/diagram");

    Source sub;
    Json loaded;  // the sub-diagram file's content
    const Json* sub_doc = &d;
    bool pushed = false;
    if (d.is_object()) {
      sub = {src.file, src.dir, dwhere.pointer, node.path};
    } else if (d.is_string()) {
      const detail::Text t =
          detail::evalText(d, env, src.dir, dwhere, "\"diagram\" of SuperBlock '" + node.id + "'");
      const std::string file = detail::resolvePath(t);
      const fs::path canonical = canonicalOf(file);
      for (const auto& c : chain)
        if (c.canonical == canonical) {
          std::string list;
          for (const auto& e : chain) list += e.display + " -> ";
          throw Error(ErrorCode::Include, dwhere,
                      "recursive superblock: " + list + file + " (a diagram cannot contain itself)");
        }
      const auto text = detail::readTextFile(file);
      if (!text) {
        std::error_code ec;
        const bool exists = fs::exists(file, ec);
        throw Error(ErrorCode::Include, dwhere,
                    "cannot read sub-diagram file '" + file + "'" +
                        (exists ? "" : ": no such file") + " (written as '" + t.text +
                        "', relative to the directory of the file that names it)");
      }
      try {
        loaded = detail::parseJsonText(*text, file);
      } catch (const Error& e) {
        Location l = e.where();
        l.block_path = node.path;
        throw Error(e.code(), l, e.message());
      }
      sub_doc = &loaded;
      sub = {file, fs::path(file).parent_path(), "", node.path};
      chain.push_back({canonical, file});
      pushed = true;
    } else {
      throw Error(ErrorCode::ParamKind, dwhere,
                  "\"diagram\" must be a file name or an inline diagram object, got " +
                      jsonTypeName(d));
    }

    // The superblock's params override the sub-diagram's variables; values are written in, and
    // evaluated against, the including diagram.
    Json resolved_params = Json::object();
    const OverrideBuilder overrides = [&](const std::vector<VariableDef>& declared) {
      std::vector<std::string> names;
      for (const auto& dcl : declared) names.push_back(dcl.name);
      std::vector<VariableDef> out;
      for (const auto& [key, value] : params.items()) {
        if (key == "sample_time") continue;
        const Location w = loc(childPointer("/params", key));
        auto it = std::find_if(declared.begin(), declared.end(),
                               [&k = key](const VariableDef& v) { return v.name == k; });
        if (it == declared.end())
          throw Error(ErrorCode::UnknownKey, w,
                      "unknown parameter '" + key + "' of SuperBlock '" + node.id +
                          "': its diagram has no variable '" + key + "'" +
                          suggestion(key, names, "variables"));
        const std::string what = "parameter '" + key + "' of SuperBlock '" + node.id + "'";
        VariableDef def;
        def.name = key;
        def.where = w;
        def.source = what;
        Variable v;
        v.where = w;
        if (it->isString()) {
          const detail::Text t = detail::evalText(value, env, src.dir, w, what);
          v.is_string = true;
          v.text = t.text;
          v.base_dir = t.base_dir;
        } else {
          const detail::Numeric n = detail::evalNumeric(value, env, w, what);
          v.number = n.m;
          def.ready_flat = n.shape == detail::Numeric::Shape::Flat;
        }
        units::checkBareName(value, env.vars, it->unit, "'" + key + "' of SuperBlock '" + node.id + "'", w);
        resolved_params[key] = detail::variableJson(v, def.ready_flat);
        def.ready = std::move(v);
        out.push_back(std::move(def));
      }
      return out;
    };
    Json child_resolved;
    DiagramNode child = load(*sub_doc, sub, overrides, chain, false, child_resolved);
    if (pushed) chain.pop_back();
    resolved["params"] = std::move(resolved_params);
    resolved["diagram"] = std::move(child_resolved);
    node.sub = std::make_unique<DiagramNode>(std::move(child));
  }

  static Json connections(const Json& doc, const Source& src, DiagramNode& node) {
    Json out = Json::array();
    if (!doc.contains("connections")) return out;
    const Json& cs = doc["connections"];
    if (!cs.is_array())
      throw Error(ErrorCode::ParamKind, src.at("/connections"),
                  "\"connections\" must be an array of [\"block.port\", \"block.port\"] pairs, "
                  "got " + jsonTypeName(cs));
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string rel = childPointer("/connections", i);
      const Json& c = cs[i];
      if (!c.is_array() || c.size() != 2)
        throw Error(ErrorCode::Connection, src.at(rel),
                    "a connection must be a pair [\"from_block.port\", \"to_block.port\"], got " +
                        c.dump());
      for (std::size_t k = 0; k < 2; ++k)
        if (!c[k].is_string() || !isEndpoint(c[k].get<std::string>()))
          throw Error(ErrorCode::Connection, src.at(childPointer(rel, k)),
                      "connection endpoint " + c[k].dump() +
                          " must be a string \"block.port\" (one dot between a block id of this "
                          "diagram and a port name)");
      node.connections.push_back({c[0].get<std::string>(), c[1].get<std::string>(), src.at(rel)});
      out.push_back(c);
    }
    return out;
  }

  static Json logs(const Json& doc, const Source& src, DiagramNode& node) {
    Json out = Json::array();
    if (!doc.contains("log")) return out;
    const Json& ls = doc["log"];
    if (!ls.is_array())
      throw Error(ErrorCode::ParamKind, src.at("/log"),
                  "\"log\" must be an array of signals, got " + jsonTypeName(ls));
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const std::string rel = childPointer("/log", i);
      const Json& l = ls[i];
      DiagramNode::Log entry;
      entry.where = src.at(rel);
      std::string signal_rel = rel;
      if (l.is_string()) {
        entry.signal = l.get<std::string>();
      } else if (l.is_object()) {
        checkKeys(l, {"signal", "name", "group"}, entry.where, "a log entry");
        entry.signal = requireString(l, "signal", entry.where, "a log entry");
        signal_rel = rel + "/signal";
        if (l.contains("name")) entry.name = requireString(l, "name", entry.where, "a log entry");
        if (l.contains("group")) entry.group = requireString(l, "group", entry.where, "a log entry");
      } else {
        throw Error(ErrorCode::ParamKind, entry.where,
                    "a log entry must be \"block.port\" or {\"signal\": ..., \"name\": ..., "
                    "\"group\": ...}, got " + jsonTypeName(l));
      }
      if (!isSignalPath(entry.signal))
        throw Error(ErrorCode::Connection, src.at(signal_rel),
                    "log signal '" + entry.signal +
                        "' must be \"block.port\" (or \"superblock.block.port\" to reach inside a "
                        "superblock)");
      if (entry.name.empty()) entry.name = entry.signal;
      Json j = Json::object();
      j["signal"] = entry.signal;
      j["name"] = entry.name;
      if (!entry.group.empty()) j["group"] = entry.group;
      out.push_back(std::move(j));
      node.logs.push_back(std::move(entry));
    }
    return out;
  }

  const Registry& registry_;
  const LoadOptions& options_;
};

}  // namespace

DiagramNode loadDiagram(const std::filesystem::path& file, const Registry& registry,
                        const LoadOptions& options) {
  const std::string display = file.string();
  const auto text = detail::readTextFile(file);
  if (!text) {
    std::error_code ec;
    throw Error(ErrorCode::Io, {display, "", ""},
                std::filesystem::exists(file, ec) ? "cannot read the diagram file"
                                                  : "diagram file not found");
  }
  const Json doc = detail::parseJsonText(*text, display);
  return Loader(registry, options).loadTop(doc, display);
}

DiagramNode loadDiagram(const nlohmann::json& doc, const std::filesystem::path& file,
                        const Registry& registry, const LoadOptions& options) {
  return Loader(registry, options).loadTop(Json(doc), file.string());
}

}  // namespace superblock
