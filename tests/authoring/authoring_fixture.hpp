// Shared by the authoring tests: the registry of the build's plugins and the shipped diagrams.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "superblock/host/registry.hpp"

namespace authoring_test {

// Every plugin of the build (std, aero, adaptive), loaded once.
const superblock::Registry& registry();

// Every file under diagrams/ whose "format" is "superblock/1", sorted.
std::vector<std::filesystem::path> shippedDiagrams();

std::string readFile(const std::filesystem::path& file);

// The source tree path of `relative`.
std::filesystem::path source(const std::string& relative);

}  // namespace authoring_test
