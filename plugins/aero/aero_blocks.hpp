// Registration functions of the aero plugin, one per block type (one file each).
#pragma once

#include "superblock/sdk/codegen.hpp"
#include "superblock/host/registry.hpp"

namespace superblock::aero {

void registerGainScheduler(Registry& registry);
void registerTimeVaryingStateSpace(Registry& registry);
void registerRateCanceller(Registry& registry);
void registerActuatorMonitor(Registry& registry);

}  // namespace superblock::aero
