// "extends": a diagram that is another diagram with some variables and simulation keys overridden
// (how the thesis scenarios are written).
#include <gtest/gtest.h>

#include "loader_blocks.hpp"

namespace {

using loader_test::errorOf;
using loader_test::TempDir;
using superblock::ErrorCode;

const char* kBase = R"({"format": "superblock/1", "name": "base",
  "variables": {"k": 2.0, "k2": {"expr": "2*k"}, "file": "data/table.csv"},
  "simulation": {"t_final": 5.0, "step": 0.01},
  "blocks": [{"id": "g", "type": "Gain", "params": {"K": "k2"}},
             {"id": "t", "type": "Table", "params": {"file": "file"}}]})";

TEST(Extends, OverridesVariablesAndSimulationOfTheBase) {
  TempDir dir;
  dir.write("base/closed_loop.json", kBase);
  dir.write("scenarios/fast.json", R"({"format": "superblock/1", "extends": "../base/closed_loop.json",
    "name": "fast", "variables": {"k": 5.0, "file": "mine.csv"}, "simulation": {"t_final": 1.0}})");
  const auto d = superblock::loadDiagram(dir.path() / "scenarios/fast.json", loader_test::testRegistry());
  EXPECT_EQ(d.name, "fast");
  ASSERT_TRUE(d.simulation);
  EXPECT_DOUBLE_EQ(d.simulation->t_final, 1.0);
  EXPECT_DOUBLE_EQ(d.simulation->step, 0.01);  // kept from the base
  // The override reaches the variables computed from it.
  EXPECT_DOUBLE_EQ(loader_test::blockById(d, "g").params.scalar("K"), 10.0);
  // A path written in the extending file resolves against that file, one in the base against the base.
  EXPECT_EQ(std::filesystem::path(loader_test::blockById(d, "t").params.string("file")).lexically_normal(),
            (dir.path() / "scenarios/mine.csv").lexically_normal());
  EXPECT_EQ(d.resolved["extended_by"].size(), 1u);
}

TEST(Extends, BasePathsStayRelativeToTheBase) {
  TempDir dir;
  dir.write("base/closed_loop.json", kBase);
  dir.write("scenarios/plain.json", R"({"format": "superblock/1", "extends": "../base/closed_loop.json"})");
  const auto d = superblock::loadDiagram(dir.path() / "scenarios/plain.json", loader_test::testRegistry());
  EXPECT_EQ(std::filesystem::path(loader_test::blockById(d, "t").params.string("file")).lexically_normal(),
            (dir.path() / "base/data/table.csv").lexically_normal());
  EXPECT_DOUBLE_EQ(loader_test::blockById(d, "g").params.scalar("K"), 4.0);
}

TEST(Extends, SetWinsOverTheExtendingFile) {
  TempDir dir;
  dir.write("base.json", kBase);
  dir.write("s.json", R"({"format": "superblock/1", "extends": "base.json", "variables": {"k": 5.0}})");
  superblock::LoadOptions o;
  o.set["k"] = "7";
  const auto d = superblock::loadDiagram(dir.path() / "s.json", loader_test::testRegistry(), o);
  EXPECT_DOUBLE_EQ(loader_test::blockById(d, "g").params.scalar("K"), 14.0);
}

TEST(Extends, UnknownVariableNamesTheExtendingFileAndSuggests) {
  TempDir dir;
  dir.write("base.json", kBase);
  dir.write("s.json", R"({"format": "superblock/1", "extends": "base.json", "variables": {"kk": 5.0}})");
  const auto e = errorOf(
      [&] { superblock::loadDiagram(dir.path() / "s.json", loader_test::testRegistry()); },
      ErrorCode::UnknownVariable);
  EXPECT_NE(e.where().file.find("s.json"), std::string::npos) << e.what();
  EXPECT_EQ(e.where().pointer, "/variables/kk");
  EXPECT_NE(std::string(e.what()).find("did you mean 'k'"), std::string::npos) << e.what();
}

TEST(Extends, BlocksAreNotAllowedBesideExtends) {
  TempDir dir;
  dir.write("base.json", kBase);
  dir.write("s.json", R"({"format": "superblock/1", "extends": "base.json", "blocks": []})");
  errorOf([&] { superblock::loadDiagram(dir.path() / "s.json", loader_test::testRegistry()); },
              ErrorCode::UnknownKey);
}

TEST(Extends, MissingAndCircularBasesAreIncludeErrors) {
  TempDir dir;
  dir.write("a.json", R"({"format": "superblock/1", "extends": "b.json"})");
  dir.write("b.json", R"({"format": "superblock/1", "extends": "a.json"})");
  dir.write("m.json", R"({"format": "superblock/1", "extends": "nope.json"})");
  auto e = errorOf([&] { superblock::loadDiagram(dir.path() / "a.json", loader_test::testRegistry()); },
                       ErrorCode::Include);
  EXPECT_EQ(e.where().pointer, "/extends");
  e = errorOf([&] { superblock::loadDiagram(dir.path() / "m.json", loader_test::testRegistry()); },
                  ErrorCode::Include);
  EXPECT_NE(std::string(e.what()).find("nope.json"), std::string::npos) << e.what();
}

}  // namespace
