#include "aero_fixture.hpp"

#include <algorithm>
#include <stdexcept>

#include "superblock/host/model.hpp"
#include "superblock/host/plugin_loader.hpp"

namespace aero_test {

const superblock::Registry& registry() {
  static superblock::Registry* r = [] {
    // Only the two plugins these tests are about, so a sibling plugin mid-build cannot break them.
    auto* reg = new superblock::Registry();
    const std::filesystem::path dir = SUPERBLOCK_PLUGIN_DIR;
    superblock::loadPlugin(*reg, dir / "libsuperblock_std.so");
    superblock::loadPlugin(*reg, dir / "libsuperblock_aero.so");
    return reg;
  }();
  return *r;
}

std::filesystem::path thesisDir() {
  return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis";
}

std::vector<double> Run::column(const std::string& name) const {
  const auto& cols = result.columns;
  const auto it = std::find(cols.begin(), cols.end(), name);
  if (it == cols.end()) throw std::runtime_error("no column '" + name + "' in the run");
  const std::size_t c = static_cast<std::size_t>(it - cols.begin()), w = cols.size();
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < rows(); ++r) out[r] = result.samples[r * w + c];
  return out;
}

double Run::at(const std::string& name, std::size_t row) const { return column(name).at(row); }

nlohmann::json links(std::initializer_list<std::pair<const char*, const char*>> pairs) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& [from, to] : pairs) a.push_back(nlohmann::json::array({from, to}));
  return a;
}

Run run(const nlohmann::json& doc, const std::string& as_file,
        const superblock::LoadOptions& options) {
  const superblock::DiagramNode d =
      superblock::loadDiagram(doc, thesisDir() / as_file, registry(), options);
  std::unique_ptr<superblock::Model> m = superblock::compile(d, registry());
  Run r;
  r.result = superblock::simulate(*m);
  if (!r.result.complete)
    throw std::runtime_error(std::string("run incomplete: ") +
                             (r.result.error ? r.result.error->what() : "?"));
  return r;
}

}  // namespace aero_test
