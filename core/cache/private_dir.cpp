// Private folders and files of the caches (private_dir.hpp), with lstat, mkdir and mkdtemp:
// std::filesystem can neither create a folder with a mode nor tell a file's owner.
#include "cache/private_dir.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace superblock::cache {

namespace fs = std::filesystem;

namespace {

// Why `p` is not a private folder (`dir`) or file of this user, "" when it is.
std::string whyNotPrivate(const fs::path& p, bool dir) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0)
    return errno == ENOENT ? "does not exist" : std::string("cannot be examined: ") + std::strerror(errno);
  if (S_ISLNK(st.st_mode)) return "is a symbolic link";
  if (dir && !S_ISDIR(st.st_mode)) return "is not a folder";
  if (!dir && !S_ISREG(st.st_mode)) return "is not a regular file";
  if (!dir && st.st_nlink != 1) return "has " + std::to_string(st.st_nlink) + " names (hard links)";
  if (st.st_uid != ::geteuid())
    return "is owned by uid " + std::to_string(st.st_uid) + ", not by this user (uid " + std::to_string(::geteuid()) +
           ")";
  if (st.st_mode & (S_IWGRP | S_IWOTH)) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return std::string("can be written by its group or others (mode ") + mode + ")";
  }
  return "";
}

// The folders of makeProcessDir, each with the process that made it; removed at exit.
class ProcessDirs {
 public:
  void add(const fs::path& dir) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dirs_.emplace_back(dir, ::getpid());
  }
  ~ProcessDirs() {
    for (const auto& [dir, pid] : dirs_) {
      std::error_code ec;
      if (pid == ::getpid()) fs::remove_all(dir, ec);  // a forked child leaves its parent's
    }
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<fs::path, pid_t>> dirs_;
};

}  // namespace

std::string whyNotPrivateDir(const fs::path& dir) { return whyNotPrivate(dir, true); }

std::string whyNotPrivateFile(const fs::path& file) { return whyNotPrivate(file, false); }

std::string makePrivateDir(const fs::path& dir) {
  fs::path at;
  for (const fs::path& part : dir) {
    at /= part;
    if (::mkdir(at.c_str(), 0700) != 0 && errno != EEXIST)
      return "cannot be created (" + at.string() + ": " + std::strerror(errno) + ")";
  }
  return whyNotPrivateDir(dir);
}

fs::path makeProcessDir(const std::string& prefix, std::string& why) {
  static ProcessDirs made;
  std::error_code ec;
  const fs::path tmp = fs::temp_directory_path(ec);
  if (ec) {
    why = "no temporary folder ($TMPDIR, else /tmp): " + ec.message();
    return {};
  }
  std::string name = (tmp / (prefix + "XXXXXX")).string();
  if (!::mkdtemp(name.data())) {
    why = "cannot create a folder in " + tmp.string() + ": " + std::strerror(errno);
    return {};
  }
  made.add(name);
  why = whyNotPrivateDir(name);  // a file system without owners or modes
  return why.empty() ? fs::path(name) : fs::path();
}

namespace {
// $XDG_CACHE_HOME/superblock/<name>, else ~/.cache/superblock/<name>; empty if neither is set.
fs::path userCacheDir(const char* name) {
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "superblock" / name;
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "superblock" / name;
  return {};
}
}  // namespace

fs::path processCacheDir(const CacheKind& kind) {
  static std::mutex making;
  static std::map<std::string, fs::path> dirs;
  const std::lock_guard<std::mutex> lock(making);
  fs::path& dir = dirs[kind.name];
  if (dir.empty() || !whyNotPrivateDir(dir).empty()) {
    std::string why;
    dir = makeProcessDir(std::string("superblock-") + kind.name + "-", why);
    if (dir.empty()) throw Error(kind.code, {}, std::string("no private folder ") + kind.need + ": " + why + " (set SUPERBLOCK_CACHE_DIR)");
  }
  return dir;
}

fs::path cacheDir(const CacheKind& kind, std::string& warning) {
  if (const char* d = std::getenv("SUPERBLOCK_CACHE_DIR"); d && *d) {
    const fs::path dir = fs::path(d) / kind.name;
    if (const std::string why = makePrivateDir(dir); !why.empty())
      throw Error(kind.code, {}, std::string("cannot use ") + kind.what + " " + dir.string() + " (SUPERBLOCK_CACHE_DIR): it " +
                                     why + "; " + kPrivateRule);
    return dir;
  }
  const fs::path user = userCacheDir(kind.name);
  const std::string why = user.empty() ? "" : makePrivateDir(user);
  if (!user.empty() && why.empty()) return user;
  const fs::path dir = processCacheDir(kind);
  warning = user.empty() ? std::string("no user cache folder (neither XDG_CACHE_HOME nor HOME is set)")
                         : std::string("not using ") + kind.what + " " + user.string() + ": it " + why + " (" + kPrivateRule + ")";
  warning += std::string("; ") + kind.contents + " in " + dir.string() + ", removed at exit";
  return dir;
}

}  // namespace superblock::cache
