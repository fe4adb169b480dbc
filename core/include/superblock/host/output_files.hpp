// How every output of the CLI and the core is written on a shared machine (docs/reliability.md,
// "Trust model"): never through a name someone else may have planted. A file is written as a new
// temporary file in the target's folder (O_CREAT | O_EXCL | O_NOFOLLOW: a planted link or file
// makes the open fail, it is never followed) and renamed over the target, which replaces a link
// instead of writing through it. An output folder (run --out, sweep --out) that exists already
// must be this user's and not writable by its group or others, since whoever can write it can
// swap the files in it after they are written (and --resume reads them back).
//
// Call order: makeOutputFolder(dir) once, then per file either writeFileReplacing(), or an
// OutputFile: write()..., commit(); an OutputFile destroyed before commit() removes its
// temporary file, and the target is left as it was.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace superblock::output {

// Why `dir` may not be used as an output folder ("is owned by uid 65534, not by this user (uid
// 0)", "can be written by its group or others (mode 0777)", "is a symbolic link owned by ...",
// "is not a folder"), "" when it may or does not exist. A link to a folder is followed when the
// link itself is this user's.
std::string whyNotOutputFolder(const std::filesystem::path& dir);

// Creates `dir` and its missing parents (mode 0755 before the umask), or checks the existing
// folder (whyNotOutputFolder). Error(Io) naming the folder and the reason otherwise.
void makeOutputFolder(const std::filesystem::path& dir);

// A new file that replaces `target` on commit().
class OutputFile {
 public:
  // Creates the temporary file "<target>.<random>.tmp" beside `target`; Error(Io) naming target.
  explicit OutputFile(std::filesystem::path target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Appends `text`; Error(Io) naming the target when the write fails (disk full, ...).
  void write(std::string_view text);
  // Renames the temporary file over the target. The file stays open: write() goes on appending
  // to it (results.csv is in place from its header on, so that --resume finds it after a kill).
  void commit();
  // Closes the file (after commit(), or before handing temporary() to a writer that opens it by
  // name, e.g. libmatio). Error(Io) when the close reports a failed write.
  void close();

  const std::filesystem::path& target() const { return target_; }
  // The temporary file's name; the target's after commit().
  const std::filesystem::path& path() const { return committed_ ? target_ : temporary_; }

 private:
  std::filesystem::path target_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// Writes `text` to `file` through an OutputFile. Error(Io) naming `file`.
void writeFileReplacing(const std::filesystem::path& file, std::string_view text);

}  // namespace superblock::output
