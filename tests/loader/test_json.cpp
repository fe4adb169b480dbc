// Reading files: JSON syntax with line/column, missing files, duplicate keys, format, top keys.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "loader_blocks.hpp"

using namespace superblock;
using namespace loader_test;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(LoaderJson, SyntaxErrorReportsLineAndColumnOfTheOffendingCharacter) {
  const auto file = dataDir() / "syntax_error.json";
  // The parser stops at the '}' that follows the trailing comma.
  const std::string text = slurp(file);
  const std::size_t bad = text.find(",}") + 1;
  ASSERT_NE(bad, std::string::npos + 1);
  const std::size_t line = 1 + std::count(text.begin(), text.begin() + bad, '\n');
  const std::size_t column = bad - text.rfind('\n', bad);
  EXPECT_EQ(line, 6u);  // the fixture's second block
  Error e = errorOf([&] { loadDiagram(file, testRegistry()); }, ErrorCode::Json);
  EXPECT_EQ(e.where().file, file.string());
  EXPECT_NE(e.message().find("line " + std::to_string(line) + ", column " + std::to_string(column)),
            std::string::npos)
      << e.message();
}

TEST(LoaderJson, SyntaxErrorAtEndOfInput) {
  TempDir dir;
  dir.write("cut.json", "{\n  \"format\": \"superblock/1\",\n  \"blocks\": [\n");
  Error e = errorOf([&] { loadDiagram(dir.path() / "cut.json", testRegistry()); },
                        ErrorCode::Json);
  // Three full lines were read: the end of input is line 4, column 1.
  EXPECT_NE(e.message().find("line 4, column 1"), std::string::npos) << e.message();
}

TEST(LoaderJson, MissingTopFileIsIo) {
  const auto file = dataDir() / "there_is_no_such_diagram.json";
  Error e = errorOf([&] { loadDiagram(file, testRegistry()); }, ErrorCode::Io);
  EXPECT_EQ(e.where().file, file.string());
  EXPECT_NE(e.message().find("not found"), std::string::npos);
}

TEST(LoaderJson, DuplicateKeyIsReportedAtItsObject) {
  TempDir dir;
  dir.write("dup.json", R"({"format": "superblock/1", "blocks": [
      {"id": "g", "type": "Gain", "params": {"K": 1, "K": 2}}]})");
  Error e = errorOf([&] { loadDiagram(dir.path() / "dup.json", testRegistry()); },
                        ErrorCode::Json);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params");
  EXPECT_NE(e.message().find("'K'"), std::string::npos);
}

TEST(LoaderJson, FormatIsRequiredAndExact) {
  Error missing = errorOf([] { loadText(R"({"blocks": [{"id": "g", "type": "Sink"}]})"); },
                              ErrorCode::MissingKey);
  EXPECT_EQ(missing.where().file, "mem.json");
  EXPECT_NE(missing.message().find("superblock/1"), std::string::npos);
  Error wrong = errorOf(
      [] { loadText(R"({"format": "superblock/2", "blocks": [{"id": "g", "type": "Sink"}]})"); },
      ErrorCode::Format);
  EXPECT_EQ(wrong.where().pointer, "/format");
}

TEST(LoaderJson, UnknownTopLevelKeySuggestsTheRightOne) {
  Error e = errorOf(
      [] {
        loadText(R"({"format": "superblock/1", "blocks": [{"id": "g", "type": "Sink"}],
                     "conections": []})");
      },
      ErrorCode::UnknownKey);
  EXPECT_EQ(e.where().pointer, "/conections");
  EXPECT_NE(e.message().find("unknown key 'conections'; did you mean 'connections'?"),
            std::string::npos)
      << e.message();
}

TEST(LoaderJson, BlocksAreRequiredAndNonEmpty) {
  Error missing = errorOf([] { loadText(R"({"format": "superblock/1"})"); },
                              ErrorCode::MissingKey);
  EXPECT_NE(missing.message().find("blocks"), std::string::npos);
  Error empty = errorOf([] { loadText(R"({"format": "superblock/1", "blocks": []})"); },
                            ErrorCode::ParamValue);
  EXPECT_EQ(empty.where().pointer, "/blocks");
  errorOf([] { loadText(R"({"format": "superblock/1", "blocks": {}})"); }, ErrorCode::ParamKind);
}

TEST(LoaderJson, SchemaNameAndDescriptionAreAccepted) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  EXPECT_EQ(d.name, "second-order step response");
  EXPECT_EQ(d.file, dataDir() / "second_order.json");
  EXPECT_EQ(d.pointer, "");
  EXPECT_EQ(d.resolved.value("description", ""),
            "the example of the format documentation, with test block types");
  EXPECT_FALSE(d.resolved.contains("$schema"));
}

TEST(LoaderJson, NameDefaultsToTheFileStem) {
  DiagramNode d = loadText(R"({"format": "superblock/1", "blocks": [{"id": "g", "type": "Sink"}]})",
                           {}, "dir/my_plant.json");
  EXPECT_EQ(d.name, "my_plant");
}
