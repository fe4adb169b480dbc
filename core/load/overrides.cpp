// What overrides a diagram's variables: on the top diagram, the variables of the files that extend
// it and --set; on a sub-diagram, its SuperBlock's params. Each override is a VariableDef that takes
// the place of the declaration it names.
#include <algorithm>

#include "load/load_internal.hpp"
#include "load/units.hpp"
#include "superblock/host/limits.hpp"

namespace superblock::detail {

namespace {

std::vector<std::string> namesOf(const std::vector<VariableDef>& declared) {
  std::vector<std::string> names;
  for (const auto& d : declared) names.push_back(d.name);
  return names;
}

// --set VAR=VALUE: a string variable takes the raw text (relative to the current directory);
// a numeric one takes VALUE as JSON, else as an expression over the diagram's variables.
std::vector<VariableDef> setOverrides(const std::vector<VariableDef>& declared,
                                      const std::map<std::string, std::string>& set, const Source& src) {
  std::vector<VariableDef> out;
  const std::vector<std::string> names = namesOf(declared);
  for (const auto& [name, text] : set) {
    auto it = std::find_if(declared.begin(), declared.end(), [&n = name](const VariableDef& d) { return d.name == n; });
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
      const auto shallow = [&](int depth, nlohmann::detail::parse_event_t event, Json&) {
        using E = nlohmann::detail::parse_event_t;
        if ((event == E::object_start || event == E::array_start) && depth >= limits::kMaxJsonDepth)
          throw Error(ErrorCode::ParamValue, def.where,
                      "--set " + name + ": the value is nested deeper than " +
                          std::to_string(limits::kMaxJsonDepth) + " levels of arrays and objects");
        return true;
      };
      Json parsed = Json::parse(text, shallow, /*allow_exceptions=*/false);
      def.numeric = (parsed.is_number() || parsed.is_array()) ? parsed : Json(text);
    }
    out.push_back(std::move(def));
  }
  return out;
}

}  // namespace

std::vector<VariableDef> topOverrides(const std::vector<VariableDef>& declared,
                                      const std::vector<std::vector<VariableDef>>& levels,
                                      const std::string& base_file,
                                      const std::map<std::string, std::string>& set, const Source& set_src) {
  const std::vector<std::string> names = namesOf(declared);
  std::vector<VariableDef> out;
  // Innermost extension first, so the file the user named wins, and --set over all of them.
  for (auto level = levels.rbegin(); level != levels.rend(); ++level)
    for (const auto& def : *level) {
      if (std::none_of(declared.begin(), declared.end(), [&](const VariableDef& d) { return d.name == def.name; }))
        throw Error(ErrorCode::UnknownVariable, def.where,
                    "variable '" + def.name + "' is not a variable of the extended diagram " + base_file +
                        didYouMean(def.name, names));
      out.push_back(def);
    }
  for (auto& def : setOverrides(declared, set, set_src)) out.push_back(std::move(def));
  return out;
}

std::vector<VariableDef> superBlockOverrides(const std::vector<VariableDef>& declared, const Json& params,
                                             const Env& env, const Source& src, const BlockNode& node,
                                             Json& resolved_params) {
  const std::vector<std::string> names = namesOf(declared);
  std::vector<VariableDef> out;
  for (const auto& [key, value] : params.items()) {
    if (key == "sample_time") continue;
    const Location w = withPointer(node.where, node.where.pointer + childPointer("/params", key));
    auto it = std::find_if(declared.begin(), declared.end(), [&k = key](const VariableDef& v) { return v.name == k; });
    if (it == declared.end())
      throw Error(ErrorCode::UnknownKey, w,
                  "unknown parameter '" + key + "' of SuperBlock '" + node.id + "': its diagram has no variable '" +
                      key + "'" + suggestion(key, names, "variables"));
    const std::string what = "parameter '" + key + "' of SuperBlock '" + node.id + "'";
    VariableDef def;
    def.name = key;
    def.where = w;
    def.source = what;
    Variable v;
    v.where = w;
    if (it->isString()) {
      const Text t = evalText(value, env, src.dir, w, what);
      v.is_string = true;
      v.text = t.text;
      v.base_dir = t.base_dir;
    } else {
      const Numeric n = evalNumeric(value, env, w, what);
      v.number = n.m;
      def.ready_flat = n.shape == Numeric::Shape::Flat;
    }
    units::checkBareName(value, env.vars, it->unit, "'" + key + "' of SuperBlock '" + node.id + "'", w);
    resolved_params[key] = variableJson(v, def.ready_flat);
    def.ready = std::move(v);
    out.push_back(std::move(def));
  }
  return out;
}

}  // namespace superblock::detail
