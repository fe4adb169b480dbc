// Engine overhead: the flagship scenario simulated by the engine (load and compile outside the
// timed loop) against the hand-fused loop calling the same kernels (bench/fused). Their ratio is
// the framework's cost; tests/perf checks both produce the same signals.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "simulate/simulate_internal.hpp"  // core/: the stage-pruning switch
#include "flagship_fused.hpp"

namespace {

// The timed loop of the engine benchmarks: simulate() of a model loaded and compiled before it.
void simulateFlagship(benchmark::State& state, superblock::Model& model) {
  for (auto _ : state) {
    superblock::RunResult r = superblock::simulate(model);
    if (!r.complete) state.SkipWithError("flagship run incomplete");
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["rtf"] = benchmark::Counter(10.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Flagship_Engine(benchmark::State& state) {
  simulateFlagship(state, *superblock_bench::loadAndCompile(superblock_bench::flagshipPath()));
}
BENCHMARK(BM_Flagship_Engine)->Unit(benchmark::kMillisecond);

// The same in accelerator mode: the passes compiled (accelerate(), outside the timed loop).
void BM_Flagship_Engine_Accelerated(benchmark::State& state) {
  auto model = superblock_bench::loadAndCompile(superblock_bench::flagshipPath());
  superblock::accelerate(*model);
  simulateFlagship(state, *model);
}
BENCHMARK(BM_Flagship_Engine_Accelerated)->Unit(benchmark::kMillisecond);

// The same with every Continuous block evaluated at every solver stage (before stage pruning).
void BM_Flagship_Engine_FullStages(benchmark::State& state) {
  auto model = superblock_bench::loadAndCompile(superblock_bench::flagshipPath());
  superblock::setStagePruning(false);
  simulateFlagship(state, *model);
  superblock::setStagePruning(true);
}
BENCHMARK(BM_Flagship_Engine_FullStages)->Unit(benchmark::kMillisecond);

void BM_Flagship_HandFused(benchmark::State& state) {
  superblock_bench::FlagshipFused fused(superblock_bench::thesisDir());
  for (auto _ : state) {
    fused.run();
    benchmark::DoNotOptimize(fused.samples().data());
  }
  state.counters["rtf"] = benchmark::Counter(10.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Flagship_HandFused)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
