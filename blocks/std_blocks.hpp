// Registration functions of the standard block library, one per block type (one file each).
#pragma once

#include "superblock/registry.hpp"

namespace superblock::stdblocks {

void registerConstant(Registry& registry);
void registerStep(Registry& registry);
void registerSine(Registry& registry);
void registerTable(Registry& registry);
void registerWhiteNoise(Registry& registry);
void registerGain(Registry& registry);
void registerSum(Registry& registry);
void registerProduct(Registry& registry);
void registerMux(Registry& registry);
void registerDemux(Registry& registry);
void registerIntegrator(Registry& registry);
void registerStateSpace(Registry& registry);
void registerTransferFunction(Registry& registry);
void registerDiscreteStateSpace(Registry& registry);
void registerUnitDelay(Registry& registry);
void registerZeroOrderHold(Registry& registry);
void registerSaturation(Registry& registry);
void registerRateLimiter(Registry& registry);
void registerSwitch(Registry& registry);
void registerTerminator(Registry& registry);

}  // namespace superblock::stdblocks
