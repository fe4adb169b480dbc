// libFuzzer target: the Table block's CSV reader (the thesis' command_file). The bytes are the CSV
// file of a Table block. The block's parameters are those the loader gives the Table of a fixed
// diagram (loaded once, with interpolation linear and hold); each input is written as that
// block's file, the block is created from the registry's factory (it reads its file there) and,
// when the table is accepted, driven through the engine's call order (inferWidths, initialize,
// output) at times around every row, forwards and backwards, so that the interpolation and its
// cursor run over what was read. superblock::Error is the expected outcome of a malformed table;
// anything else (another exception, a crash, a sanitizer report, a hang) is a finding.
//
// The block is not loaded, compiled and simulated as a whole diagram per input: that cost 2 ms an
// execution in the loader and the compiler, which fuzz_diagram covers, for the 20 us of the reader.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "superblock/sdk/block.hpp"
#include "superblock/host/block_type.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/host/registry.hpp"

namespace {

// The evaluated parameters of block "t" of a one-Table diagram, as the loader makes them.
superblock::Params tableParams(const char* interpolation) {
  const auto dir = fuzz_support::scratch();
  std::ofstream(dir / "table.csv") << "t,y\n0,0\n1,1\n";
  const auto file = dir / (std::string("table_") + interpolation + ".json");
  std::ofstream(file) << R"({"format": "superblock/1", "simulation": {"t_final": 0.01, "step": 0.01},
      "blocks": [{"id": "t", "type": "Table", "params": {"file": "table.csv", "interpolation": ")"
                      << interpolation << R"("}}], "log": ["t.y"]})";
  superblock::DiagramNode d = superblock::loadDiagram(file, fuzz_support::registry());
  return d.blocks.at(0).params;
}

// The candidate times: the leading number of every line (the row times of a well-formed table).
std::vector<double> rowTimes(const std::uint8_t* data, std::size_t size) {
  std::vector<double> times;
  std::string line;
  auto take = [&] {
    const char* s = line.c_str();
    while (*s == ' ' || *s == '\t') ++s;
    char* end = nullptr;
    const double t = std::strtod(s, &end);
    if (end != s && std::isfinite(t)) times.push_back(t);
    line.clear();
  };
  for (std::size_t i = 0; i < size && times.size() < 256; ++i) {
    if (data[i] == '\n') take();
    else if (data[i] != '\0') line.push_back(static_cast<char>(data[i]));
  }
  take();
  return times;
}

// The engine's call order for a source block with no inputs, then outputs at times around every
// row time (before, at, between, after), forwards and then backwards.
void drive(superblock::Block& block, const std::vector<double>& rows) {
  std::vector<int> in, out(block.outputs().size(), -1);
  superblock::Widths w(in, out);
  block.inferWidths(w);
  if (out.size() != 1 || out[0] < 1) {
    std::fprintf(stderr, "Table accepted a table but declared output width %d\n", out.empty() ? -1 : out[0]);
    std::abort();
  }
  std::vector<double> y(static_cast<std::size_t>(out[0]));
  block.bindOutput(0, y.data(), out[0]);
  superblock::InitContext init;
  init.path = "t";
  init.base_step = 0.01;
  init.t_final = 0.01;
  block.initialize(init);
  std::vector<double> ts = {-1.0, 0.0, 0.005, 0.01};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ts.push_back(rows[k]);
    ts.push_back(std::nextafter(rows[k], -HUGE_VAL));
    if (k + 1 < rows.size()) ts.push_back(0.5 * rows[k] + 0.5 * rows[k + 1]);
  }
  if (!rows.empty()) ts.push_back(rows.back() + 1.0);
  superblock::StepContext ctx;
  for (double t : ts) {
    ctx.t = t;
    block.output(ctx);
    ++ctx.tick;
  }
  std::reverse(ts.begin(), ts.end());
  for (double t : ts) {
    ctx.t = t;
    block.output(ctx);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const superblock::BlockTypeInfo& type = *fuzz_support::registry().find("Table");
  static const superblock::Params linear = tableParams("linear");
  static const superblock::Params hold = tableParams("hold");
  fuzz_support::write("table.csv", data, size);
  std::unique_ptr<superblock::Block> block;
  try {
    block = type.create(linear);
  } catch (const superblock::Error&) {
    return 0;  // rejected, with a message: the expected outcome of a malformed table
  }
  const std::vector<double> rows = rowTimes(data, size);
  drive(*block, rows);
  drive(*type.create(hold), rows);  // the same file, accepted again
  return 0;
}
