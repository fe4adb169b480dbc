// The plan cache: compiled plans by the SHA-256 of their source, compiler and flags, in a private
// folder of this user (cache/private_dir.hpp); plans unused for 30 days are forgotten. Internal
// to the core.
#pragma once

#include <string>

#include "accelerate/accelerate.hpp"

namespace superblock {

// Compiles `source` into the cache unless it is there (once per source and compiler), loads the
// library into `plan` and resolves its functions, checking its ABI; a library in the cache that
// is not a private file of this user is compiled again and replaced, never loaded. Sets
// plan.cache_warning when the user's cache folder cannot be used. Throws Error(Accelerator).
void loadPlan(AcceleratedPlan& plan, const std::string& source);

}  // namespace superblock
