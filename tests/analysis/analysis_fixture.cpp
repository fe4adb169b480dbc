#include "analysis_fixture.hpp"

#include "superblock/host/plugin_loader.hpp"

namespace analysis_test {

using namespace superblock;

const Registry& registry() {
  static const std::unique_ptr<Registry> reg = [] {
    auto r = std::make_unique<Registry>();
    loadPlugins(*r, {SUPERBLOCK_PLUGIN_DIR});
    return r;
  }();
  return *reg;
}

std::string thesisFile(const std::string& name) {
  return std::string(SUPERBLOCK_SOURCE_DIR) + "/diagrams/thesis/" + name;
}

Loaded loadFile(const std::string& file, const std::map<std::string, std::string>& set) {
  LoadOptions o;
  o.set = set;
  Loaded l{loadDiagram(file, registry(), o), nullptr};
  l.model = compile(l.diagram, registry());
  return l;
}

Loaded loadJson(const nlohmann::json& doc) {
  Loaded l{loadDiagram(doc, "test.json", registry()), nullptr};
  l.model = compile(l.diagram, registry());
  return l;
}

analysis::LinearModel linearize(Loaded& l, const analysis::LinearizeOptions& o) {
  return analysis::linearize(l.diagram, *l.model, o);
}

analysis::PlantProperties airframe(int condition, double T, analysis::LinearModel* model) {
  // change_time = 0 switches ac.json to Mach 0.3 from the first step on.
  Loaded l = loadFile(thesisFile("ac.json"),
                      condition == 1 ? std::map<std::string, std::string>{{"change_time", "0"}}
                                     : std::map<std::string, std::string>{});
  analysis::LinearizeOptions o;
  o.block = "airframe";
  o.inputs = {"u"};
  o.outputs = {"y"};
  analysis::LinearModel lm = linearize(l, o);
  if (model) *model = lm;
  return analysis::analyzePlant(lm.A, lm.B, lm.C, lm.D, T);
}

}  // namespace analysis_test
