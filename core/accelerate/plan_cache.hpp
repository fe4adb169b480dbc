// The plan cache: compiled plans by the SHA-256 of their source, compiler and flags, in the
// user's cache folder; plans unused for 30 days are forgotten. Internal to the core.
#pragma once

#include <string>

#include "accelerate/accelerate.hpp"

namespace superblock {

// Compiles `source` into the cache unless it is there (once per source and compiler), loads the
// library into `plan` and resolves its functions, checking its ABI. Throws Error(Accelerator).
void loadPlan(AcceleratedPlan& plan, const std::string& source);

}  // namespace superblock
