// SuperBlocks: sub-diagram files and inline objects, params overriding variables, paths relative
// to the sub-diagram, recursion, error locations, deep nesting.
#include <gtest/gtest.h>

#include "loader_blocks.hpp"

using namespace superblock;
using namespace loader_test;

namespace {
std::string norm(const std::filesystem::path& p) { return p.lexically_normal().string(); }
}  // namespace

TEST(LoaderSuperBlock, SubDiagramFileIsLoadedWithItsParamsOverride) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  const BlockNode& ctrl = blockById(d, "ctrl");
  EXPECT_EQ(ctrl.type, "SuperBlock");
  EXPECT_EQ(*ctrl.sample_time, SampleTime::discrete(0.01));
  EXPECT_TRUE(ctrl.params.all().empty());
  ASSERT_TRUE(ctrl.sub);
  const DiagramNode& sub = *ctrl.sub;
  EXPECT_EQ(sub.name, "controller");
  EXPECT_EQ(sub.file, norm(dataDir() / "sub/ctrl.json"));
  EXPECT_EQ(sub.pointer, "");
  EXPECT_FALSE(sub.simulation);  // a sub-diagram's simulation section is ignored
  // k = 2*zeta evaluated in the parent (1.4), then k2 = 2*k in the sub-diagram.
  EXPECT_DOUBLE_EQ(sub.variables.at("k").number(0, 0), 1.4);
  EXPECT_DOUBLE_EQ(sub.variables.at("k2").number(0, 0), 2.8);
  const BlockNode& g = blockById(sub, "g");
  EXPECT_EQ(g.path, "ctrl/g");
  EXPECT_EQ(g.where.file, norm(dataDir() / "sub/ctrl.json"));
  EXPECT_EQ(g.where.pointer, "/blocks/0");
  EXPECT_EQ(g.where.block_path, "ctrl/g");
  EXPECT_DOUBLE_EQ(g.params.scalar("K"), 2.8);
}

TEST(LoaderSuperBlock, PathsResolveAgainstTheFileThatWroteThem) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  const DiagramNode& sub = *blockById(d, "ctrl").sub;
  // A string variable of the sub-diagram, and a literal in it: relative to data/sub/.
  EXPECT_EQ(blockById(sub, "lookup").params.string("file"), norm(dataDir() / "sub/tables/gains.csv"));
  EXPECT_EQ(blockById(sub, "lookup").params.string("method"), "nearest");
  EXPECT_EQ(blockById(sub, "local").params.string("file"), norm(dataDir() / "sub/local.csv"));
  // The top diagram's string variable: relative to data/.
  EXPECT_EQ(blockById(d, "table").params.string("file"), norm(dataDir() / "data/cmd.csv"));
}

TEST(LoaderSuperBlock, StringParamsOverrideWithTheParentsDirectory) {
  TempDir dir;
  dir.write("sub/ctrl.json", R"({"format": "superblock/1", "variables": {"table": "default.csv"},
      "blocks": [{"id": "t", "type": "Table", "params": {"file": "table"}}]})");
  dir.write("top.json", R"({"format": "superblock/1", "variables": {"gains": "data/gains.csv"},
      "blocks": [{"id": "a", "type": "SuperBlock", "diagram": "sub/ctrl.json",
                  "params": {"table": "mine.csv"}},
                 {"id": "b", "type": "SuperBlock", "diagram": "sub/ctrl.json",
                  "params": {"table": "gains"}},
                 {"id": "c", "type": "SuperBlock", "diagram": "sub/ctrl.json"}]})");
  DiagramNode d = loadDiagram(dir.path() / "top.json", testRegistry());
  const auto file = [&](const char* id) {
    return blockById(*blockById(d, id).sub, "t").params.string("file");
  };
  EXPECT_EQ(file("a"), norm(dir.path() / "mine.csv"));        // literal written in top.json
  EXPECT_EQ(file("b"), norm(dir.path() / "data/gains.csv"));  // top's string variable
  EXPECT_EQ(file("c"), norm(dir.path() / "sub/default.csv")); // the sub-diagram's own default
}

TEST(LoaderSuperBlock, ParamsMustNameSubDiagramVariables) {
  const std::string text = R"({"format": "superblock/1", "blocks": [{"id": "ctrl", "type": "SuperBlock",
      "params": {"gian": 2},
      "diagram": {"format": "superblock/1", "variables": {"gain": 1},
                  "blocks": [{"id": "g", "type": "Gain", "params": {"K": "gain"}}]}}]})";
  Error e = errorOf([&] { loadText(text); }, ErrorCode::UnknownKey);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/gian");
  EXPECT_EQ(e.where().block_path, "ctrl");
  EXPECT_NE(e.message().find("did you mean 'gain'?"), std::string::npos) << e.message();
}

TEST(LoaderSuperBlock, InlineDiagramIsLocatedInTheIncludingFile) {
  const std::string text = R"({"format": "superblock/1", "variables": {"g0": 3},
    "blocks": [{"id": "ctrl", "type": "SuperBlock", "params": {"gain": "g0 + 1"},
      "diagram": {"format": "superblock/1", "variables": {"gain": 1},
                  "blocks": [{"id": "g", "type": "Gain", "params": {"K": "2*gain"}},
                             {"id": "h", "type": "Gain", "params": {"K": "nope"}}]}}]})";
  Error e = errorOf([&] { loadText(text, {}, "dir/top.json"); }, ErrorCode::UnknownVariable);
  EXPECT_EQ(e.where().file, "dir/top.json");
  EXPECT_EQ(e.where().pointer, "/blocks/0/diagram/blocks/1/params/K");
  EXPECT_EQ(e.where().block_path, "ctrl/h");

  DiagramNode d = loadText(
      R"({"format": "superblock/1", "variables": {"g0": 3},
          "blocks": [{"id": "ctrl", "type": "SuperBlock", "params": {"gain": "g0 + 1"},
            "diagram": {"format": "superblock/1", "variables": {"gain": 1},
                        "blocks": [{"id": "g", "type": "Gain", "params": {"K": "2*gain"}}]}}]})",
      {}, "dir/top.json");
  const DiagramNode& sub = *d.blocks[0].sub;
  EXPECT_EQ(sub.file, "dir/top.json");
  EXPECT_EQ(sub.pointer, "/blocks/0/diagram");
  EXPECT_EQ(sub.name, "ctrl");
  EXPECT_DOUBLE_EQ(sub.blocks[0].params.scalar("K"), 8.0);
  EXPECT_EQ(sub.blocks[0].where.pointer, "/blocks/0/diagram/blocks/0");
}

TEST(LoaderSuperBlock, InlineDiagramNeedsItsFormat) {
  Error e = errorOf([] {
    loadText(R"({"format": "superblock/1", "blocks": [{"id": "ctrl", "type": "SuperBlock",
      "diagram": {"blocks": [{"id": "g", "type": "Sink"}]}}]})");
  }, ErrorCode::MissingKey);
  EXPECT_EQ(e.where().pointer, "/blocks/0/diagram");
  errorOf([] {
    loadText(R"({"format": "superblock/1", "blocks": [{"id": "ctrl", "type": "SuperBlock"}]})");
  }, ErrorCode::MissingKey);
  errorOf([] {
    loadText(R"({"format": "superblock/1", "blocks": [{"id": "ctrl", "type": "SuperBlock", "diagram": 5}]})");
  }, ErrorCode::ParamKind);
}

TEST(LoaderSuperBlock, RecursiveIncludeListsTheChain) {
  const auto a = dataDir() / "recursive_a.json";
  Error e = errorOf([&] { loadDiagram(a, testRegistry()); }, ErrorCode::Include);
  const std::string chain =
      a.string() + " -> " + norm(dataDir() / "recursive_b.json") + " -> " + norm(a);
  EXPECT_NE(e.message().find(chain), std::string::npos) << e.message();
  EXPECT_EQ(e.where().file, norm(dataDir() / "recursive_b.json"));
  EXPECT_EQ(e.where().pointer, "/blocks/1/diagram");
  EXPECT_EQ(e.where().block_path, "b/a");
}

TEST(LoaderSuperBlock, MissingSubFileNamesFileAndPointer) {
  const auto top = dataDir() / "missing_sub.json";
  Error e = errorOf([&] { loadDiagram(top, testRegistry()); }, ErrorCode::Include);
  EXPECT_EQ(e.where().file, top.string());
  EXPECT_EQ(e.where().pointer, "/blocks/1/diagram");
  EXPECT_NE(e.message().find(norm(dataDir() / "no_such_controller.json")), std::string::npos)
      << e.message();
}

TEST(LoaderSuperBlock, ErrorsInsideASubFileNameThatFile) {
  Error e = errorOf([] { loadDiagram(dataDir() / "includes_bad_param.json", testRegistry()); },
                        ErrorCode::UnknownVariable);
  EXPECT_EQ(e.where().file, norm(dataDir() / "sub/bad_param.json"));
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/K");
  EXPECT_EQ(e.where().block_path, "inner/g");
  Error f = errorOf([] { loadDiagram(dataDir() / "includes_no_format.json", testRegistry()); },
                        ErrorCode::MissingKey);
  EXPECT_EQ(f.where().file, norm(dataDir() / "sub/no_format.json"));
  EXPECT_EQ(f.where().block_path, "inner");

  TempDir dir;
  dir.write("broken.json", "{\"format\": \"superblock/1\",\n \"blocks\": [}\n");
  dir.write("top.json", R"({"format": "superblock/1", "blocks": [{"id": "s", "type": "SuperBlock", "diagram": "broken.json"}]})");
  Error j = errorOf([&] { loadDiagram(dir.path() / "top.json", testRegistry()); }, ErrorCode::Json);
  EXPECT_EQ(j.where().file, norm(dir.path() / "broken.json"));
  EXPECT_NE(j.message().find("line 2, column 13"), std::string::npos) << j.message();
}

TEST(LoaderSuperBlock, FiftyNestedInlineLevelsLoad) {
  // Each level passes depth + 1 to the next: the innermost gain sees the nesting depth.
  constexpr int kLevels = 50;
  nlohmann::json inner = {{"format", "superblock/1"},
                          {"variables", {{"depth", 0}}},
                          {"blocks", {{{"id", "g"}, {"type", "Gain"}, {"params", {{"K", "depth"}}}}}}};
  for (int i = 0; i < kLevels; ++i) {
    nlohmann::json level = {{"format", "superblock/1"},
                            {"variables", {{"depth", 0}}},
                            {"blocks", {{{"id", "s"}, {"type", "SuperBlock"},
                                         {"params", {{"depth", "depth + 1"}}},
                                         {"diagram", inner}}}}};
    inner = std::move(level);
  }
  DiagramNode d = loadDiagram(inner, "deep.json", testRegistry());
  const DiagramNode* node = &d;
  std::string path;
  for (int i = 0; i < kLevels; ++i) {
    ASSERT_EQ(node->blocks.size(), 1u);
    ASSERT_TRUE(node->blocks[0].sub) << "level " << i;
    path += (path.empty() ? "" : "/") + std::string("s");
    EXPECT_EQ(node->blocks[0].path, path);
    node = node->blocks[0].sub.get();
  }
  const BlockNode& g = node->blocks.at(0);
  EXPECT_EQ(g.path, path + "/g");
  EXPECT_DOUBLE_EQ(g.params.scalar("K"), kLevels);
  std::string pointer;
  for (int i = 0; i < kLevels; ++i) pointer += "/blocks/0/diagram";
  EXPECT_EQ(g.where.pointer, pointer + "/blocks/0");
  EXPECT_EQ(g.where.file, "deep.json");
}
