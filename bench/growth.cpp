// Growth: cost per step against the size of a generated chain (mixed continuous and discrete) and
// against simulated time; load-and-compile time for the same sizes. BM_Issue7_... is issue 7's
// "10,000 blocks load, check and compile in under a second".
#include <benchmark/benchmark.h>

#include "bench_support.hpp"

namespace {

using superblock_bench::loadAndCompile;
using superblock_bench::writeChain;

void runChain(benchmark::State& state, int blocks, double t_final) {
  auto model = loadAndCompile(writeChain(blocks, t_final));
  const double steps = static_cast<double>(model->finalTick());
  for (auto _ : state) {
    superblock::RunResult r = superblock::simulate(*model);
    if (!r.complete) state.SkipWithError("chain run incomplete");
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["steps"] = steps;
  // seconds per step (shown inverted: steps per second) and per block-step
  state.counters["step_rate"] = benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["block_step_rate"] =
      benchmark::Counter(steps * blocks, benchmark::Counter::kIsIterationInvariantRate);
  state.SetComplexityN(blocks);
}

// Per step against size: 0.2 s simulated (200 steps).
void BM_StepCost_vs_Blocks(benchmark::State& state) {
  runChain(state, static_cast<int>(state.range(0)), 0.2);
}
BENCHMARK(BM_StepCost_vs_Blocks)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// Against simulated time: 100 blocks, 1..100 s.
void BM_StepCost_vs_SimulatedTime(benchmark::State& state) {
  runChain(state, 100, static_cast<double>(state.range(0)));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_StepCost_vs_SimulatedTime)->RangeMultiplier(10)->Range(1, 100)->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

void loadCompile(benchmark::State& state, int blocks) {
  const auto file = writeChain(blocks, 1.0);
  for (auto _ : state) {
    auto model = loadAndCompile(file);
    benchmark::DoNotOptimize(model.get());
  }
  state.SetComplexityN(blocks);
}

void BM_LoadAndCompile_vs_Blocks(benchmark::State& state) { loadCompile(state, static_cast<int>(state.range(0))); }
BENCHMARK(BM_LoadAndCompile_vs_Blocks)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// Issue 7: a 10,000-block diagram loads (parse, check) and compiles in under a second.
void BM_Issue7_LoadCheckCompile_10000Blocks_Under1s(benchmark::State& state) { loadCompile(state, 10000); }
BENCHMARK(BM_Issue7_LoadCheckCompile_10000Blocks_Under1s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
