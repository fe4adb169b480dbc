// Registration functions of the standard block library, one per block type (one file each).
#pragma once

#include "superblock/sdk/codegen.hpp"
#include "superblock/host/registry.hpp"
#include "superblock/sdk/step_hints.hpp"

namespace superblock::stdblocks {

// The standard blocks whose update() does nothing say so, and the engine leaves them out of the
// update pass: class Gain final : public Block, public NoUpdate.
struct NoUpdate : StepHints {
  bool needsUpdate() const override { return false; }
};
// ... and those whose output() is moreover a function of the inputs and the time alone, so the
// engine may compute it only when something reads it: class Sum final : public Block, public Memoryless.
struct Memoryless : NoUpdate {
  bool outputOnDemand() const override { return true; }
};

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
