// libFuzzer target: the Table block's CSV reader (the thesis' command_file). The bytes are the CSV
// file of a Table block in a fixed diagram, which is loaded and compiled (the block reads its file
// when it is created). superblock::Error is the expected outcome of a malformed table; anything
// else is a finding.
#include <cstddef>
#include <cstdint>
#include <fstream>

#include "fuzz_support.hpp"
#include "superblock/diagram.hpp"
#include "superblock/engine.hpp"
#include "superblock/error.hpp"
#include "superblock/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto diagram = [] {
    const auto path = fuzz_support::scratch() / "table.json";
    std::ofstream(path) << R"({"format": "superblock/1", "simulation": {"t_final": 0.01, "step": 0.01},
      "blocks": [{"id": "t", "type": "Table", "params": {"file": "table.csv", "interpolation": "linear"}}],
      "log": ["t.y"]})";
    return path;
  }();
  fuzz_support::write("table.csv", data, size);
  try {
    const superblock::DiagramNode d = superblock::loadDiagram(diagram, fuzz_support::registry());
    const auto model = superblock::compile(d, fuzz_support::registry());
    superblock::simulate(*model);  // two steps: interpolation over what was read
  } catch (const superblock::Error&) {
  }
  return 0;
}
