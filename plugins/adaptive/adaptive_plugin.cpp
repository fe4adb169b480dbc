#include "adaptive_plugin.hpp"

#include "superblock/sdk/error.hpp"

namespace adaptive_blocks {

void AdaptivePlugin::registerBlocks(superblock::Registry& registry) {
  registerPorterPI(registry);
  registerHagglund(registry);
  registerPerformanceIndex(registry);
}

}  // namespace adaptive_blocks

