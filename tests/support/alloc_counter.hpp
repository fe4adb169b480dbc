// Counts heap allocations made by this thread while a CountAllocations object is alive, so tests
// can assert that a step loop allocates nothing. Shared by the test areas: list ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp in SOURCES.
#pragma once

#include <cstddef>

namespace testsupport {

std::size_t allocationCount();  // allocations seen while counting was on

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace testsupport
