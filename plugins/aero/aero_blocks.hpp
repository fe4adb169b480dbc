// Registration functions of the aero plugin, one per block type (one file each).
#pragma once

#include "superblock/codegen.hpp"
#include "superblock/registry.hpp"

namespace superblock::aero {

void registerGainScheduler(Registry& registry);
void registerTimeVaryingStateSpace(Registry& registry);
void registerRateCanceller(Registry& registry);
void registerActuatorMonitor(Registry& registry);

}  // namespace superblock::aero
