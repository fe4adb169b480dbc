// The invalid-input corpus (tests/data/invalid/): every case goes through the CLI and must exit with
// the recorded code (2: invalid input) and a message that names the file, the JSON pointer or block
// path, and what was expected (the .expect file's "contains", checked verbatim), and quotes none of
// the .expect file's "absent" (file content beyond what locates the error).
// Cases made at build time (the bad FMUs, tests/fmi/fmus/bad_fmus.cpp) have their .expect here and
// their files in the build tree (SUPERBLOCK_GENERATED_INVALID_DIR); an .expect may name its case
// file ("case": path relative to the corpus folder) and what it needs ("requires": "FMU" for the FMU
// block, "fmu info" for the command): those run in their own test, skipped when not built.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(SUPERBLOCK_SOURCE_DIR) / "tests" / "data" / "invalid";
const fs::path kGenerated = SUPERBLOCK_GENERATED_INVALID_DIR;

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The case file of an .expect: its "case", else the file of the same stem and any extension but
// .expect; in the corpus folder, else among the generated cases.
fs::path caseFile(const fs::path& expect, const nlohmann::json& spec) {
  for (const fs::path& dir : {kCorpus, kGenerated}) {
    if (spec.contains("case")) {
      if (fs::exists(dir / spec["case"].get<std::string>())) return dir / spec["case"].get<std::string>();
      continue;
    }
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().stem() == expect.stem() && e.path().extension() != ".expect") return e.path();
  }
  return {};
}

std::string substitute(std::string s, const fs::path& file) {
  auto replace = [&s](const std::string& key, const std::string& value) {
    for (auto p = s.find(key); p != std::string::npos; p = s.find(key, p + value.size()))
      s.replace(p, key.size(), value);
  };
  replace("{file}", file.string());
  replace("{dir}", kCorpus.string());
  return s;
}

std::vector<fs::path> expectFiles() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.path().extension() == ".expect") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// A JSON pointer, a block path, a line and column (syntax errors), or, for errors about the
// document root (which has no pointer of its own), a missing top-level key or the root's type.
// In an FMU: an archive entry, or the archive as a whole ("x.fmu: ...").
bool isLocation(const std::string& s) {
  for (const char* prefix : {"/", "block '", "line ", "missing \"", "a diagram must be", "a sweep needs",
                             "archive entry '"})
    if (s.rfind(prefix, 0) == 0) return true;
  return s.find(".fmu: ") != std::string::npos;
}
bool isFileName(const std::string& s) {
  for (const char* ext : {".json", ".csv", ".txt", ".dat", ".fmu"})
    if (s.size() > std::string(ext).size() && s.compare(s.size() - std::string(ext).size(), std::string::npos, ext) == 0)
      return true;
  return false;
}

TEST(InvalidCorpus, HasAtLeastSixtyCases) { EXPECT_GE(expectFiles().size(), 60u); }

TEST(InvalidCorpus, EveryCaseFileHasAnExpectation) {
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    if (!e.is_regular_file() || e.path().extension() == ".expect") continue;
    fs::path expect = e.path();
    expect.replace_extension(".expect");
    EXPECT_TRUE(fs::exists(expect)) << e.path() << " has no .expect beside it";
  }
}

nlohmann::json readExpect(const fs::path& expect_path) {
  std::ifstream in(expect_path);
  return nlohmann::json::parse(in);
}

void checkCase(const fs::path& expect_path, const nlohmann::json& expect) {
  SCOPED_TRACE(expect_path.filename().string());
  const fs::path file = caseFile(expect_path, expect);
  ASSERT_FALSE(file.empty()) << "no case file for " << expect_path;

  // The convention: a file name, a location, and the expected text.
  const auto contains = expect.at("contains").get<std::vector<std::string>>();
  EXPECT_TRUE(std::any_of(contains.begin(), contains.end(), isFileName)) << "contains names no file";
  EXPECT_TRUE(std::any_of(contains.begin(), contains.end(), isLocation)) << "contains names no pointer or block";
  EXPECT_GE(contains.size(), 2u);
  if (expect.contains("schema")) EXPECT_TRUE(expect["schema"].is_boolean());

  std::string args;
  for (const auto& a : expect.at("args")) args += " " + shellQuote(substitute(a.get<std::string>(), file));
  const sbtest::Outcome out = sbtest::superblock(args);
  EXPECT_EQ(out.exit_code, expect.value("exit", 2)) << out.output;
  EXPECT_EQ(out.output.find("internal error"), std::string::npos) << out.output;
  for (const std::string& c : contains)
    EXPECT_NE(out.output.find(substitute(c, file)), std::string::npos)
        << "missing '" << c << "' in:\n" << out.output;
  // "absent": text of the input that the message must not quote (docs/reliability.md).
  for (const std::string& a : expect.value("absent", std::vector<std::string>{}))
    EXPECT_EQ(out.output.find(a), std::string::npos) << "'" << a << "' quoted in:\n" << out.output;
}

bool available(const std::string& requirement) {
  if (requirement == "FMU") return SUPERBLOCK_HAS_FMU_BLOCK;
  if (requirement == "fmu info") return SUPERBLOCK_HAS_FMU_INFO;
  ADD_FAILURE() << "unknown requirement '" << requirement << "'";
  return false;
}

TEST(InvalidCorpus, EveryCaseFailsWithAPreciseMessage) {
  for (const fs::path& expect_path : expectFiles()) {
    const nlohmann::json expect = readExpect(expect_path);
    if (!expect.contains("requires")) checkCase(expect_path, expect);
  }
}

// The bad FMUs: made at build time from the test FMU Lag; through `fmu info` and the FMU block.
TEST(InvalidCorpus, EveryFmuCaseFailsWithAPreciseMessage) {
  int ran = 0, skipped = 0;
  for (const fs::path& expect_path : expectFiles()) {
    const nlohmann::json expect = readExpect(expect_path);
    if (!expect.contains("requires")) continue;
    if (!available(expect["requires"].get<std::string>())) {
      ++skipped;
      continue;
    }
    checkCase(expect_path, expect);
    ++ran;
  }
  EXPECT_GE(ran + skipped, 8);
  if (skipped > 0)
    GTEST_SKIP() << skipped << " FMU cases skipped: the FMU block (plugins/fmi) or `fmu info` is not in this build";
}

}  // namespace
