// What the authoring tests check against: the source tree's files, the diagrams it ships, and the
// build's plugins (the test kit's default registry).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/testing.hpp"

namespace authoring_test {

using superblock::testing::readText;
using superblock::testing::registry;

// The source tree path of `relative`.
inline std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / relative;
}

// Every file under diagrams/ whose "format" is "superblock/1", sorted.
inline std::vector<std::filesystem::path> shippedDiagrams() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(source("diagrams"))) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    const auto doc = nlohmann::json::parse(readText(e.path()), nullptr, false);
    if (doc.is_object() && doc.value("format", "") == "superblock/1") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace authoring_test
