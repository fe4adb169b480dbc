#include "sweep_progress.hpp"

#include <cstdio>
#include <string>

#include <unistd.h>

namespace superblock::cli {

namespace {

std::string clock(double s) {
  if (!(s >= 0.0) || s > 359999.0) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

}  // namespace

SweepProgress::SweepProgress(std::size_t total, std::size_t done, std::size_t failures, bool quiet)
    : total_(total), done_(done), failures_(failures), start_done_(done), quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()), last_(start_) {}

void SweepProgress::caseDone(bool failed) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (failed) ++failures_;
  const auto now = std::chrono::steady_clock::now();
  const auto every = tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000);
  if (now - last_ >= every) {
    last_ = now;
    print(false);
  }
}

void SweepProgress::finish() {
  std::lock_guard lock(mutex_);
  print(true);
}

void SweepProgress::print(bool final) {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t ran = done_ - start_done_;
  const double eta = ran ? elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_) : -1.0;
  char line[256];
  if (tty_) {
    constexpr int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::snprintf(line, sizeof line, "\r[%s] %zu/%zu cases, %zu failed, %s elapsed, ETA %s ",
                  bar.c_str(), done_, total_, failures_, clock(elapsed).c_str(),
                  final ? "0:00" : clock(eta).c_str());
    std::fputs(line, stderr);
    if (final) std::fputc('\n', stderr);
  } else {
    std::snprintf(line, sizeof line, "sweep: %zu/%zu cases done, %zu failed, %s elapsed%s%s\n", done_,
                  total_, failures_, clock(elapsed).c_str(), final ? "" : ", ETA ",
                  final ? "" : clock(eta).c_str());
    std::fputs(line, stderr);
  }
  std::fflush(stderr);
}

}  // namespace superblock::cli
