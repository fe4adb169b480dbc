// The registry of the build's own plugins (std, aero, adaptive from SUPERBLOCK_PLUGIN_DIR), loaded
// once per process. Shared by the tests and the benchmarks.
#pragma once

#include <filesystem>

#include "superblock/host/plugin_loader.hpp"
#include "superblock/host/registry.hpp"

namespace testsupport {

inline const superblock::Registry& buildRegistry() {
  static superblock::Registry* r = [] {
    auto* reg = new superblock::Registry();
    const std::filesystem::path dir = SUPERBLOCK_PLUGIN_DIR;
    for (const char* lib : {"libsuperblock_std.so", "libsuperblock_aero.so", "libsuperblock_adaptive.so"})
      superblock::loadPlugin(*reg, dir / lib);
    return reg;
  }();
  return *r;
}

}  // namespace testsupport
