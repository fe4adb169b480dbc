// The cost of an FMU block (issue 18: at most 1.5x): the thesis closed loop with the A/C as an
// FMU exported by superblock export-fmu (tests/fmi/export/ac_export.json) and imported back
// through the FMU block (co-simulation at the 1 ms base step), against the native closed loop.
// The FMU is exported once, into a private temporary folder, before the timings.
#include <benchmark/benchmark.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "bench_support.hpp"
#include "cache/private_dir.hpp"
#include "export_fmu.hpp"

namespace fs = std::filesystem;

namespace {

// The closed loop of diagrams/thesis with its A/C replaced by the exported FMU: a copy of the
// thesis folder (its relative paths) with closed_loop_fmu.json written into it.
fs::path reimportedLoop() {
  static fs::path made;
  if (!made.empty()) return made;
  std::string why;
  const fs::path dir = superblock::cache::makeProcessDir("superblock-bench-fmu-", why);
  if (dir.empty()) throw std::runtime_error(why);
  fs::copy(superblock_bench::thesisDir(), dir / "thesis", fs::copy_options::recursive);
  const fs::path fmu = dir / "ac.fmu";
  superblock::fmu::exportFmu(superblock_bench::sourceDir() / "tests/fmi/export/ac_export.json", fmu,
                             superblock_bench::registry(), {});
  std::ifstream in(superblock_bench::thesisDir() / "closed_loop.json");
  nlohmann::json d = nlohmann::json::parse(in);
  for (auto& b : d["blocks"])
    if (b["id"] == "ac")
      b = {{"id", "ac"}, {"type", "FMU"},
           {"params", {{"path", fmu.string()}, {"interface", "cs"},
                       {"parameters", {{"change_time", "change_time"}, {"ramp_time", "ramp_time"}}}}}};
  nlohmann::json logs = nlohmann::json::array();
  for (const auto& l : d["log"])
    if (l["signal"] != "ac.surface_rates") logs.push_back(l);
  d["log"] = logs;
  made = dir / "thesis" / "closed_loop_fmu.json";
  std::ofstream(made) << d.dump(1);
  return made;
}

void run(benchmark::State& state, const fs::path& diagram) {
  auto model = superblock_bench::loadAndCompile(diagram);
  for (auto _ : state) {
    superblock::RunResult r = superblock::simulate(*model);
    if (!r.complete) state.SkipWithError("closed loop incomplete");
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["rtf"] = benchmark::Counter(model->simulation().t_final, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ClosedLoop_NativeAc(benchmark::State& state) { run(state, superblock_bench::thesisDir() / "closed_loop.json"); }
BENCHMARK(BM_ClosedLoop_NativeAc)->Unit(benchmark::kMillisecond);

void BM_ClosedLoop_ReimportedAcFmu(benchmark::State& state) { run(state, reimportedLoop()); }
BENCHMARK(BM_ClosedLoop_ReimportedAcFmu)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
