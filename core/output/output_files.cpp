// Output files written as new temporary files renamed into place, and output folders checked
// (output_files.hpp), with POSIX calls: std::filesystem can neither open with O_EXCL | O_NOFOLLOW
// nor tell a folder's owner.
#include "superblock/host/output_files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "superblock/sdk/error.hpp"

namespace superblock::output {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void ioError(const fs::path& file, const std::string& message) {
  throw Error(ErrorCode::Io, {file.string(), "", "", -1.0}, message);
}

std::string ownerReason(const struct stat& st, const char* what) {
  return std::string(what) + " owned by uid " + std::to_string(st.st_uid) + ", not by this user (uid " +
         std::to_string(::geteuid()) + ")";
}

std::string randomSuffix() {
  static const char kChars[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device device;
  std::string s;
  for (int i = 0; i < 10; ++i) s += kChars[device() % (sizeof kChars - 1)];
  return s;
}

}  // namespace

std::string whyNotOutputFolder(const fs::path& dir) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0)
    return errno == ENOENT ? "" : std::string("cannot be examined: ") + std::strerror(errno);
  if (S_ISLNK(st.st_mode)) {
    // Someone else's link could point this user's outputs anywhere this user can write.
    if (st.st_uid != ::geteuid()) return ownerReason(st, "is a symbolic link");
    if (::stat(dir.c_str(), &st) != 0) return std::string("is a symbolic link that cannot be followed: ") + std::strerror(errno);
  }
  if (!S_ISDIR(st.st_mode)) return "is not a folder";
  if (st.st_uid != ::geteuid()) return ownerReason(st, "is");
  if (st.st_mode & (S_IWGRP | S_IWOTH)) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return std::string("can be written by its group or others (mode ") + mode + ")";
  }
  return "";
}

void makeOutputFolder(const fs::path& given) {
  const std::string shown = given.string();
  // "run1/" would make lstat follow a link named run1.
  fs::path dir = given.lexically_normal();
  if (!dir.has_filename() && dir.has_relative_path()) dir = dir.parent_path();
  std::string why = whyNotOutputFolder(dir);
  if (why.empty()) {
    fs::path at;
    for (const fs::path& part : dir) {
      at /= part;
      if (::mkdir(at.c_str(), 0755) != 0 && errno != EEXIST)
        ioError(given, "cannot create the output folder " + shown + " (" + at.string() + ": " + std::strerror(errno) + ")");
    }
    why = whyNotOutputFolder(dir);  // made by someone else meanwhile, or a file of that name
  }
  if (!why.empty())
    ioError(given, "the output folder " + shown + " " + why +
                     "; expected a folder of this user that no one else can write (choose another --out, or fix "
                     "its owner and mode)");
}

OutputFile::OutputFile(fs::path target) : target_(std::move(target)) {
  const fs::path folder = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  for (int attempt = 0; attempt < 16 && fd_ < 0; ++attempt) {
    temporary_ = folder / ("." + target_.filename().string() + "." + randomSuffix() + ".tmp");
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST)
      ioError(target_, "cannot write " + target_.string() + ": cannot create a new file in " + folder.string() +
                           ": " + std::strerror(errno));
  }
  if (fd_ < 0) ioError(target_, "cannot write " + target_.string() + ": no fresh temporary name in " + folder.string());
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) ioError(target_, "cannot write " + target_.string() + ": the file is closed");
  while (!text.empty()) {
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ioError(target_, "cannot write " + target_.string() + ": " + std::strerror(errno));
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::commit() {
  if (committed_) return;
  // A file rewritten in place (fmt) keeps its permission bits, when it is this user's own.
  struct stat st {};
  if (::lstat(target_.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid()) {
    if (fd_ >= 0) ::fchmod(fd_, st.st_mode & 0777);
    else ::chmod(temporary_.c_str(), st.st_mode & 0777);
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    ioError(target_, "cannot write " + target_.string() + ": cannot rename " + temporary_.string() +
                         " into place: " + std::strerror(errno));
  committed_ = true;
}

void OutputFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) ioError(target_, "cannot write " + target_.string() + ": " + std::strerror(errno));
}

void writeFileReplacing(const fs::path& file, std::string_view text) {
  OutputFile out(file);
  out.write(text);
  out.close();
  out.commit();
}

}  // namespace superblock::output
