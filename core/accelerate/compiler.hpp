// The compiler driver of accelerated plans: which C++ compiler, its flags, running it and its
// errors. Internal to the core.
#pragma once

#include <filesystem>
#include <string>

namespace superblock {

// $SUPERBLOCK_CXX, else the compiler the engine was built with.
std::string planCompiler();
// The flags of the generated code, space-separated (a plan's cache key includes them).
std::string planFlags();
// Compiles `source` into the shared library `library` with `cxx`. Throws Error(Accelerator) when
// the compiler cannot be run, or when it fails: then with the size of the source (which the caller
// removes) and the start of the compiler's output.
void compilePlan(const std::string& cxx, const std::filesystem::path& source, const std::filesystem::path& library);

}  // namespace superblock
