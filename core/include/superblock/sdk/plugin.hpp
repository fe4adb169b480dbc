// The plugin interface. A plugin is a Qt plugin (QPluginLoader) whose metadata file declares:
//   {"name": "std", "version": "1.0.0", "api": 1, "description": "...", "blocks": ["Gain", ...]}
// The loader checks the interface id, the api version and the block list against the registry
// BEFORE it instantiates the plugin, then checks that registerBlocks() added exactly those types.
//
//   class MyPlugin : public QObject, public superblock::BlockPlugin {
//     Q_OBJECT
//     Q_PLUGIN_METADATA(IID SUPERBLOCK_PLUGIN_IID FILE "my_plugin.json")
//     Q_INTERFACES(superblock::BlockPlugin)
//    public:
//     void registerBlocks(superblock::Registry& registry) override;
//   };
#pragma once

#include <QtPlugin>

#include "superblock/host/registry.hpp"

namespace superblock {

// Bump the trailing number together with kPluginApiVersion on any binary-incompatible change to
// Block, BlockTypeInfo, Params or Registry.
#define SUPERBLOCK_PLUGIN_IID "org.superblock.BlockPlugin/1"
inline constexpr int kPluginApiVersion = 1;

class BlockPlugin {
 public:
  virtual ~BlockPlugin() = default;
  virtual void registerBlocks(Registry& registry) = 0;
};

}  // namespace superblock

Q_DECLARE_INTERFACE(superblock::BlockPlugin, SUPERBLOCK_PLUGIN_IID)
