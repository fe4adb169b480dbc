#include "load/loader_variables.hpp"

#include <set>

#include "load/expression.hpp"
#include "load/units.hpp"

namespace superblock::detail {

namespace {

void collectNames(const Json& value, std::set<std::string>& out) {
  if (value.is_string()) {
    for (auto& n : expressionNames(value.get<std::string>())) out.insert(n);
  } else if (value.is_array()) {
    for (const auto& el : value) collectNames(el, out);
  }
}

Variable stringVariable(const std::string& text, const std::filesystem::path& dir,
                        const Location& where) {
  Variable v;
  v.is_string = true;
  v.text = text;
  v.base_dir = dir;
  v.where = where;
  return v;
}

}  // namespace

std::vector<VariableDef> parseVariables(const Json& section, const Location& base,
                                        const std::string& pointer,
                                        const std::filesystem::path& dir) {
  if (!section.is_object())
    throw Error(ErrorCode::ParamKind, at(base, pointer),
                "\"variables\" must be an object of name: value, got " + jsonTypeName(section));
  std::vector<VariableDef> defs;
  for (const auto& [name, raw] : section.items()) {
    const std::string ptr = childPointer(pointer, name);
    if (!isExpressionName(name))
      throw Error(ErrorCode::ParamValue, at(base, ptr),
                  "variable name '" + name +
                      "' cannot be used in expressions: expected an identifier "
                      "[A-Za-z_][A-Za-z0-9_]* of at most 100 characters that is not a muparser "
                      "function name");
    VariableDef def;
    def.name = name;
    def.source = "variable '" + name + "'";
    def.where = at(base, ptr);
    const Json* value = &raw;
    if (raw.is_object()) {
      static const std::vector<std::string> keys = {"value", "expr", "doc", "unit"};
      for (const auto& [k, v] : raw.items()) {
        if (std::find(keys.begin(), keys.end(), k) == keys.end())
          throw Error(ErrorCode::UnknownKey, at(base, childPointer(ptr, k)),
                      "unknown key '" + k + "' in variable '" + name + "'" + didYouMean(k, keys) +
                          " (allowed: value, expr, doc, unit)");
        if ((k == "doc" || k == "unit") && !v.is_string())
          throw Error(ErrorCode::ParamKind, at(base, childPointer(ptr, k)),
                      "\"" + k + "\" of variable '" + name + "' must be a string");
      }
      if (raw.contains("unit")) {
        def.unit = raw["unit"].get<std::string>();
        def.unit_where = at(base, childPointer(ptr, "unit"));
        units::parse(def.unit, def.unit_where, "variable '" + name + "'");
      }
      const bool has_value = raw.contains("value"), has_expr = raw.contains("expr");
      if (has_value == has_expr)
        throw Error(has_value ? ErrorCode::ParamValue : ErrorCode::MissingKey, def.where,
                    "variable '" + name + "' needs exactly one of \"value\" or \"expr\"");
      if (has_expr) {
        def.where = at(base, childPointer(ptr, "expr"));
        if (!raw["expr"].is_string())
          throw Error(ErrorCode::ParamKind, def.where,
                      "\"expr\" of variable '" + name + "' must be an expression string, got " +
                          jsonTypeName(raw["expr"]));
        def.numeric = raw["expr"];
        defs.push_back(std::move(def));
        continue;
      }
      def.where = at(base, childPointer(ptr, "value"));
      value = &raw["value"];
    }
    if (value->is_string()) {
      def.ready = stringVariable(value->get<std::string>(), dir, def.where);
    } else if (value->is_number() || value->is_array()) {
      def.numeric = *value;
    } else {
      throw Error(ErrorCode::ParamKind, def.where,
                  "variable '" + name +
                      "' must be a number, an array (vector), an array of rows (matrix), a "
                      "string, or an object with \"value\" or \"expr\"; got " +
                      jsonTypeName(*value));
    }
    defs.push_back(std::move(def));
  }
  return defs;
}

void applyOverride(VariableDef& declared, VariableDef o, const std::string& file) {
  if (!declared.unit.empty()) {
    units::check(o.unit, o.source, declared.unit, "variable '" + declared.name + "' of " + file, o.unit_where);
    o.unit = declared.unit;
    o.unit_where = declared.unit_where;
  }
  declared = std::move(o);
}

Env evaluateVariables(const std::vector<VariableDef>& defs) {
  std::set<std::string> declared;
  for (const auto& d : defs) declared.insert(d.name);

  // The other variables of this diagram that each definition names.
  std::vector<std::set<std::string>> deps(defs.size());
  for (std::size_t i = 0; i < defs.size(); ++i) {
    if (defs[i].ready) continue;
    std::set<std::string> names;
    collectNames(defs[i].numeric, names);
    if (names.count(defs[i].name))
      throw Error(ErrorCode::Expression, defs[i].where,
                  defs[i].source + " is defined in terms of itself");
    for (const auto& n : names)
      if (declared.count(n)) deps[i].insert(n);
  }

  Env env;
  std::vector<bool> done(defs.size(), false);
  for (std::size_t count = 0; count < defs.size(); ++count) {
    // The first pending definition in file order whose dependencies are all evaluated.
    std::size_t pick = defs.size();
    for (std::size_t i = 0; i < defs.size() && pick == defs.size(); ++i) {
      if (done[i]) continue;
      bool ready = true;
      for (const auto& n : deps[i]) ready = ready && env.vars.count(n);
      if (ready) pick = i;
    }
    if (pick == defs.size()) {
      std::string cycle;
      std::size_t first = defs.size();
      for (std::size_t i = 0; i < defs.size(); ++i)
        if (!done[i]) {
          cycle += (cycle.empty() ? "'" : ", '") + defs[i].name + "'";
          if (first == defs.size()) first = i;
        }
      throw Error(ErrorCode::Expression, defs[first].where,
                  "variables " + cycle + " are defined in terms of each other (circular definition)");
    }
    const VariableDef& d = defs[pick];
    done[pick] = true;
    if (d.ready) {
      env.vars[d.name] = *d.ready;
      env.vars[d.name].unit = d.unit;
      if (d.ready_flat) env.flat.insert(d.name);
      continue;
    }
    Numeric n;
    try {
      n = evalNumeric(d.numeric, env, d.where, d.source);
      units::checkBareName(d.numeric, env.vars, d.unit, "variable '" + d.name + "'", d.where);
    } catch (const Error& e) {
      // An override's error must say it came from the command line, not from the file.
      if (d.source.rfind("--set ", 0) != 0) throw;
      throw Error(e.code(), e.where(), d.source + ": " + e.message());
    }
    Variable v;
    v.number = n.m;
    v.unit = d.unit;
    v.where = d.where;
    env.vars[d.name] = std::move(v);
    if (n.shape == Numeric::Shape::Flat) env.flat.insert(d.name);
  }
  return env;
}

}  // namespace superblock::detail
