// Shared by the libFuzzer targets: the plugins of the fuzz build, and a private scratch folder whose
// entries link to diagrams/thesis, so that inputs written there resolve the thesis' relative
// includes and data files (the seed corpus is the thesis and example diagrams).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "superblock/plugin_loader.hpp"
#include "superblock/registry.hpp"

namespace fuzz_support {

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

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("superblock-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    const fs::path thesis = fs::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis";
    for (const auto& e : fs::directory_iterator(thesis)) {
      std::error_code ec;
      fs::create_symlink(e.path(), d / e.path().filename(), ec);
    }
    return d;
  }();
  return dir;
}

inline std::filesystem::path write(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const auto path = scratch() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace fuzz_support
