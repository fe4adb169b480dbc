#include <cstdlib>
#include <utility>

#include "sweep_mpi.hpp"

namespace superblock::cli::mpi {

bool launched() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(var)) return true;
  return false;
}

std::optional<Placement> placementFromEnvironment() {
  auto number = [](const char* var) -> std::optional<int> {
    const char* text = std::getenv(var);
    if (!text || !*text) return std::nullopt;
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (*end != '\0' || v < 0 || v > 1 << 24) return std::nullopt;
    return static_cast<int>(v);
  };
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                   std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const auto r = number(rank), n = number(size);
    if (r && n && *r < *n) return Placement{*r, *n};
  }
  return std::nullopt;
}

}  // namespace superblock::cli::mpi
