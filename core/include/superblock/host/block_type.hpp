// A block type as the registry holds it: the documentation derived from its declaration
// (sdk/declare.hpp) and its factory. Plugins never build one; the engine never switches on type ids.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/sdk/declare.hpp"

namespace superblock {

struct MetricSpec {
  std::string name;
  std::string doc;
  std::string when;  // "" = always
};

// A declared port or list of ports, as documented.
struct PortDoc {
  std::string name;        // "u", a variadic list "u1..un", or how the instance names them
  int width = -1;          // fixed width, or -1
  std::string width_rule;  // "same as u", "columns of B", ... ("" when fixed or inferred)
  std::string doc;
  std::string when;        // the condition under which it exists ("" = always)
};

struct BlockTypeInfo {
  std::string type;      // type id used in diagrams, e.g. "StateSpace"
  std::string category;  // "sources", "math", "continuous", "discrete", "nonlinear", "routing", ...
  std::string doc;       // one paragraph
  std::vector<ParamSpec> params;
  std::vector<PortDoc> inputs;
  std::vector<PortDoc> outputs;
  SampleTimeRule sample_time = SampleTimeRule::Inherited;
  std::string feedthrough;  // "y from u", "none", "y from u when D != 0", ...
  std::string states;       // "none", "continuous: one per element of u", ...
  std::vector<MetricSpec> metrics;
  nlohmann::json example;   // a block object as written in a diagram
  std::function<std::unique_ptr<Block>(const Params&)> create;
  std::shared_ptr<const detail::TypeRules> rules;
};

// The registry's entry of a declaration: every field derived from it. Error(Plugin) when the
// declaration's example is not a JSON object, or a feedthrough pair or a sameWidthAs names no
// declared port.
BlockTypeInfo describe(detail::DeclaredType declared);

// The metadata as JSON (everything but the factory), as printed by `superblock blocks --json`.
nlohmann::json toJson(const BlockTypeInfo& info);

}  // namespace superblock
