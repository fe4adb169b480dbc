#include "alloc_counter.hpp"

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

namespace aero_test {
CountAllocations::CountAllocations() : start_(g_count) { ++g_depth; }
CountAllocations::~CountAllocations() { --g_depth; }
std::size_t CountAllocations::count() const { return g_count - start_; }
}  // namespace aero_test
