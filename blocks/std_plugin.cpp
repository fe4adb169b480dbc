#include "std_plugin.hpp"

#include "std_blocks.hpp"

namespace superblock::stdblocks {

void StdPlugin::registerBlocks(Registry& registry) {
  registerConstant(registry);
  registerStep(registry);
  registerSine(registry);
  registerTable(registry);
  registerWhiteNoise(registry);
  registerGain(registry);
  registerSum(registry);
  registerProduct(registry);
  registerMux(registry);
  registerDemux(registry);
  registerIntegrator(registry);
  registerStateSpace(registry);
  registerTransferFunction(registry);
  registerDiscreteStateSpace(registry);
  registerUnitDelay(registry);
  registerZeroOrderHold(registry);
  registerSaturation(registry);
  registerRateLimiter(registry);
  registerSwitch(registry);
  registerTerminator(registry);
}

}  // namespace superblock::stdblocks
