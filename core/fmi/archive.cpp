// The FMU archive (archive.hpp) with libzip: checks every entry before anything is written,
// unpacks into a private temporary folder renamed into place, and caches by the SHA-256 of the
// .fmu's bytes. The cache follows cache/private_dir.hpp (docs/reliability.md, "Trust model").
#include "superblock/fmi/archive.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include <QCryptographicHash>

#include "cache/private_dir.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::fmi {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& fmu, const std::string& what) {
  throw Error(ErrorCode::Fmu, Location{fmu.string()}, what);
}

std::string zipError(zip_t* za) { return zip_error_strerror(zip_get_error(za)); }

// Closes a file descriptor and a zip archive on every path out.
struct Fd {
  int fd = -1;
  ~Fd() { if (fd >= 0) ::close(fd); }
};
struct Archive {
  zip_t* za = nullptr;
  ~Archive() { if (za) zip_discard(za); }
};

constexpr cache::CacheKind kUnpacked{"fmu", "the FMU cache", "FMUs of this process are unpacked", "to unpack FMUs in",
                                     ErrorCode::Io};

// The folder of unpacked FMUs (cache::cacheDir).
fs::path cacheDir(std::string& warning) { return cache::cacheDir(kUnpacked, warning); }
fs::path processCacheDir() { return cache::processCacheDir(kUnpacked); }

// Why an entry name cannot be unpacked as it is, or "".
std::string badName(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name.front() == '/') return "an absolute path";
  std::size_t i = 0;
  while (i <= name.size()) {
    const std::size_t j = std::min(name.find('/', i), name.size());
    if (name.compare(i, j - i, "..") == 0 && j - i == 2) return "a '..' component";
    i = j + 1;
  }
  if (name.find('\0') != std::string::npos) return "a NUL character";
  return "";
}

struct Entry {
  std::string name;
  std::uint64_t size = 0;
  std::uint32_t crc = 0;
  bool dir = false;
  bool executable = false;
  bool repeated = false;  // the same name, size and CRC as an earlier entry: not unpacked again
};

// The entries of an open archive, every one checked; nothing is written yet.
std::vector<Entry> checkedEntries(zip_t* za, const fs::path& fmu, const ArchiveLimits& limits) {
  const zip_int64_t n = zip_get_num_entries(za, 0);
  if (n < 0) fail(fmu, "cannot read the zip archive: " + zipError(za));
  if (static_cast<std::uint64_t>(n) > limits.max_entries)
    fail(fmu, "the archive has " + std::to_string(n) + " entries, more than the limit " + std::to_string(limits.max_entries));
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(n));
  std::map<std::string, std::size_t> seen;
  std::uint64_t total = 0;
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW, &st) != 0 || !(st.valid & ZIP_STAT_NAME))
      fail(fmu, "cannot read entry " + std::to_string(i) + " of the zip archive: " + zipError(za));
    Entry e;
    e.name = st.name;
    if (const std::string why = badName(e.name); !why.empty())
      fail(fmu, "archive entry '" + e.name + "' has " + why + " (entries must stay inside the FMU's folder)");
    zip_uint8_t opsys = 0;
    zip_uint32_t attributes = 0;
    if (zip_file_get_external_attributes(za, static_cast<zip_uint64_t>(i), 0, &opsys, &attributes) == 0 &&
        opsys == ZIP_OPSYS_UNIX) {
      const unsigned mode = attributes >> 16;
      if ((mode & S_IFMT) == S_IFLNK) fail(fmu, "archive entry '" + e.name + "' is a symbolic link (not allowed in an FMU)");
      e.executable = (mode & S_IXUSR) != 0;
    }
    e.dir = e.name.back() == '/';
    if (!(st.valid & ZIP_STAT_SIZE)) fail(fmu, "archive entry '" + e.name + "' has no size");
    e.size = st.size;
    e.crc = (st.valid & ZIP_STAT_CRC) ? st.crc : 0;
    // Some packers (the Reference FMUs' among them) write an entry twice; the same bytes twice are
    // one file, different ones are refused rather than one chosen.
    if (const auto [it, fresh] = seen.emplace(e.name, entries.size()); !fresh) {
      const Entry& first = entries[it->second];
      if (first.dir != e.dir || first.size != e.size || first.crc != e.crc)
        fail(fmu, "the archive has two different entries named '" + e.name + "'");
      e.repeated = true;
      entries.push_back(std::move(e));
      continue;
    }
    if (e.size > limits.max_total_bytes || total + e.size > limits.max_total_bytes)
      fail(fmu, "the archive's entries hold more than " + std::to_string(limits.max_total_bytes) +
                    " bytes uncompressed (the limit) at entry '" + e.name + "'");
    total += e.size;
    entries.push_back(std::move(e));
  }
  return entries;
}

// Reads an entry into memory, at most its stated size (a lying size is an error, not a bomb).
std::string readEntry(zip_t* za, zip_uint64_t index, const Entry& e, const fs::path& fmu) {
  zip_file_t* f = zip_fopen_index(za, index, 0);
  if (!f) fail(fmu, "cannot read archive entry '" + e.name + "': " + zipError(za));
  std::string data(static_cast<std::size_t>(e.size), '\0');
  std::uint64_t got = 0;
  while (got < e.size) {
    const zip_int64_t r = zip_fread(f, data.data() + got, e.size - got);
    if (r < 0) {
      const std::string why = zip_error_strerror(zip_file_get_error(f));
      zip_fclose(f);
      fail(fmu, "cannot read archive entry '" + e.name + "': " + why);
    }
    if (r == 0) break;
    got += static_cast<std::uint64_t>(r);
  }
  char extra;
  const bool longer = got == e.size && zip_fread(f, &extra, 1) > 0;
  zip_fclose(f);
  if (got != e.size || longer) fail(fmu, "archive entry '" + e.name + "' does not hold the size its header states");
  return data;
}

// Creates the folders of `rel` under `root` (mode 0700); `root` is a fresh private folder.
void makeParents(const fs::path& root, const std::string& rel, const fs::path& fmu) {
  fs::path at = root;
  const fs::path r(rel);
  for (auto it = r.begin(); it != r.end(); ++it) {
    if (std::next(it) == r.end() && !rel.empty() && rel.back() != '/') break;  // the file itself
    if (it->empty() || *it == ".") continue;
    at /= *it;
    if (::mkdir(at.c_str(), 0700) != 0 && errno != EEXIST)
      fail(fmu, "cannot create folder " + at.string() + " while unpacking: " + std::strerror(errno));
    struct stat st;
    if (::lstat(at.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      fail(fmu, "archive entry '" + rel + "' needs a folder where the archive has a file");
  }
}

// Unpacks every entry into the fresh folder `root`.
void unpack(zip_t* za, const std::vector<Entry>& entries, const fs::path& root, const fs::path& fmu) {
  std::vector<char> buffer(1 << 16);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (e.repeated) continue;
    makeParents(root, e.name, fmu);
    if (e.dir) continue;
    const fs::path target = root / e.name;
    Fd out{::open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, e.executable ? 0700 : 0600)};
    if (out.fd < 0)
      fail(fmu, "cannot create " + target.string() + " while unpacking" +
                    (errno == EEXIST ? std::string(": the archive has two entries named '") + e.name + "'" : ": " + std::string(std::strerror(errno))));
    zip_file_t* f = zip_fopen_index(za, i, 0);
    if (!f) fail(fmu, "cannot read archive entry '" + e.name + "': " + zipError(za));
    std::uint64_t got = 0;
    for (;;) {
      const zip_int64_t r = zip_fread(f, buffer.data(), buffer.size());
      if (r < 0) {
        const std::string why = zip_error_strerror(zip_file_get_error(f));
        zip_fclose(f);
        fail(fmu, "cannot read archive entry '" + e.name + "': " + why);
      }
      if (r == 0) break;
      got += static_cast<std::uint64_t>(r);
      if (got > e.size) {
        zip_fclose(f);
        fail(fmu, "archive entry '" + e.name + "' holds more than the size its header states");
      }
      for (zip_int64_t w = 0; w < r;) {
        const ssize_t n = ::write(out.fd, buffer.data() + w, static_cast<std::size_t>(r - w));
        if (n < 0) {
          if (errno == EINTR) continue;
          zip_fclose(f);
          fail(fmu, "cannot write " + target.string() + " while unpacking: " + std::strerror(errno));
        }
        w += n;
      }
    }
    zip_fclose(f);
    if (got != e.size) fail(fmu, "archive entry '" + e.name + "' does not hold the size its header states");
  }
}

// The model description of an unpacked folder, size-capped, from a private folder of ours.
std::string readCachedDescription(const fs::path& dir, const fs::path& fmu, const ArchiveLimits& limits) {
  const fs::path file = dir / "modelDescription.xml";
  Fd in{::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC)};
  struct stat st;
  if (in.fd < 0 || ::fstat(in.fd, &st) != 0 || !S_ISREG(st.st_mode))
    fail(fmu, "the cached unpacked FMU " + dir.string() + " has no modelDescription.xml (remove that folder)");
  if (static_cast<std::uint64_t>(st.st_size) > limits.max_model_description_bytes)
    fail(fmu, "modelDescription.xml is larger than the limit of " + std::to_string(limits.max_model_description_bytes) + " bytes");
  std::string data(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < data.size()) {
    const ssize_t n = ::read(in.fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(fmu, "cannot read " + file.string() + ": " + std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  return data;
}

// Unpacked FMUs not opened for this long are deleted when another one is unpacked; opening one
// renews its time. Temporary folders of unpackings that died are deleted after a day.
constexpr std::chrono::hours kUnusedFor{24 * 30};
constexpr std::chrono::hours kAbandonedAfter{24};

bool isKey(const std::string& name) {
  if (name.size() != 64) return false;
  for (char c : name)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

// Best effort: another process may delete the same folders, and what cannot be deleted is left.
void forgetUnused(const fs::path& root) {
  const auto now = fs::file_time_type::clock::now();
  std::error_code ec;
  for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool key = isKey(name), temporary = name.rfind(".unpack-", 0) == 0;
    if (!key && !temporary) continue;
    std::error_code age_ec;
    const auto used = fs::last_write_time(it->path(), age_ec);
    if (age_ec || now - used <= (key ? kUnusedFor : kAbandonedAfter)) continue;
    if (!it->is_directory(age_ec) || it->is_symlink(age_ec)) continue;
    fs::remove_all(it->path(), age_ec);
  }
}

// Renews the time of an unpacked folder that is opened again (forgetUnused keeps it).
void touch(const fs::path& dir) { ::utimensat(AT_FDCWD, dir.c_str(), nullptr, AT_SYMLINK_NOFOLLOW); }

}  // namespace

fs::path UnpackedFmu::binary(const Interface& which) const {
  if (!which.present || which.model_identifier.empty())
    fail(fmu, "the FMU does not have this interface (no model identifier)");
  const bool v2 = description.version == Version::Fmi2;
#if defined(__x86_64__)
  const char* platform = v2 ? "linux64" : "x86_64-linux";
#elif defined(__aarch64__)
  const char* platform = v2 ? "aarch64-linux" : "aarch64-linux";
#else
  const char* platform = v2 ? "linux32" : "x86-linux";
#endif
  const fs::path folder = dir / "binaries" / platform;
  const fs::path file = folder / (which.model_identifier + ".so");
  struct stat st;
  if (::lstat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return file;
  std::string has;
  std::error_code ec;
  for (fs::directory_iterator it(dir / "binaries", ec), end; !ec && it != end; it.increment(ec))
    has += (has.empty() ? "" : ", ") + it->path().filename().string();
  fail(fmu, "no binary for this platform: binaries/" + std::string(platform) + "/" + which.model_identifier +
                ".so is not in the FMU (looked in " + folder.string() + "; the FMU has binaries for: " +
                (has.empty() ? std::string("none") : has) + ")");
}

fs::path UnpackedFmu::resources() const { return dir / "resources"; }

UnpackedFmu openFmu(const fs::path& fmu, const ArchiveLimits& limits) {
  UnpackedFmu result;
  result.fmu = fmu;
  // One descriptor for the hash and the archive, so both read the same file.
  Fd in{::open(fmu.c_str(), O_RDONLY | O_CLOEXEC)};
  if (in.fd < 0) fail(fmu, std::string("cannot open the FMU: ") + std::strerror(errno));
  struct stat st;
  if (::fstat(in.fd, &st) != 0 || !S_ISREG(st.st_mode)) fail(fmu, "the FMU is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > limits.max_total_bytes)
    fail(fmu, "the FMU is larger than the limit of " + std::to_string(limits.max_total_bytes) + " bytes");
  {
    QCryptographicHash sha(QCryptographicHash::Sha256);
    std::vector<char> buffer(1 << 16);
    for (;;) {
      const ssize_t n = ::read(in.fd, buffer.data(), buffer.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail(fmu, std::string("cannot read the FMU: ") + std::strerror(errno));
      if (n == 0) break;
      sha.addData(QByteArrayView(buffer.data(), n));
    }
    result.sha256 = sha.result().toHex().toStdString();
  }
  const std::string origin = fmu.string() + ": modelDescription.xml";

  fs::path root = cacheDir(result.cache_warning);
  fs::path final_dir = root / result.sha256;
  struct stat cached;
  if (::lstat(final_dir.c_str(), &cached) == 0) {
    if (const std::string why = cache::whyNotPrivateDir(final_dir); why.empty()) {
      touch(final_dir);
      result.dir = final_dir;
      result.description = parseModelDescription(readCachedDescription(final_dir, fmu, limits), origin);
      return result;
    } else {
      const fs::path process = processCacheDir();
      result.cache_warning = "not using the unpacked FMU " + final_dir.string() + ": it " + why + " (" + cache::kPrivateRule +
                             "); unpacked in " + process.string() + ", removed at exit";
      root = process;
      final_dir = root / result.sha256;
      if (::lstat(final_dir.c_str(), &cached) == 0 && cache::whyNotPrivateDir(final_dir).empty()) {
        result.dir = final_dir;
        result.description = parseModelDescription(readCachedDescription(final_dir, fmu, limits), origin);
        return result;
      }
    }
  }

  if (::lseek(in.fd, 0, SEEK_SET) != 0) fail(fmu, std::string("cannot read the FMU: ") + std::strerror(errno));
  const int zip_fd = ::dup(in.fd);
  if (zip_fd < 0) fail(fmu, std::string("cannot read the FMU: ") + std::strerror(errno));
  int code = 0;
  Archive archive{zip_fdopen(zip_fd, ZIP_RDONLY, &code)};
  if (!archive.za) {
    ::close(zip_fd);
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    fail(fmu, "not a valid zip archive (" + why + ")");
  }
  const std::vector<Entry> entries = checkedEntries(archive.za, fmu, limits);
  std::size_t md_index = entries.size();
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].name == "modelDescription.xml") md_index = i;
  if (md_index == entries.size()) fail(fmu, "the archive has no modelDescription.xml at its top level");
  if (entries[md_index].size > limits.max_model_description_bytes)
    fail(fmu, "modelDescription.xml is larger than the limit of " + std::to_string(limits.max_model_description_bytes) + " bytes");
  result.description = parseModelDescription(readEntry(archive.za, md_index, entries[md_index], fmu), origin);

  forgetUnused(root);
  std::string tmp = (root / (".unpack-" + result.sha256.substr(0, 16) + "-XXXXXX")).string();
  if (!::mkdtemp(tmp.data()))
    fail(fmu, "cannot create a folder in the FMU cache " + root.string() + ": " + std::strerror(errno));
  try {
    unpack(archive.za, entries, tmp, fmu);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  if (::rename(tmp.c_str(), final_dir.c_str()) != 0) {
    const int err = errno;
    std::error_code ec;
    fs::remove_all(tmp, ec);
    // Another process unpacked the same FMU first: use its folder.
    if ((err != EEXIST && err != ENOTEMPTY) || !cache::whyNotPrivateDir(final_dir).empty())
      fail(fmu, "cannot move the unpacked FMU into " + final_dir.string() + ": " + std::strerror(err));
  }
  result.dir = final_dir;
  return result;
}

void writeZip(const fs::path& out, const std::vector<std::pair<std::string, fs::path>>& files) {
  const auto io = [&out](const std::string& what) { throw Error(ErrorCode::Io, Location{out.string()}, what); };
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!buffer) io("cannot make a zip archive in memory");
  zip_t* za = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (!za) {
    zip_source_free(buffer);
    io(std::string("cannot make a zip archive in memory: ") + zip_error_strerror(&error));
  }
  zip_source_keep(buffer);  // read back after zip_close
  const auto abandon = [&](const std::string& what) {
    zip_discard(za);
    zip_source_free(buffer);
    io(what);
  };
  for (const auto& [name, source] : files) {
    if (const std::string why = badName(name); !why.empty() || name.back() == '/')
      abandon("archive entry name '" + name + "' has " + (why.empty() ? std::string("a trailing '/'") : why));
    struct stat st;
    if (::stat(source.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      abandon("cannot add " + source.string() + " as '" + name + "': not a readable regular file");
    zip_source_t* file = zip_source_file_create(source.c_str(), 0, -1, &error);
    if (!file) abandon("cannot read " + source.string() + ": " + zip_error_strerror(&error));
    const zip_int64_t index = zip_file_add(za, name.c_str(), file, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(file);
      abandon("cannot add '" + name + "': " + zipError(za));
    }
    const unsigned mode = S_IFREG | ((st.st_mode & S_IXUSR) ? 0755u : 0644u);
    zip_file_set_external_attributes(za, static_cast<zip_uint64_t>(index), 0, ZIP_OPSYS_UNIX, mode << 16);
    zip_file_set_mtime(za, static_cast<zip_uint64_t>(index), 946684800, 0);  // 2000-01-01: same files, same bytes
  }
  if (zip_close(za) != 0) abandon("cannot write the zip archive: " + zipError(za));
  // The bytes of the archive, from the kept buffer.
  std::string bytes;
  zip_stat_t st;
  if (zip_source_stat(buffer, &st) == 0 && zip_source_open(buffer) == 0) {
    bytes.resize(static_cast<std::size_t>(st.size));
    const zip_int64_t r = zip_source_read(buffer, bytes.data(), st.size);
    zip_source_close(buffer);
    if (r < 0 || static_cast<zip_uint64_t>(r) != st.size) bytes.clear();
  }
  zip_source_free(buffer);
  if (bytes.empty()) io("cannot read back the zip archive made in memory");

  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::string tmp = (folder / ("." + out.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);  // O_CREAT|O_EXCL: never through a link
  if (fd < 0) io("cannot create a temporary file in " + folder.string() + ": " + std::strerror(errno));
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      io(std::string("cannot write: ") + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 || ::rename(tmp.c_str(), out.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    io(std::string("cannot write: ") + std::strerror(err));
  }
}

}  // namespace superblock::fmi
