// glibc only: interpose malloc/calloc/realloc (operator new and Eigen's aligned_malloc go through
// malloc) and forward to the real allocator.
#include "alloc_counter.hpp"

#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
thread_local int g_depth = 0;
thread_local std::size_t g_count = 0;
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  if (g_depth > 0) ++g_count;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  if (g_depth > 0) ++g_count;
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  if (g_depth > 0) ++g_count;
  return __libc_realloc(p, n);
}
}

namespace testsupport {
std::size_t allocationCount() { return g_count; }
CountAllocations::CountAllocations() : start_(g_count) { ++g_depth; }
CountAllocations::~CountAllocations() { --g_depth; }
}  // namespace testsupport
