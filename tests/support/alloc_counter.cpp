// Counts allocations made by this thread while counting is on.
// glibc: interpose malloc/calloc/realloc (operator new and Eigen's aligned_malloc go through
// malloc) and forward to the real allocator. Under AddressSanitizer, which owns malloc, the
// sanitizer's allocation hook counts instead (interposing would hand ASan foreign pointers).
#include "alloc_counter.hpp"

#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
#define SUPERBLOCK_ALLOC_COUNTER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SUPERBLOCK_ALLOC_COUNTER_ASAN 1
#endif
#endif

namespace {
thread_local int g_depth = 0;
thread_local std::size_t g_count = 0;
}  // namespace

#ifdef SUPERBLOCK_ALLOC_COUNTER_ASAN
// From <sanitizer/allocator_interface.h> (shipped with clang, not with Debian's gcc).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void onMalloc(const volatile void*, std::size_t) {
  if (g_depth > 0) ++g_count;
}
void onFree(const volatile void*) {}
const int g_installed = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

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
#endif

namespace testsupport {
std::size_t allocationCount() { return g_count; }
CountAllocations::CountAllocations() : start_(g_count) { ++g_depth; }
CountAllocations::~CountAllocations() { --g_depth; }
}  // namespace testsupport
