// The registry of the reliability tests: the build's std, aero and adaptive plugins, loaded once.
#pragma once

#include <filesystem>

#include "superblock/plugin_loader.hpp"
#include "superblock/registry.hpp"

namespace reliability_test {

inline const superblock::Registry& registry() {
  static superblock::Registry* r = [] {
    auto* reg = new superblock::Registry();
    const std::filesystem::path dir = SUPERBLOCK_PLUGIN_DIR;
    for (const char* lib : {"libsuperblock_std.so", "libsuperblock_aero.so", "libsuperblock_adaptive.so"})
      superblock::loadPlugin(*reg, dir / lib);
    return reg;
  }();
  return *r;
}

inline std::filesystem::path sourceDir() { return SUPERBLOCK_SOURCE_DIR; }

}  // namespace reliability_test
