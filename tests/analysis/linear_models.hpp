// The linear models the analysis tests are about: a diagram loaded with the test kit (the build's
// plugins) and linearized, and the A/C airframe of the thesis at either flight condition.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "superblock/host/analysis/linearize.hpp"
#include "superblock/host/analysis/properties.hpp"
#include "superblock/testing.hpp"

namespace analysis_test {

namespace sbt = superblock::testing;

// A thesis diagram path: SUPERBLOCK_SOURCE_DIR/diagrams/thesis/<name>.
inline std::string thesisFile(const std::string& name) {
  return (std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams/thesis" / name).string();
}

inline superblock::analysis::LinearModel linearize(sbt::Diagram& d, const superblock::analysis::LinearizeOptions& o = {}) {
  return superblock::analysis::linearize(d.node(), d.model(), o);
}

// The A/C airframe (ac.json, block "airframe", input u, output y) at condition 0 (Mach 0.9) or 1
// (Mach 0.3), analyzed at T.
inline superblock::analysis::PlantProperties airframe(int condition, double T = 0.01,
                                                      superblock::analysis::LinearModel* model = nullptr) {
  // change_time = 0 switches ac.json to Mach 0.3 from the first step on.
  std::map<std::string, std::string> set;
  if (condition == 1) set["change_time"] = "0";
  sbt::Diagram d = sbt::Diagram::fromFile(thesisFile("ac.json"), {.load = {.set = set}});
  superblock::analysis::LinearizeOptions o;
  o.block = "airframe";
  o.inputs = {"u"};
  o.outputs = {"y"};
  const superblock::analysis::LinearModel lm = linearize(d, o);
  if (model) *model = lm;
  return superblock::analysis::analyzePlant(lm.A, lm.B, lm.C, lm.D, T);
}

}  // namespace analysis_test
