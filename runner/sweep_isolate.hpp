// superblock sweep --isolate: the probe and every case in a child process of its own, so that a
// block (a plugin, an FMU's native code) that crashes or hangs costs its case only.
//
// A child is this same binary, started with posix_spawn as
//   superblock sweep SWEEP --isolate-child PPID --out DIR [the parent's plugin, format, solver and
//   accelerate options]
// in a process group of its own, stdin /dev/null, stdout and stderr the parent's, fd 3 one end of
// a socket pair and no other descriptor, default signal dispositions and an empty signal mask. It
// loads the plugins and the sweep file as the parent did, reads one request from fd 3 (JSON, up to
// EOF: the probe, or case k with the parent's layout), runs it with the same functions a sweep
// without --isolate calls (Layout::probe, runCase), writes one reply to fd 3 and _exits. So a
// case's row is the same bytes either way. A child that dies by a signal, exits without a reply or
// runs past the time-out (SIGTERM to its group, SIGKILL after a grace period) gets failedCase()'s
// row, saying which.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "superblock/host/sweep.hpp"

namespace superblock {
class Registry;
}

namespace superblock::cli::isolate {

struct Options {
  std::vector<std::string> child_args;  // after "sweep SWEEP --isolate-child PPID"
  std::optional<double> timeout;        // seconds, from the child's start; none: no limit
};

// Parent side. Thread-safe: each call starts and waits for its own child.
class Runner {
 public:
  // Limits (docs/reliability.md): a child's reply is at most kMaxReply bytes (else the case
  // fails, "sent a reply larger than ..."); after SIGTERM a child has kGrace to end before SIGKILL.
  static constexpr std::size_t kMaxReply = std::size_t{64} << 20;
  static constexpr std::chrono::milliseconds kGrace{2000};

  Runner(const sweep::SweepSpec& spec, Options options);
  // The probe in a child: its layout, or what it threw (the same Error: code, location, message).
  // A child that crashed, hung or exited without a reply: Error(BlockFailure) naming the sweep file.
  sweep::Layout probe() const;
  // Case k in a child; never throws for what the child does.
  sweep::CaseOutcome runCase(const sweep::Layout& layout, std::size_t k) const;

 private:
  struct Result;
  Result runChild(const std::string& request) const;
  std::string describe(const Result& r) const;  // why a child gave no usable reply

  const sweep::SweepSpec& spec_;
  Options options_;
  std::string exe_;  // argv[0] of the children
};

// Child side: serves the one request on fd 3 and _exits (status 0 once the reply is written).
[[noreturn]] void serveChild(const sweep::SweepSpec& spec, const Registry& registry,
                             const std::filesystem::path& out, SignalFormat format, const std::string& parent_pid);

// "timed out after 2.5 s": the seconds as the shortest text that reads back to the same double.
std::string secondsText(double seconds);

}  // namespace superblock::cli::isolate
