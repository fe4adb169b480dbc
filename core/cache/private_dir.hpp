// The rule every cache of the project follows before it reads, writes or executes what is in it
// (the accelerator's compiled plans; unpacked FMU binaries): only folders and files that no one
// but this user (and root) can have put there or changed. That is a folder or file owned by this
// user (geteuid()), not a symbolic link, and not writable by its group or others; checked with
// lstat, so that a link is refused rather than followed. The folders above it are not checked:
// they are trusted as the user's home is (docs/reliability.md, "Trust model"). Internal to the core.
#pragma once

#include <filesystem>
#include <string>

#include "superblock/sdk/error.hpp"

namespace superblock::cache {

// Why `dir` is not a private folder of this user ("is a symbolic link", "can be written by its
// group or others (mode 0777)", ...), or "" when it is.
std::string whyNotPrivateDir(const std::filesystem::path& dir);

// Why `file` is not a private file of this user, or "" when it is: a regular file (not a link),
// owned by this user, not writable by group or others, and of one name only (a hard link elsewhere
// could be another file's name).
std::string whyNotPrivateFile(const std::filesystem::path& file);

// Creates `dir` and its missing parents with mode 0700, then checks it (whyNotPrivateDir). An
// existing folder is checked as it is, never changed: its mode may be someone's choice, and what
// others put in it before cannot be known.
std::string makePrivateDir(const std::filesystem::path& dir);

// A new private folder of this process in the temporary folder ($TMPDIR, else /tmp), named
// `prefix` and six random characters (mkdtemp: mode 0700), removed with what is in it when the
// process exits (not when a forked child does). Empty, with `why` set, when none can be made.
std::filesystem::path makeProcessDir(const std::string& prefix, std::string& why);

// One cache of the project, for cacheDir() and its messages.
struct CacheKind {
  const char* name;      // the folder below the cache root: "accelerator", "fmu"
  const char* what;      // "the accelerator cache", "the FMU cache"
  const char* contents;  // what a process folder holds: "the plans of this process are cached"
  const char* need;      // why a process folder is needed: "for the accelerated plan"
  ErrorCode code;        // of the errors
};

// What a cache folder must be, for the messages.
inline constexpr const char* kPrivateRule = "the cache must be a folder of this user that no one else can write";

// The folder of the cache `kind`, private to this user: $SUPERBLOCK_CACHE_DIR/<name> (an Error when
// it is not private: the user asked for it), else $XDG_CACHE_HOME/superblock/<name> or
// ~/.cache/superblock/<name>, else processCacheDir(kind), saying why in `warning`. Never a folder of
// a fixed name that another user could make first.
std::filesystem::path cacheDir(const CacheKind& kind, std::string& warning);

// This process's folder for the cache `kind` (makeProcessDir, made once, again if it went away).
// Error(kind.code) when none can be made.
std::filesystem::path processCacheDir(const CacheKind& kind);

}  // namespace superblock::cache
