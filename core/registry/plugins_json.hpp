// The "plugins" entry of run.json and of a sweep's manifest.json: what produced the results.
#pragma once

#include <nlohmann/json.hpp>

#include "superblock/host/registry.hpp"

namespace superblock::detail {

inline nlohmann::json pluginsJson(const Registry& registry) {
  nlohmann::json plugins = nlohmann::json::array();
  for (const PluginInfo& p : registry.plugins())
    plugins.push_back({{"name", p.name}, {"version", p.version}, {"api", p.api}, {"file", p.file}});
  return plugins;
}

}  // namespace superblock::detail
