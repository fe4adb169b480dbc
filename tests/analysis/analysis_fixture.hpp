// Shared helpers of the analysis tests: one registry with the build's plugins, loading diagrams
// (files or JSON written in the test) and linearizing them.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "superblock/host/analysis/linearize.hpp"
#include "superblock/host/analysis/properties.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"
#include "superblock/host/registry.hpp"

namespace analysis_test {

const superblock::Registry& registry();

// A thesis diagram path: SUPERBLOCK_SOURCE_DIR/diagrams/thesis/<name>.
std::string thesisFile(const std::string& name);

struct Loaded {
  superblock::DiagramNode diagram;
  std::unique_ptr<superblock::Model> model;
};
Loaded loadFile(const std::string& file, const std::map<std::string, std::string>& set = {});
Loaded loadJson(const nlohmann::json& doc);

superblock::analysis::LinearModel linearize(Loaded& l, const superblock::analysis::LinearizeOptions& o = {});

// The A/C airframe (ac.json, block "airframe", input u, output y) at condition 0 (Mach 0.9) or 1
// (Mach 0.3), analyzed at T.
superblock::analysis::PlantProperties airframe(int condition, double T = 0.01,
                                               superblock::analysis::LinearModel* model = nullptr);

}  // namespace analysis_test
