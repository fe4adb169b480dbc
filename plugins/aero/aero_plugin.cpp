#include "aero_plugin.hpp"

#include "aero_blocks.hpp"

namespace superblock::aero {

void AeroPlugin::registerBlocks(Registry& registry) {
  registerGainScheduler(registry);
  registerTimeVaryingStateSpace(registry);
  registerRateCanceller(registry);
  registerActuatorMonitor(registry);
}

}  // namespace superblock::aero
