// The step loop allocates nothing, end to end on the flagship scenario (adaptive law, Mach 0.9 ->
// 0.3 at 6 s) and on its noisy variant: simulate() makes exactly as many heap allocations for a
// 10 s run (10,000 base steps, the change, the adaptation) as for a 0.05 s one, so every allocation
// is set-up, made before t = 0. Counted by the malloc interposer of tests/support. The same in
// accelerator mode (accelerate(), before the count).
#include <gtest/gtest.h>

#include <string>

#include "alloc_counter.hpp"
#include "superblock/testing.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"

namespace {

using namespace superblock;

std::size_t allocationsOfRun(const std::string& scenario, double t_final, bool accelerated) {
  LoadOptions options;
  options.t_final = t_final;
  const auto file = std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams/thesis/scenarios" / (scenario + ".json");
  const DiagramNode d = loadDiagram(file, superblock::testing::registry(), options);
  const auto model = compile(d, superblock::testing::registry());
  if (accelerated) accelerate(*model);  // before t = 0, like compile()
  std::size_t count = 0;
  {
    testsupport::CountAllocations counting;
    RunResult r = simulate(*model);
    count = counting.count();
    EXPECT_TRUE(r.complete) << (r.error ? r.error->what() : "");
    EXPECT_NEAR(r.t_end, t_final, 1e-9);
  }
  return count;
}

TEST(FlagshipNoAllocation, StepLoopAllocatesNothing) {
  for (bool accelerated : {false, true})
    for (const char* scenario : {"adaptive_parameter_change", "adaptive_parameter_change_noise_0.00181_scaled"}) {
      const std::size_t short_run = allocationsOfRun(scenario, 0.05, accelerated);
      const std::size_t long_run = allocationsOfRun(scenario, 10.0, accelerated);
      EXPECT_EQ(short_run, long_run) << scenario << (accelerated ? ", accelerated" : "");
      EXPECT_GT(short_run, 0u) << "the counter does not see simulate()'s own set-up";
    }
}

}  // namespace
