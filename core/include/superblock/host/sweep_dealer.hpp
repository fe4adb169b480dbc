// Which rank runs which case of a sweep shared by several processes (mpirun ranks), each with its
// own thread pool.
//
// Cases [first, total). The first half is split statically and interleaved: rank r runs
// first + r, first + r + ranks, ... of it without asking anyone, so every rank starts before it
// can talk to the others (while MPI_Init still waits on the launcher). Rank 0 keeps the second
// half as a pool and deals it at run time: one case at a time to its own threads, and to another
// rank, when that rank asks, a chunk of ceil(left / (2 ranks)) cases (guided self-scheduling: the
// chunks shrink as the pool empties). A slower rank -- a busy core, a slower node -- so ends up
// with fewer cases, and the ranks finish within about one case of each other, as a thread pool's
// threads do. Which rank ran a case changes nothing in results.csv (sweep.hpp).
#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

namespace superblock::sweep {

struct CaseRange {
  std::size_t begin = 0, end = 0;  // [begin, end)
  bool empty() const { return begin >= end; }
  std::size_t size() const { return empty() ? 0 : end - begin; }
};

class CaseDealer {
 public:
  // rank in [0, ranks), first <= total; one rank: every case is in its share and the pool is empty.
  CaseDealer(std::size_t first, std::size_t total, int rank, int ranks);

  // The cases this rank runs without asking, in increasing order.
  const std::vector<std::size_t>& share() const { return share_; }
  // Rank 0 holds the pool; the other ranks ask it for their cases.
  bool holdsPool() const { return rank_ == 0; }

  // Rank 0, thread-safe: the next case of the pool for one of its own threads, or the next chunk
  // for another rank (forRank). Empty once the pool is dealt.
  CaseRange next();
  CaseRange forRank();

 private:
  CaseRange takeLocked(std::size_t count);  // mutex_ held

  std::vector<std::size_t> share_;
  std::mutex mutex_;
  std::size_t next_ = 0, end_ = 0;  // the pool, [next_, end_); empty on ranks > 0
  int rank_ = 0, ranks_ = 1;
};

}  // namespace superblock::sweep
