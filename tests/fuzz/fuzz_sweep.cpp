// libFuzzer target: the sweep file and the --resume path. The input is a sweep file, optionally
// followed by a line "#results.csv" and the results.csv of an earlier run. The sweep file is
// read and checked (loadSweep) and its first, middle and last cases expanded (caseAt: the grid
// and the Monte Carlo draws); the results file is resumed against a fixed layout (the columns of
// tests/sweep/data/grid_mc.json, probed once: the inputs' diagrams are not loaded, fuzz_diagram
// covers the loader).
// superblock::Error is the expected outcome of bad input; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "superblock/host/sweep.hpp"
#include "superblock/sdk/error.hpp"

namespace {

// grid_mc.json and the columns of its results.csv, probed once per process.
const superblock::sweep::SweepSpec& resumedSweep() {
  static const superblock::sweep::SweepSpec spec = superblock::sweep::loadSweep(
      std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "tests" / "sweep" / "data" / "grid_mc.json");
  return spec;
}
const superblock::sweep::Layout& layout() {
  static const superblock::sweep::Layout l = superblock::sweep::Layout::probe(resumedSweep(), fuzz_support::registry());
  return l;
}

constexpr std::string_view kSeparator = "\n#results.csv\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find(kSeparator);
  const std::string_view sweep = input.substr(0, cut);
  const auto file = fuzz_support::write("sweep.json", reinterpret_cast<const std::uint8_t*>(sweep.data()), sweep.size());
  try {
    const superblock::sweep::SweepSpec spec = superblock::sweep::loadSweep(file);
    const std::size_t count = superblock::sweep::caseCount(spec);
    for (std::size_t k : {std::size_t{0}, count / 2, count - 1})
      if (k < count) (void)superblock::sweep::caseAt(spec, k);
  } catch (const superblock::Error&) {
    // bad input, reported
  }
  if (cut == std::string_view::npos) return 0;
  const std::string_view results = input.substr(cut + kSeparator.size());
  const auto csv = fuzz_support::write("results.csv", reinterpret_cast<const std::uint8_t*>(results.data()), results.size());
  try {
    (void)superblock::sweep::resumeResults(csv, layout(), resumedSweep());
  } catch (const superblock::Error&) {
    // a results file that is not this sweep's, reported
  }
  return 0;
}
