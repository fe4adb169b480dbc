// The "variables" section of a diagram: declarations in file order, overrides (--set, a
// superblock's params), and evaluation in dependency order. Internal to the loader.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "load/loader_json.hpp"
#include "load/loader_values.hpp"

namespace superblock::detail {

// One variable definition, before evaluation.
struct VariableDef {
  std::string name;
  Location where;                // of the value as written
  std::string source;            // names it in messages: "variable 'wn'", "--set wn=5"
  std::optional<Variable> ready;  // already evaluated: string values, superblock params
  bool ready_flat = false;
  Json numeric;  // otherwise the numeric value to evaluate: number, array or expression string
  std::string unit;     // as declared (checked to parse); an override takes its declaration's
  Location unit_where;

  bool isString() const { return ready && ready->is_string; }
};

// Checks the section's structure and names. `base` gives file and block path, `pointer` the
// section's pointer; string values get `dir` as base_dir.
std::vector<VariableDef> parseVariables(const Json& section, const Location& base,
                                        const std::string& pointer,
                                        const std::filesystem::path& dir);

// Replaces `declared` by the override `o` (--set, a superblock's params, an extending file), which
// keeps the declared unit; a unit the override declares itself must agree with it. `file` declared it.
void applyOverride(VariableDef& declared, VariableDef o, const std::string& file);

// Evaluates the definitions, each after the variables its expressions name (file order
// otherwise), so that an override changes every variable defined from it. Throws Error.
Env evaluateVariables(const std::vector<VariableDef>& defs);

}  // namespace superblock::detail
