#include "authoring_fixture.hpp"

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "superblock/host/plugin_loader.hpp"

namespace authoring_test {

const superblock::Registry& registry() {
  static const std::unique_ptr<superblock::Registry> r = [] {
    auto reg = std::make_unique<superblock::Registry>();
    superblock::loadPlugins(*reg, {SUPERBLOCK_PLUGIN_DIR});
    return reg;
  }();
  return *r;
}

std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / relative;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::filesystem::path> shippedDiagrams() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(source("diagrams"))) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    const auto doc = nlohmann::json::parse(readFile(e.path()), nullptr, false);
    if (doc.is_object() && doc.value("format", "") == "superblock/1") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace authoring_test
