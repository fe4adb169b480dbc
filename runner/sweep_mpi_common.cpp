#include <cstdlib>

#include "sweep_mpi.hpp"

namespace superblock::cli::mpi {

bool launched() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(var)) return true;
  return false;
}

}  // namespace superblock::cli::mpi
