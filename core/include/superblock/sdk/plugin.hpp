// The plugin interface. A plugin is a Qt plugin (QPluginLoader) whose metadata declares
//   {"name": "std", "version": "1.0.0", "api": 2, "description": "...", "blocks": ["Gain", ...]}
// superblock_add_plugin (cmake/SuperblockPlugin.cmake) writes both: the metadata, with the block
// list read from the sources' declarations, and the plugin object, which registers every type of
// the plugin's SUPERBLOCK_BLOCK(...) lines. A plugin author writes neither.
//
// The loader checks the interface id, the api version and the block list against the registry
// BEFORE it instantiates the plugin, then checks that registerBlocks() added exactly those types.
#pragma once

#include <vector>

#include <QtPlugin>

#include "superblock/sdk/api.hpp"
#include "superblock/sdk/declare.hpp"

namespace superblock {

class Registry;

class BlockPlugin {
 public:
  virtual ~BlockPlugin() = default;
  virtual void registerBlocks(Registry& registry) = 0;
};

namespace detail {
// Adds the declared types to the registry (libsuperblock); `kernels` is the text of the plugin's
// kernel headers (accelerator mode), or null.
void registerTypes(Registry& registry, const std::vector<DeclareFn>& types, const char* kernels);
}  // namespace detail

}  // namespace superblock

Q_DECLARE_INTERFACE(superblock::BlockPlugin, SUPERBLOCK_PLUGIN_IID)
