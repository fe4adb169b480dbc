// The sweep cases of the invalid-input corpus (tests/data/invalid/sweep_*.json + .expect): each
// is refused with exit code 2 and a message naming the file, the JSON pointer and what was
// expected. (The corpus convention is in COMMON.md; other areas add their own cases.)
#include <gtest/gtest.h>

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace sbtest;

namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string substitute(std::string s, const std::string& key, const std::string& value) {
  for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

}  // namespace

TEST(InvalidSweeps, EveryCaseIsRefusedWithFilePointerAndExpectation) {
  const fs::path corpus = fs::path(SUPERBLOCK_SOURCE_DIR) / "tests" / "data" / "invalid";
  std::size_t cases = 0;
  for (const auto& e : fs::directory_iterator(corpus)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("sweep_", 0) != 0 || e.path().extension() != ".expect") continue;
    SCOPED_TRACE(name);
    ++cases;
    const nlohmann::json expect = readJson(e.path());
    fs::path file = e.path();
    file.replace_extension(".json");
    ASSERT_TRUE(fs::exists(file));
    std::string args;
    for (const auto& a : expect["args"])
      args += " " + quote(substitute(substitute(a.get<std::string>(), "{file}", file.string()), "{dir}", corpus.string()));
    const Outcome o = sbtest::superblock(args.substr(1));
    EXPECT_EQ(o.exit_code, expect["exit"].get<int>()) << o.output;
    for (const auto& c : expect["contains"])
      EXPECT_NE(o.output.find(c.get<std::string>()), std::string::npos) << "missing: " << c << "\n" << o.output;
    EXPECT_EQ(o.output.find("internal error"), std::string::npos) << o.output;
  }
  EXPECT_GE(cases, 30u);
}
