// Real-time factor of the flagship 10 s scenario on one core, simulation alone (counter rtf =
// simulated seconds per wall second). The end-to-end CLI figure is measured by scripts/bench.sh
// with hyperfine.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"

namespace {

void BM_Flagship_RealTimeFactor_Simulate(benchmark::State& state) {
  auto model = superblock_bench::loadAndCompile(superblock_bench::flagshipPath());
  const double t_final = model->simulation().t_final;
  for (auto _ : state) {
    superblock::RunResult r = superblock::simulate(*model);
    if (!r.complete) state.SkipWithError("flagship run incomplete");
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["rtf"] = benchmark::Counter(t_final, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Flagship_RealTimeFactor_Simulate)->Unit(benchmark::kMillisecond);

void BM_Flagship_LoadCompile(benchmark::State& state) {
  for (auto _ : state) {
    auto model = superblock_bench::loadAndCompile(superblock_bench::flagshipPath());
    benchmark::DoNotOptimize(model.get());
  }
}
BENCHMARK(BM_Flagship_LoadCompile)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
