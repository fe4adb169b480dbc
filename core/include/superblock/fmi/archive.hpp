// An FMU archive (.fmu, a zip): unpacked once per content into a private cache folder, with its
// model description parsed. Call order: openFmu, then binary()/resources() of the result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "superblock/fmi/model_description.hpp"

namespace superblock::fmi {

struct ArchiveLimits {                 // docs/reliability.md states them
  std::uint64_t max_entries = 10000;
  std::uint64_t max_total_bytes = std::uint64_t{1} << 31;   // uncompressed, all entries
  std::uint64_t max_model_description_bytes = std::uint64_t{64} << 20;
};

struct UnpackedFmu {
  std::filesystem::path fmu;           // the .fmu as given
  std::filesystem::path dir;           // the unpacked folder (private, in the cache)
  std::string sha256;                  // of the .fmu's bytes: the cache key
  ModelDescription description;
  std::string cache_warning;           // why the user's cache was not used, or "" (say it on stderr)
  // binaries/<platform>/<model_identifier>.so for this platform (FMI 2: linux64, FMI 3:
  // x86_64-linux); Error(Fmu) naming the file and the folder looked in when absent.
  std::filesystem::path binary(const Interface& which) const;
  std::filesystem::path resources() const;   // dir / "resources"
};

// Unpacks `fmu` once per content (SHA-256) into <cache>/fmu/<sha256>/ (cache: $SUPERBLOCK_CACHE_DIR,
// else $XDG_CACHE_HOME/superblock, else ~/.cache/superblock; when that is not private: a process
// folder, cache::makeProcessDir), checking first: every entry name relative, no `..` component,
// no symlink entries, entry count and total size within limits, then unpacking into a temporary
// sibling folder renamed into place (concurrent processes may race: the loser uses the winner's);
// an existing cached folder is checked private (cache::whyNotPrivateDir) before use.
// Parses modelDescription.xml. Error(Fmu) naming the .fmu and what is wrong, otherwise.
UnpackedFmu openFmu(const std::filesystem::path& fmu, const ArchiveLimits& limits = {});

// Writes a zip of `files` (name in archive -> source file) to `out`: a new temporary file in the
// target folder (O_EXCL|O_NOFOLLOW) renamed into place. Error(Io) naming `out` otherwise.
void writeZip(const std::filesystem::path& out, const std::vector<std::pair<std::string, std::filesystem::path>>& files);

}  // namespace superblock::fmi
