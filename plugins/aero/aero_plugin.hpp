// The aero block plugin (Qt plugin, loaded like every other block library).
#pragma once

#include <QObject>

#include "superblock/sdk/plugin.hpp"

namespace superblock::aero {

class AeroPlugin : public QObject, public BlockPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SUPERBLOCK_PLUGIN_IID FILE "aero_plugin.json")
  Q_INTERFACES(superblock::BlockPlugin)

 public:
  void registerBlocks(Registry& registry) override;
};

}  // namespace superblock::aero
