// Finding and loading block plugins with QPluginLoader.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "superblock/host/registry.hpp"

namespace superblock {

// The plugin search path: the given --plugin-path entries, then SUPERBLOCK_PLUGIN_PATH
// (colon-separated), then the build or installed plugin folder next to the executable (left out,
// with a line in `warnings`, when the executable's path cannot be read: never the working folder). A
// --plugin-path entry that is not a folder is Error(Usage); a SUPERBLOCK_PLUGIN_PATH entry that is
// not one is left out, with a line in `warnings` when given.
std::vector<std::filesystem::path> pluginSearchPath(const std::vector<std::string>& cli_paths,
                                                    std::vector<std::string>* warnings = nullptr);

// Load every shared library in the given folders (not recursive), in folder order and by file name
// within a folder, as loadPlugin() does. A plugin that fails is left out and recorded in
// registry.failures() (file, name and declared types as far as its metadata gave them, message),
// and loading goes on. Returns the number of plugins loaded.
int loadPlugins(Registry& registry, const std::vector<std::filesystem::path>& folders);

// Load one plugin file: read its metadata, check IID, "api" and the declared "blocks" (no
// duplicates with types already registered), then instantiate and call registerBlocks(), and check
// it registered exactly the declared types. Any failure is Error(Plugin) naming the library file,
// and leaves the registry as it was (what the plugin registered is removed, the library unloaded).
void loadPlugin(Registry& registry, const std::filesystem::path& file);

}  // namespace superblock
