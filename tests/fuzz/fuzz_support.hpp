// Shared by the libFuzzer targets: the plugins of the fuzz build (the test kit's registry, the
// same as the tests' and the benchmarks'), and a private scratch folder for the inputs whose
// entries link to the seeds' own folders, so that an input written there resolves the relative
// includes and data files of the seed it came from (the seed corpus is the thesis, the example
// diagrams and the test data). The folder is in /dev/shm when there is one (the input is written
// there at every execution) and is removed when the fuzzer exits normally. Each target also gets
// the resource limits below by default, so that running a target by hand finds what
// scripts/fuzz.sh finds.
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "superblock/testing.hpp"

namespace fuzz_support {

inline const superblock::Registry& registry() { return superblock::testing::registry(); }

// The folder the inputs are written to: <root>/in. Both <root> and <root>/in link to every entry
// of diagrams/thesis, tests/loader/data and tests/sweep/data, and "aux" to tests/data/invalid/aux,
// so that the seeds resolve their includes, bases and data files: "ctrl.json",
// "data/afti_f16.json", "aux/good.csv", "sub/ctrl.json", the scenarios' "../closed_loop.json",
// and the sweeps' "noisy_lag.json".
inline const std::filesystem::path& scratch() {
  namespace fs = std::filesystem;
  static const fs::path root = [] {
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    return base / ("superblock-fuzz-" + std::to_string(::getpid()));
  }();
  static const fs::path dir = [] {
    const fs::path src = SUPERBLOCK_SOURCE_DIR;
    const fs::path in = root / "in";
    fs::create_directories(in);
    for (const fs::path& d : {root, in}) {
      std::error_code ec;
      for (const fs::path& from : {src / "diagrams" / "thesis", src / "tests" / "loader" / "data", src / "tests" / "sweep" / "data"})
        for (const auto& e : fs::directory_iterator(from)) fs::create_symlink(e.path(), d / e.path().filename(), ec);
      fs::create_symlink(src / "tests" / "data" / "invalid" / "aux", d / "aux", ec);
    }
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(root, ec);  // the links, not what they point to
    });
    return in;
  }();
  return dir;
}

// Writes the input to scratch()/name with plain syscalls (an ofstream costs more than the write).
inline std::filesystem::path write(const std::string& name, const std::uint8_t* data, std::size_t size) {
  static std::string last_name;
  static std::filesystem::path path;
  if (name != last_name) {
    last_name = name;
    path = scratch() / name;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  bool ok = fd >= 0;
  for (std::size_t done = 0; ok && done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  if (fd >= 0 && ::close(fd) != 0) ok = false;
  if (!ok) {
    std::perror(("fuzz_support::write " + path.string()).c_str());
    std::abort();  // not a finding of the code under test: the harness cannot work
  }
  return path;
}

// libFuzzer's options by default, before those of the command line (which win): a unit that
// runs longer than 10 s or makes the process use more than 2 GB is a finding (issue 23: the
// next resource-exhaustion input must not pass as slow). -malloc_limit_mb makes one oversized
// allocation a finding at once, with its stack, rather than when the RSS has grown.
inline const std::vector<std::string>& defaultOptions() {
  static const std::vector<std::string> options = {"-rss_limit_mb=2048", "-malloc_limit_mb=2048", "-timeout=10"};
  return options;
}

}  // namespace fuzz_support

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  static std::vector<char*> args;
  args.assign(*argv, *argv + *argc);
  std::vector<char*> defaults;
  for (const std::string& o : fuzz_support::defaultOptions()) defaults.push_back(const_cast<char*>(o.c_str()));
  args.insert(args.begin() + (args.empty() ? 0 : 1), defaults.begin(), defaults.end());
  args.push_back(nullptr);
  *argc = static_cast<int>(args.size() - 1);
  *argv = args.data();
  return 0;
}
