#include "superblock/host/sweep_dealer.hpp"

#include <algorithm>

namespace superblock::sweep {

CaseDealer::CaseDealer(std::size_t first, std::size_t total, int rank, int ranks) : rank_(rank), ranks_(std::max(ranks, 1)) {
  const std::size_t count = total > first ? total - first : 0;
  const std::size_t ranks_n = static_cast<std::size_t>(ranks_);
  // One rank keeps everything: a threads-only sweep runs as before, with no pool.
  const std::size_t fixed = ranks_ == 1 ? count : count / 2;
  for (std::size_t k = first + static_cast<std::size_t>(rank); k < first + fixed; k += ranks_n) share_.push_back(k);
  if (rank == 0) {
    next_ = first + fixed;
    end_ = first + count;
  }
}

CaseRange CaseDealer::takeLocked(std::size_t count) {
  const CaseRange r{next_, std::min(end_, next_ + count)};
  next_ = std::max(next_, r.end);
  return r;
}

CaseRange CaseDealer::next() {
  std::lock_guard lock(mutex_);
  return takeLocked(1);
}

CaseRange CaseDealer::forRank() {
  std::lock_guard lock(mutex_);
  const std::size_t left = end_ > next_ ? end_ - next_ : 0;
  const std::size_t per = 2 * static_cast<std::size_t>(ranks_);
  return takeLocked(std::max<std::size_t>(1, (left + per - 1) / per));
}

}  // namespace superblock::sweep
