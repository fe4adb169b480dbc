// Counts heap allocations made by this thread while a CountAllocations object is alive, so tests
// can assert that a step loop allocates nothing. Link alloc_counter.cpp into the test.
#pragma once

#include <cstddef>

namespace adaptive_test {

std::size_t allocationCount();  // allocations seen while counting was on

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace adaptive_test
