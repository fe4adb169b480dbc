// `superblock fmt`: one key order and layout; the shipped diagrams are kept formatted.
#include <gtest/gtest.h>

#include <algorithm>

#include "shipped_diagrams.hpp"
#include "cli_helpers.hpp"
#include "superblock/host/diagram_format.hpp"
#include "superblock/sdk/error.hpp"

using namespace authoring_test;
using nlohmann::json;

namespace {

std::string fmt(const std::string& text) { return superblock::formatDiagramText(text, "mem.json"); }

// Diagram-like JSON files of the tree beyond diagrams/: the loader's test data.
std::vector<std::filesystem::path> moreDiagrams() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(source("tests/loader/data")))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        !json::parse(readText(e.path()), nullptr, false).is_discarded())
      out.push_back(e.path());
  return out;
}

}  // namespace

TEST(Fmt, EveryShippedDiagramIsFormatted) {
  std::string files;
  for (const auto& d : shippedDiagrams()) {
    EXPECT_EQ(fmt(readText(d)), readText(d)) << d << " is not formatted: superblock fmt --in-place " << d;
    files += " " + d.string();
  }
  const auto out = sbtest::superblock("fmt --check" + files);
  EXPECT_EQ(out.exit_code, 0) << out.output;
}

TEST(Fmt, PreservesTheValueAndIsIdempotent) {
  auto files = shippedDiagrams();
  const auto more = moreDiagrams();
  files.insert(files.end(), more.begin(), more.end());
  ASSERT_GT(files.size(), 30u);
  for (const auto& f : files) {
    const std::string text = readText(f);
    const std::string once = fmt(text);
    EXPECT_EQ(json::parse(once), json::parse(text)) << f;  // same value (keys compared unordered)
    EXPECT_EQ(fmt(once), once) << f;
  }
}

TEST(Fmt, FixedKeyOrderThenUnknownKeysAlphabetically) {
  const std::string scrambled = R"({"log": ["g.y"], "zeta": 1, "blocks": [{"params": {"K": 2},
    "type": "Gain", "doc": "d", "id": "g", "sample_time": 0.1}], "alpha": true,
    "simulation": {"step": 0.01, "t_final": 1}, "variables": {"b": {"doc": "x", "value": 2}, "a": 1},
    "format": "superblock/1", "name": "n", "$schema": "s.json", "connections": []})";
  EXPECT_EQ(fmt(scrambled),
            "{\n"
            "  \"$schema\": \"s.json\",\n"
            "  \"format\": \"superblock/1\",\n"
            "  \"name\": \"n\",\n"
            "  \"variables\": {\n"
            "    \"b\": {\"value\": 2, \"doc\": \"x\"},\n"
            "    \"a\": 1\n"
            "  },\n"
            "  \"simulation\": {\"t_final\": 1, \"step\": 0.01},\n"
            "  \"blocks\": [\n"
            "    {\"id\": \"g\", \"type\": \"Gain\", \"sample_time\": 0.1, \"params\": {\"K\": 2}, \"doc\": \"d\"}\n"
            "  ],\n"
            "  \"connections\": [],\n"
            "  \"log\": [\n"
            "    \"g.y\"\n"
            "  ],\n"
            "  \"alpha\": true,\n"
            "  \"zeta\": 1\n"
            "}\n");
}

TEST(Fmt, LongValuesWrapAndMatricesTakeOneRowPerLine) {
  const std::string text = R"({"format": "superblock/1", "variables": {"A": [
    [0.00000000001, 0.00000000002, 0.00000000003, 0.00000000004, 0.00000000005, 0.00000000006],
    [0.00000000007, 0.00000000008, 0.00000000009, 0.00000000010, 0.00000000011, 0.00000000012],
    [0.00000000013, 0.00000000014, 0.00000000015, 0.00000000016, 0.00000000017, 0.00000000018]]},
    "blocks": [{"id": "c", "type": "Constant", "params": {"value": 1}}]})";
  const std::string out = fmt(text);
  std::size_t longest = 0, lines = 0, start = 0;
  for (std::size_t nl; (nl = out.find('\n', start)) != std::string::npos; start = nl + 1) {
    longest = std::max(longest, nl - start);
    ++lines;
  }
  EXPECT_LE(longest, 100u) << out;
  // Three rows on three lines: "A": [[row 0],\n [row 1],\n [row 2]]
  const auto a = out.find("\"A\": [[");
  ASSERT_NE(a, std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin() + static_cast<long>(a), out.begin() + static_cast<long>(out.find("]]", a)), '\n'), 2)
      << out;
}

TEST(Fmt, CheckAndInPlace) {
  const auto dir = sbtest::scratchDir("fmt_check");
  const auto file = dir / "messy.json";
  const std::string messy = R"({"blocks":[{"type":"Constant","id":"c","params":{"value":1}}],"format":"superblock/1"})";
  sbtest::writeText(file, messy);
  auto out = sbtest::superblock("fmt --check " + file.string());
  EXPECT_EQ(out.exit_code, 1) << out.output;
  EXPECT_NE(out.output.find("messy.json: not formatted"), std::string::npos) << out.output;
  EXPECT_EQ(readText(file), messy);  // --check changes nothing

  out = sbtest::superblock("fmt --in-place " + file.string());
  EXPECT_EQ(out.exit_code, 0) << out.output;
  EXPECT_EQ(json::parse(readText(file)), json::parse(messy));
  out = sbtest::superblock("fmt --check " + file.string());
  EXPECT_EQ(out.exit_code, 0) << out.output;
  out = sbtest::superblock("check " + file.string());
  EXPECT_EQ(out.exit_code, 0) << out.output;
}

TEST(Fmt, SyntaxErrorNamesFileLineAndColumn) {
  try {
    superblock::formatDiagramText("{\n  \"format\": \"superblock/1\",\n  \"blocks\": [,]\n}", "bad.json");
    FAIL() << "expected an error";
  } catch (const superblock::Error& e) {
    EXPECT_EQ(e.code(), superblock::ErrorCode::Json);
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(Fmt, NumbersKeepAShortReadableForm) {
  const std::string out = fmt(R"({"format": "superblock/1", "variables": {"a": 1e9, "b": 0.001, "c": 2.0,
    "d": 1e-6, "e": 123456.5, "f": -2.5e-7, "g": 3, "h": 1e6}, "blocks": []})");
  for (const char* expected : {"\"a\": 1e9", "\"b\": 0.001", "\"c\": 2.0", "\"d\": 1e-6",
                               "\"e\": 123456.5", "\"f\": -2.5e-7", "\"g\": 3", "\"h\": 1e6"})
    EXPECT_NE(out.find(expected), std::string::npos) << expected << "\n" << out;
  // Floats stay floats, integers integers.
  const auto v = json::parse(out)["variables"];
  EXPECT_TRUE(v["a"].is_number_float());
  EXPECT_TRUE(v["c"].is_number_float());
  EXPECT_TRUE(v["g"].is_number_integer());
  EXPECT_EQ(v["a"].get<double>(), 1e9);
  EXPECT_EQ(v["f"].get<double>(), -2.5e-7);
}
