// libFuzzer target: the diagram loader and checker. Any bytes are loaded as a diagram file and
// compiled; superblock::Error is the expected outcome of bad input, anything else (another
// exception, a crash, a sanitizer report, a hang, a runaway allocation) is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/host/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz_support::write("input.json", data, size);
  try {
    const superblock::DiagramNode d = superblock::loadDiagram(file, fuzz_support::registry());
    const auto model = superblock::compile(d, fuzz_support::registry());
  } catch (const superblock::Error&) {
    // bad input, reported: the expected outcome
  }
  return 0;
}
