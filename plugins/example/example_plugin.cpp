// The plugin object: Qt finds it through Q_PLUGIN_METADATA; Superblock reads example_plugin.json
// (name, version, api, blocks) before it instantiates this class and calls registerBlocks().
#include <QObject>

#include "superblock/sdk/plugin.hpp"

void registerFirstOrderLag(superblock::Registry& registry);

class ExamplePlugin : public QObject, public superblock::BlockPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID SUPERBLOCK_PLUGIN_IID FILE "example_plugin.json")
  Q_INTERFACES(superblock::BlockPlugin)

 public:
  void registerBlocks(superblock::Registry& registry) override { registerFirstOrderLag(registry); }
};

#include "example_plugin.moc"
