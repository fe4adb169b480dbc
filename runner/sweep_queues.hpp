// What a rank's main thread (the only one that calls MPI) and its worker threads hand each other
// during superblock sweep: the cases to run (Worklist) and the finished cases to send (Outbox).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>

#include "superblock/host/sweep.hpp"
#include "superblock/host/sweep_dealer.hpp"

namespace superblock::cli {

// A rank's cases: its static share, then on rank 0 the dealer's pool, on other ranks the chunks
// its main thread was dealt (add), until close(): no more will come.
class Worklist {
 public:
  // low_water: low() once fewer cases than this are left to take; on_low is called (by the worker
  // that took one) when that happens, so the main thread can ask for more in time.
  Worklist(sweep::CaseDealer& dealer, std::size_t low_water, std::function<void()> on_low);

  // Workers: the next case to run; waits for the main thread's next chunk when none is left.
  // False once closed and every case taken.
  bool next(std::size_t& k);
  void add(sweep::CaseRange cases);
  void close();
  bool low() const;

 private:
  std::size_t leftLocked() const;  // mutex_ held
  bool takeLocked(std::size_t& k);

  sweep::CaseDealer& dealer_;
  const std::size_t low_water_;
  const std::function<void()> on_low_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::size_t shared_next_ = 0;  // into dealer_.share()
  std::deque<sweep::CaseRange> chunks_;
  bool closed_ = false;
};

// Outcomes of the local threads, for the main thread to send (ranks > 0).
class Outbox {
 public:
  void push(sweep::CaseOutcome o);
  // The workers are finished: no more outcomes.
  void close();
  // Wakes a pop() that is waiting, without an outcome.
  void wake();
  enum class Got { Outcome, Nothing, Closed };
  // The next outcome, waiting up to `wait` for one (or for wake()); Closed once closed and drained.
  Got pop(sweep::CaseOutcome& o, std::chrono::milliseconds wait);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<sweep::CaseOutcome> queue_;
  bool closed_ = false, woken_ = false;
};

}  // namespace superblock::cli
