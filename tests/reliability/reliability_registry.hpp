// The registry of the reliability tests: the build's std, aero and adaptive plugins, loaded once.
#pragma once

#include <filesystem>

#include "build_registry.hpp"

namespace reliability_test {

inline const superblock::Registry& registry() { return testsupport::buildRegistry(); }

inline std::filesystem::path sourceDir() { return SUPERBLOCK_SOURCE_DIR; }

}  // namespace reliability_test
