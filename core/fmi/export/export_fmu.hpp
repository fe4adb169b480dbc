// superblock export-fmu: a diagram as a co-simulation FMU (FMI 3 or FMI 2) that runs in a process
// with no Superblock installed and no library path set.
//
// The archive:
//   modelDescription.xml
//   resources/superblock/fmu.json        what the runtime needs: variables, value references, --set
//   resources/diagram/...                the diagram, its sub-diagrams and data files (relative layout kept)
//   binaries/<platform>/<id>.so          the thin loader (core/fmi/export/loader.c): links only libc
//   binaries/<platform>/<id>/manifest.txt  the bundled libraries, dependencies first, the runtime last
//   binaries/<platform>/<id>/lib*.so.*   the runtime, the engine and every library they and the
//                                        plugins need beyond glibc, libstdc++ and libgcc
//   binaries/<platform>/<id>/plugins/    the plugins whose block types the diagram uses
// <platform> is x86_64-linux (FMI 3) or linux64 (FMI 2).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace superblock {

class Registry;

namespace fmu {

struct ExportOptions {
  int fmi = 3;                               // 3 or 2
  std::map<std::string, std::string> set;    // --set VAR=VALUE: the diagram as loaded, and the parameters' start
};

struct ExportReport {
  std::filesystem::path fmu;
  std::uintmax_t bytes = 0;                  // size of the .fmu
  std::string model_identifier;
  std::vector<std::string> inputs, outputs, parameters;  // FMI variable names
  std::vector<std::string> left_out;         // diagram variables not exposed, with why
  std::vector<std::string> libraries;        // bundled, in load order (file names)
  std::vector<std::string> plugins;          // bundled plugin files
};

// Limits (docs/reliability.md): the diagram's files copied into resources/.
inline constexpr std::size_t kMaxResourceFiles = 1000;
inline constexpr std::uintmax_t kMaxResourceBytes = std::uintmax_t{1} << 30;

// The model identifier of an FMU named `out`: its stem with every character that is not
// [A-Za-z0-9_] replaced by '_', and '_' in front of a leading digit.
std::string modelIdentifier(const std::filesystem::path& out);

// Loads and compiles `diagram` (with options.set), then writes `out` (a temporary file renamed
// into place). `registry` holds the plugins (as loaded by the CLI). Throws Error: the diagram's,
// Error(Usage) for --fmi or a diagram that cannot be exported (no Inport/Outport-free variable
// rules), Error(Io) for files, Error(Fmu) when a bundled library cannot be found.
ExportReport exportFmu(const std::filesystem::path& diagram, const std::filesystem::path& out,
                       const Registry& registry, const ExportOptions& options);

// The shared libraries `roots` need, transitively, beyond glibc, libstdc++ and libgcc, in load
// order (each after every library it needs): {DT_NEEDED name, resolved file}. Each root is
// dlopened in this process (RTLD_LAZY | RTLD_LOCAL) so that the dynamic linker resolves them as a
// process loading them would. Throws Error(Fmu) naming a library that cannot be read or found.
std::vector<std::pair<std::string, std::filesystem::path>> bundledLibraries(
    const std::vector<std::filesystem::path>& roots);

}  // namespace fmu
}  // namespace superblock
