#include "superblock/fmi/archive.hpp"

#include "superblock/sdk/error.hpp"

namespace superblock::fmi {

UnpackedFmu openFmu(const std::filesystem::path& fmu, const ArchiveLimits&) {
  throw Error(ErrorCode::Fmu, {}, fmu.string() + ": not implemented yet");
}

void writeZip(const std::filesystem::path& out, const std::vector<std::pair<std::string, std::filesystem::path>>&) {
  throw Error(ErrorCode::Io, {}, out.string() + ": not implemented yet");
}

}  // namespace superblock::fmi
