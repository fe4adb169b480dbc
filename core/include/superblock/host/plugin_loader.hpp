// Finding and loading block plugins with QPluginLoader.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "superblock/host/registry.hpp"

namespace superblock {

// The plugin search path: the given --plugin-path entries, then SUPERBLOCK_PLUGIN_PATH
// (colon-separated), then the build or installed plugin folder next to the executable.
std::vector<std::filesystem::path> pluginSearchPath(const std::vector<std::string>& cli_paths);

// Load every shared library in the given folders (not recursive). For each: read its metadata,
// check IID, "api" and the declared "blocks" (no duplicates with types already registered), then
// instantiate and call registerBlocks(), and check it registered exactly the declared types.
// Any failure is Error(Plugin) naming the library file. Returns the number of plugins loaded.
int loadPlugins(Registry& registry, const std::vector<std::filesystem::path>& folders);

// Load one plugin file with the same checks.
void loadPlugin(Registry& registry, const std::filesystem::path& file);

}  // namespace superblock
