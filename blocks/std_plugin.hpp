// The standard block library, loaded through the same plugin interface as users' plugins.
#pragma once

#include <QObject>

#include "superblock/sdk/plugin.hpp"

namespace superblock::stdblocks {

class StdPlugin : public QObject, public BlockPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SUPERBLOCK_PLUGIN_IID FILE "std_blocks.json")
  Q_INTERFACES(superblock::BlockPlugin)

 public:
  void registerBlocks(Registry& registry) override;
};

}  // namespace superblock::stdblocks
