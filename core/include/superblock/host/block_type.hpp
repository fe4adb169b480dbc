// A block type: its metadata (parameters, ports, rates, states, metrics, example) and its factory.
// Plugins register block types in a Registry; the engine never switches on type names.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/sdk/block.hpp"
#include "superblock/sdk/params.hpp"
#include "superblock/sdk/sample_time.hpp"

namespace superblock {

struct MetricSpec {
  std::string name;
  std::string doc;
};

struct BlockTypeInfo {
  std::string type;      // type id used in diagrams, e.g. "StateSpace"
  std::string category;  // "sources", "math", "continuous", "discrete", "nonlinear", "routing", ...
  std::string doc;       // one paragraph
  std::vector<ParamSpec> params;
  std::vector<PortSpec> inputs;   // as documented; variadic ports written like "u1..un"
  std::vector<PortSpec> outputs;
  SampleTimeRule sample_time = SampleTimeRule::Inherited;
  std::string feedthrough;        // e.g. "y from u" / "none" / "y from u when D != 0"
  std::string states;             // e.g. "continuous: n = rows of A"
  std::vector<MetricSpec> metrics;
  nlohmann::json example;         // a block object as written in a diagram
  std::function<std::unique_ptr<Block>(const Params&)> create;
};

// The metadata as JSON (everything but the factory), as printed by `superblock blocks --json`.
nlohmann::json toJson(const BlockTypeInfo& info);

}  // namespace superblock
