// Sweep progress on stderr: a redrawn bar (done, failures, ETA) when stderr is a terminal, a plain
// line every few seconds otherwise, and a closing summary line. Thread-safe.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>

namespace superblock::cli {

class SweepProgress {
 public:
  // `done` and `failures` already recorded (resume); `quiet` prints nothing at all.
  SweepProgress(std::size_t total, std::size_t done, std::size_t failures, bool quiet);
  void caseDone(bool failed);
  void finish();

 private:
  void print(bool final);
  std::mutex mutex_;
  std::size_t total_, done_, failures_, start_done_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace superblock::cli
