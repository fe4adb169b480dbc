// openFmu and writeZip: archives the test writes itself (writeZip, or libzip directly for the
// hostile entries writeZip refuses to make), the checks before unpacking, the cache by content
// and its private-folder rule.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include <QCryptographicHash>
#include <QFile>

#include "superblock/fmi/archive.hpp"
#include "superblock/sdk/error.hpp"
#include "test_fmus.hpp"

namespace {

using namespace superblock;
using namespace superblock::fmi;
namespace fs = std::filesystem;

const char* kDescription = R"(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Tiny" instantiationToken="{t}">
  <CoSimulation modelIdentifier="tiny"/>
  <ModelVariables>
    <Float64 name="y" valueReference="1" causality="output"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="1"/></ModelStructure>
</fmiModelDescription>
)";

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh private folder per test, with the cache inside it (SUPERBLOCK_CACHE_DIR).
class Archive : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string t = (fs::temp_directory_path() / "superblock-test-fmi-XXXXXX").string();
    ASSERT_NE(::mkdtemp(t.data()), nullptr);
    dir_ = t;
    cache_ = dir_ / "cache";
    ::setenv("SUPERBLOCK_CACHE_DIR", cache_.c_str(), 1);
    write("modelDescription.xml", kDescription);
    write("tiny.so", "not really a library");
    write("data.txt", "resource bytes");
  }
  void TearDown() override {
    ::unsetenv("SUPERBLOCK_CACHE_DIR");
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path goodFmu(const std::string& name = "tiny.fmu") {
    const fs::path out = dir_ / name;
    writeZip(out, {{"modelDescription.xml", dir_ / "modelDescription.xml"},
                   {"binaries/x86_64-linux/tiny.so", dir_ / "tiny.so"},
                   {"resources/data.txt", dir_ / "data.txt"}});
    return out;
  }
  // A zip made with libzip directly: entries (name, content), the last one optionally a symlink.
  // With `duplicates`, an entry may repeat an earlier name (libzip refuses that in one archive:
  // the repeated entry is added under a placeholder name of the same length and renamed in the bytes).
  fs::path rawZip(const std::string& name, const std::vector<std::pair<std::string, std::string>>& entries, bool last_is_link = false,
                  bool duplicates = false) {
    const fs::path out = dir_ / name;
    int error = 0;
    zip_t* za = zip_open(out.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    EXPECT_NE(za, nullptr);
    std::set<std::string> names;
    std::vector<std::pair<std::string, std::string>> renames;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      std::string entry = entries[i].first;
      const std::string& text = entries[i].second;  // read by zip_close
      if (duplicates && !names.insert(entry).second) {
        const std::string placeholder(entry.size(), 'Q');
        renames.emplace_back(placeholder, entry);
        entry = placeholder;
      }
      zip_source_t* s = zip_source_buffer(za, text.data(), text.size(), 0);
      const zip_int64_t index = zip_file_add(za, entry.c_str(), s, ZIP_FL_ENC_RAW);
      EXPECT_GE(index, 0) << entry;
      if (last_is_link && i + 1 == entries.size())
        zip_file_set_external_attributes(za, static_cast<zip_uint64_t>(index), 0, ZIP_OPSYS_UNIX, (S_IFLNK | 0777u) << 16);
    }
    EXPECT_EQ(zip_close(za), 0);
    if (!renames.empty()) {
      std::string bytes = readFile(out);
      for (const auto& [from, to] : renames)
        for (std::size_t at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + 1)) bytes.replace(at, from.size(), to);
      std::ofstream(out, std::ios::binary | std::ios::trunc) << bytes;
    }
    return out;
  }
  std::string openError(const fs::path& fmu, const ArchiveLimits& limits = {}) {
    try {
      openFmu(fmu, limits);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Fmu) << e.what();
      EXPECT_EQ(e.exitCode(), 2);
      EXPECT_EQ(std::string(e.what()).rfind(fmu.string() + ": ", 0), 0u) << e.what();
      return e.message();
    }
    ADD_FAILURE() << "no error opening " << fmu;
    return "";
  }
  // Nothing was unpacked: the cache holds no FMU folder (and no temporary one).
  bool cacheEmpty() {
    std::error_code ec;
    return !fs::exists(cache_ / "fmu") || fs::is_empty(cache_ / "fmu", ec);
  }
  fs::path dir_, cache_;
};

std::string sha256(const fs::path& p) {
  QFile f(QString::fromStdString(p.string()));
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  QCryptographicHash h(QCryptographicHash::Sha256);
  h.addData(&f);
  return h.result().toHex().toStdString();
}

TEST_F(Archive, WritesAndUnpacks) {
  const fs::path fmu = goodFmu();
  const UnpackedFmu u = openFmu(fmu);
  EXPECT_EQ(u.fmu, fmu);
  EXPECT_EQ(u.sha256, sha256(fmu));
  EXPECT_EQ(u.sha256.size(), 64u);
  EXPECT_EQ(u.dir, cache_ / "fmu" / u.sha256);
  EXPECT_TRUE(u.cache_warning.empty()) << u.cache_warning;
  EXPECT_EQ(u.description.model_name, "Tiny");
  EXPECT_EQ(readFile(u.dir / "modelDescription.xml"), kDescription);
  EXPECT_EQ(readFile(u.resources() / "data.txt"), "resource bytes");
  EXPECT_EQ(u.binary(u.description.co_simulation), u.dir / "binaries" / "x86_64-linux" / "tiny.so");
  EXPECT_EQ(readFile(u.binary(u.description.co_simulation)), "not really a library");
  struct stat st;
  ASSERT_EQ(::lstat(u.dir.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 077, 0u);  // private
  // The same files make the same bytes (fixed entry times).
  EXPECT_EQ(readFile(goodFmu("again.fmu")), readFile(fmu));
}

TEST_F(Archive, SecondOpenReusesTheUnpackedFolder) {
  const fs::path fmu = goodFmu();
  const UnpackedFmu first = openFmu(fmu);
  // A file that only the first unpacking's folder has: a second unpacking would not have it.
  std::ofstream(first.dir / "marker") << "x";
  struct stat before;
  ASSERT_EQ(::lstat((first.dir / "resources" / "data.txt").c_str(), &before), 0);
  const UnpackedFmu second = openFmu(fmu);
  EXPECT_EQ(second.dir, first.dir);
  EXPECT_TRUE(fs::exists(second.dir / "marker"));
  struct stat after;
  ASSERT_EQ(::lstat((second.dir / "resources" / "data.txt").c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_EQ(second.description.model_name, "Tiny");
  // Other bytes, another folder.
  write("data.txt", "other bytes");
  const UnpackedFmu other = openFmu(goodFmu("other.fmu"));
  EXPECT_NE(other.dir, first.dir);
  EXPECT_EQ(readFile(other.resources() / "data.txt"), "other bytes");
}

TEST_F(Archive, UnusedUnpackedFolderIsForgotten) {
  const fs::path root = cache_ / "fmu";
  const UnpackedFmu kept = openFmu(goodFmu());
  const fs::path old = root / std::string(64, 'a'), recent = root / std::string(64, 'b');
  const fs::path dead = root / ".unpack-0123456789abcdef-XXXXXX", other = root / "not-ours";
  for (const fs::path& d : {old, recent, dead, other}) fs::create_directories(d / "binaries");
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(old, now - std::chrono::hours(24 * 31));
  fs::last_write_time(recent, now - std::chrono::hours(24 * 29));
  fs::last_write_time(dead, now - std::chrono::hours(25));
  fs::last_write_time(other, now - std::chrono::hours(24 * 365));
  fs::last_write_time(kept.dir, now - std::chrono::hours(24 * 31));
  EXPECT_EQ(openFmu(goodFmu()).dir, kept.dir);  // reopening renews its time
  EXPECT_GT(fs::last_write_time(kept.dir), now - std::chrono::hours(1));
  write("data.txt", "new bytes");
  openFmu(goodFmu("new.fmu"));  // unpacking another one forgets what was not used for 30 days
  EXPECT_FALSE(fs::exists(old));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(recent));
  EXPECT_TRUE(fs::exists(other));  // not a name of ours
  EXPECT_TRUE(fs::exists(kept.dir));
}

TEST_F(Archive, MissingBinaryNamesTheFolder) {
  writeZip(dir_ / "nobin.fmu", {{"modelDescription.xml", dir_ / "modelDescription.xml"},
                                {"binaries/win64/tiny.dll", dir_ / "tiny.so"}});
  const UnpackedFmu u = openFmu(dir_ / "nobin.fmu");
  try {
    u.binary(u.description.co_simulation);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Fmu);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind((dir_ / "nobin.fmu").string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("binaries/x86_64-linux/tiny.so"), std::string::npos) << what;
    EXPECT_NE(what.find((u.dir / "binaries" / "x86_64-linux").string()), std::string::npos) << what;
    EXPECT_NE(what.find("win64"), std::string::npos) << what;
  }
  EXPECT_THROW(u.binary(u.description.model_exchange), Error);  // not present
}

TEST_F(Archive, HostileEntriesAreRefusedBeforeUnpacking) {
  const std::string md = kDescription;
  EXPECT_NE(openError(rawZip("slip.fmu", {{"modelDescription.xml", md}, {"../x", "evil"}})).find("'../x' has a '..' component"),
            std::string::npos);
  EXPECT_NE(openError(rawZip("slip2.fmu", {{"modelDescription.xml", md}, {"resources/../../x", "evil"}})).find("'..' component"),
            std::string::npos);
  EXPECT_NE(openError(rawZip("abs.fmu", {{"modelDescription.xml", md}, {"/tmp/abs", "evil"}})).find("'/tmp/abs' has an absolute path"),
            std::string::npos);
  EXPECT_NE(openError(rawZip("link.fmu", {{"modelDescription.xml", md}, {"resources/l", "/etc/passwd"}}, true)).find("symbolic link"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "x"));
  EXPECT_FALSE(fs::exists("/tmp/abs"));
  EXPECT_TRUE(cacheEmpty());
}

TEST_F(Archive, LimitsAreChecked) {
  const std::string md = kDescription;
  ArchiveLimits limits;
  limits.max_entries = 3;
  EXPECT_NE(openError(rawZip("many.fmu", {{"modelDescription.xml", md}, {"a", "1"}, {"b", "2"}, {"c", "3"}}), limits)
                .find("4 entries, more than the limit 3"), std::string::npos);
  limits = {};
  limits.max_total_bytes = 1000;
  EXPECT_NE(openError(rawZip("big.fmu", {{"modelDescription.xml", md}, {"resources/big", std::string(2000, 'z')}}), limits)
                .find("more than 1000 bytes uncompressed"), std::string::npos);
  limits = {};
  limits.max_model_description_bytes = 100;
  EXPECT_NE(openError(rawZip("bigmd.fmu", {{"modelDescription.xml", md}}), limits).find("modelDescription.xml is larger than the limit of 100"),
            std::string::npos);
  EXPECT_TRUE(cacheEmpty());
}

TEST_F(Archive, BadArchivesAreLocatedErrors) {
  EXPECT_NE(openError(write("junk.fmu", "this is not a zip file at all")).find("not a valid zip archive"), std::string::npos);
  EXPECT_NE(openError(dir_ / "absent.fmu").find("cannot open the FMU"), std::string::npos);
  EXPECT_NE(openError(dir_).find("not a regular file"), std::string::npos);
  EXPECT_NE(openError(rawZip("nomd.fmu", {{"binaries/x86_64-linux/tiny.so", "x"}})).find("no modelDescription.xml"), std::string::npos);
  // The same name twice: the same bytes are one file (the Reference FMUs' packer writes some
  // entries twice), different bytes are refused.
  EXPECT_NE(openError(rawZip("dup.fmu", {{"modelDescription.xml", kDescription}, {"resources/dup.txt", "1"}, {"resources/dup.txt", "2"}}, false, true))
                .find("two different entries named 'resources/dup.txt'"), std::string::npos);
  const UnpackedFmu twice = openFmu(rawZip("twice.fmu", {{"modelDescription.xml", kDescription}, {"resources/dup.txt", "1"}, {"resources/dup.txt", "1"}}, false, true));
  EXPECT_EQ(readFile(twice.dir / "resources" / "dup.txt"), "1");
  fs::remove_all(twice.dir);
  // A file where a later entry needs a folder: found while unpacking, the partial folder removed.
  EXPECT_NE(openError(rawZip("clash.fmu", {{"modelDescription.xml", kDescription}, {"a", "1"}, {"a/b", "2"}}))
                .find("'a/b' needs a folder where the archive has a file"), std::string::npos);
  // A zip whose central directory is cut off.
  const std::string whole = readFile(goodFmu());
  EXPECT_NE(openError(write("cut.fmu", whole.substr(0, whole.size() - 30))).find("not a valid zip archive"), std::string::npos);
  // Malformed XML: the message names the .fmu, modelDescription.xml and the line.
  const fs::path bad = rawZip("badxml.fmu", {{"modelDescription.xml", "<fmiModelDescription fmiVersion=\"3.0\"\n<oops"}});
  try {
    openFmu(bad);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Fmu);
    EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": modelDescription.xml:2: malformed XML", 0), 0u) << e.what();
  }
  EXPECT_TRUE(cacheEmpty());
}

TEST_F(Archive, CacheThatOthersCanWriteIsRefused) {
  // SUPERBLOCK_CACHE_DIR names it: an error, the user asked for that folder.
  fs::create_directories(cache_ / "fmu");
  ::chmod((cache_ / "fmu").c_str(), 0777);
  const fs::path fmu = goodFmu();
  try {
    openFmu(fmu);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("can be written by its group or others"), std::string::npos) << e.what();
  }
  // The user's cache (XDG_CACHE_HOME): a folder of this process instead, with a warning.
  ::unsetenv("SUPERBLOCK_CACHE_DIR");
  const fs::path xdg = dir_ / "xdg";
  fs::create_directories(xdg / "superblock" / "fmu");
  ::chmod((xdg / "superblock" / "fmu").c_str(), 0777);
  const char* old_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  const UnpackedFmu u = openFmu(fmu);
  if (old_xdg) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1); else ::unsetenv("XDG_CACHE_HOME");
  EXPECT_NE(u.cache_warning.find("not using the FMU cache"), std::string::npos) << u.cache_warning;
  EXPECT_FALSE(u.dir.string().rfind(xdg.string(), 0) == 0) << u.dir;
  EXPECT_TRUE(fs::is_empty(xdg / "superblock" / "fmu"));
  EXPECT_EQ(readFile(u.resources() / "data.txt"), "resource bytes");
}

TEST_F(Archive, CachedFolderThatOthersCanWriteIsNotUsed) {
  const fs::path fmu = goodFmu();
  const UnpackedFmu first = openFmu(fmu);
  ::chmod(first.dir.c_str(), 0777);
  std::ofstream(first.dir / "planted") << "x";
  const UnpackedFmu second = openFmu(fmu);
  EXPECT_NE(second.dir, first.dir);
  EXPECT_FALSE(fs::exists(second.dir / "planted"));
  EXPECT_NE(second.cache_warning.find("not using the unpacked FMU"), std::string::npos) << second.cache_warning;
  EXPECT_EQ(readFile(second.resources() / "data.txt"), "resource bytes");
}

TEST_F(Archive, WriteZipReplacesALinkNotItsTarget) {
  const fs::path victim = write("victim.txt", "keep me");
  const fs::path out = dir_ / "out.fmu";
  fs::create_symlink(victim, out);
  goodFmu("out.fmu");
  EXPECT_EQ(readFile(victim), "keep me");
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_EQ(openFmu(out).description.model_name, "Tiny");
}

TEST_F(Archive, WriteZipErrorsNameTheOutput) {
  const fs::path out = dir_ / "x.fmu";
  const auto error = [&](const std::vector<std::pair<std::string, fs::path>>& files, const fs::path& to) {
    try {
      writeZip(to, files);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Io);
      EXPECT_EQ(std::string(e.what()).rfind(to.string() + ": ", 0), 0u) << e.what();
      return e.message();
    }
    ADD_FAILURE() << "no error";
    return std::string();
  };
  EXPECT_NE(error({{"a", dir_ / "absent"}}, out).find("not a readable regular file"), std::string::npos);
  EXPECT_NE(error({{"../a", dir_ / "data.txt"}}, out).find("'..' component"), std::string::npos);
  EXPECT_NE(error({{"a", dir_ / "data.txt"}}, dir_ / "no" / "such" / "x.fmu").find("cannot create a temporary file"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

// Every built Reference FMU (when ../shared/reference-fmus is present) and the project's test
// FMUs open, and each interface they declare has its binary for this platform.
TEST(ArchiveFmus, ReferenceAndTestFmusOpen) {
  std::vector<fs::path> fmus;
  for (int fmi : {2, 3})
    for (const char* name : {"Lag", "LagCrash", "LagHang", "LagOnce"}) fmus.push_back(sbtest::fmus::testFmu(fmi, name));
  if (sbtest::fmus::referenceFmusPresent()) {
    for (int fmi : {2, 3})
      for (const char* model : {"BouncingBall", "Dahlquist", "Feedthrough", "Stair", "VanDerPol"})
        fmus.push_back(sbtest::fmus::referenceFmu(fmi, model));
    fmus.push_back(sbtest::fmus::referenceFmu(3, "Clocks"));
    fmus.push_back(sbtest::fmus::referenceFmu(3, "Roberts"));  // its packer writes some entries twice
  }
  const std::string cache = std::string(SUPERBLOCK_BINARY_DIR) + "/test-scratch/archive_fmus_cache";
  ::setenv("SUPERBLOCK_CACHE_DIR", cache.c_str(), 1);
  for (const fs::path& fmu : fmus) {
    SCOPED_TRACE(fmu.string());
    const UnpackedFmu u = openFmu(fmu);
    int interfaces = 0;
    for (const Interface* i : {&u.description.model_exchange, &u.description.co_simulation, &u.description.scheduled_execution}) {
      if (!i->present) continue;
      ++interfaces;
      EXPECT_TRUE(fs::is_regular_file(u.binary(*i)));
      EXPECT_EQ(u.binary(*i).filename(), fmu.stem().string() + ".so");
    }
    EXPECT_GE(interfaces, 1);
  }
  ::unsetenv("SUPERBLOCK_CACHE_DIR");
  if (!sbtest::fmus::referenceFmusPresent()) GTEST_SKIP() << sbtest::fmus::referenceFmusMissing() << " (the test FMUs were opened)";
}

}  // namespace
