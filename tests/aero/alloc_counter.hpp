// Counts heap allocations of this thread while a CountAllocations object is alive (glibc: malloc,
// calloc and realloc are interposed; operator new and Eigen allocate through them).
#pragma once

#include <cstddef>

namespace aero_test {

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace aero_test
