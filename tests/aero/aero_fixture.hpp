// In-process runs of small diagrams for the aero tests: the build's plugins (std, aero) loaded
// once, a diagram from JSON placed as if it were a file in diagrams/thesis/ (so its relative
// paths resolve there), and the logged columns by name.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <utility>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/registry.hpp"

namespace aero_test {

const superblock::Registry& registry();

std::filesystem::path thesisDir();  // <source>/diagrams/thesis

struct Run {
  superblock::RunResult result;
  std::vector<double> column(const std::string& name) const;  // throws if absent
  double at(const std::string& name, std::size_t row) const;
  std::size_t rows() const { return result.rows(); }
};

// A "connections" array; a braced list of pairs would become a JSON object.
nlohmann::json links(std::initializer_list<std::pair<const char*, const char*>> pairs);

// `as_file` names the diagram for messages and relative paths (default: thesis dir).
Run run(const nlohmann::json& doc, const std::string& as_file = "aero_test.json",
        const superblock::LoadOptions& options = {});

}  // namespace aero_test
