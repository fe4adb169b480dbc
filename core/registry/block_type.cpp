#include "superblock/host/block_type.hpp"

namespace superblock {

namespace {
nlohmann::json portsJson(const std::vector<PortSpec>& ports) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : ports) {
    nlohmann::json j = {{"name", p.name}, {"doc", p.doc}};
    j["width"] = p.width >= 0 ? nlohmann::json(p.width) : nlohmann::json("inferred");
    out.push_back(std::move(j));
  }
  return out;
}
}  // namespace

nlohmann::json toJson(const BlockTypeInfo& info) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : info.params) {
    nlohmann::json j = {{"name", p.name}, {"kind", toString(p.kind)}, {"unit", p.unit}, {"doc", p.doc}};
    j["required"] = p.default_value.is_null();
    if (!p.default_value.is_null()) j["default"] = p.default_value;
    if (!p.choices.empty()) j["choices"] = p.choices;
    params.push_back(std::move(j));
  }
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& m : info.metrics) metrics.push_back({{"name", m.name}, {"doc", m.doc}});
  return {{"type", info.type},
          {"category", info.category},
          {"doc", info.doc},
          {"params", std::move(params)},
          {"inputs", portsJson(info.inputs)},
          {"outputs", portsJson(info.outputs)},
          {"sample_time", toString(info.sample_time)},
          {"feedthrough", info.feedthrough},
          {"states", info.states},
          {"metrics", std::move(metrics)},
          {"example", info.example}};
}

}  // namespace superblock
