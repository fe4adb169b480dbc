#include "bench_support.hpp"

#include <fstream>

#include "superblock/testing.hpp"

namespace superblock_bench {

const superblock::Registry& registry() { return superblock::testing::registry(); }

std::filesystem::path sourceDir() { return SUPERBLOCK_SOURCE_DIR; }
std::filesystem::path thesisDir() { return sourceDir() / "diagrams" / "thesis"; }
std::filesystem::path flagshipPath() {
  return thesisDir() / "scenarios" / "adaptive_parameter_change.json";
}

std::unique_ptr<superblock::Model> loadAndCompile(const std::filesystem::path& file) {
  const superblock::DiagramNode d = superblock::loadDiagram(file, registry(), {});
  return superblock::compile(d, registry());
}

nlohmann::json chainDiagram(int blocks, double t_final) {
  using nlohmann::json;
  json doc = {{"format", "superblock/1"},
              {"name", "chain_" + std::to_string(blocks)},
              {"simulation", {{"t_final", t_final}, {"step", 0.001}, {"solver", "rk4"}}}};
  json bl = json::array(), conn = json::array();
  bl.push_back({{"id", "b0"}, {"type", "Sine"}, {"params", {{"amplitude", 1.0}, {"frequency", 1.0}}}});
  for (int i = 1; i < blocks; ++i) {
    const std::string id = "b" + std::to_string(i);
    switch (i % 4) {
      case 1: bl.push_back({{"id", id}, {"type", "TransferFunction"}, {"params", {{"num", {1.0}}, {"den", {1.0, 1.0}}}}}); break;
      case 2: bl.push_back({{"id", id}, {"type", "Gain"}, {"params", {{"K", 1.0}}}}); break;
      case 3: bl.push_back({{"id", id}, {"type", "UnitDelay"}, {"sample_time", 0.01}, {"params", {{"x0", 0.0}}}}); break;
      default: bl.push_back({{"id", id}, {"type", "Saturation"}, {"params", {{"lower", -10.0}, {"upper", 10.0}}}}); break;
    }
    conn.push_back({"b" + std::to_string(i - 1) + ".y", id + ".u"});
  }
  doc["blocks"] = bl;
  doc["connections"] = conn;
  doc["log"] = json::array({{{"signal", "b" + std::to_string(blocks - 1) + ".y"}, {"name", "last"}}});
  return doc;
}

std::filesystem::path writeChain(int blocks, double t_final) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("superblock_chain_" + std::to_string(blocks) + ".json");
  std::ofstream(p) << chainDiagram(blocks, t_final).dump(1);
  return p;
}

}  // namespace superblock_bench
