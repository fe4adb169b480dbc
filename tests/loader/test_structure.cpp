// Blocks, ids, types, connections, log entries and the resolved document.
#include <gtest/gtest.h>

#include "loader_blocks.hpp"

using namespace superblock;
using namespace loader_test;

namespace {
std::string blocks(const std::string& list, const std::string& extra = "") {
  return R"({"format": "superblock/1", "blocks": [)" + list + "]" + extra + "}";
}
}  // namespace

TEST(LoaderBlocks, DuplicateIdNamesTheFirstDefinition) {
  Error e = errorOf([] {
    loadText(blocks(R"({"id": "g", "type": "Sink"}, {"id": "h", "type": "Sink"}, {"id": "g", "type": "Sink"})"));
  }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().pointer, "/blocks/2/id");
  EXPECT_NE(e.message().find("duplicate block id 'g' (first defined at /blocks/0)"), std::string::npos)
      << e.message();
}

TEST(LoaderBlocks, IdSyntaxAndRequiredKeys) {
  Error dot = errorOf([] { loadText(blocks(R"({"id": "a.b", "type": "Sink"})")); },
                          ErrorCode::ParamValue);
  EXPECT_EQ(dot.where().pointer, "/blocks/0/id");
  errorOf([] { loadText(blocks(R"({"id": "9a", "type": "Sink"})")); }, ErrorCode::ParamValue);
  EXPECT_NO_THROW(loadText(blocks(R"({"id": "_a-9", "type": "Sink"})")));
  errorOf([] { loadText(blocks(R"({"type": "Sink"})")); }, ErrorCode::MissingKey);
  errorOf([] { loadText(blocks(R"({"id": "g"})")); }, ErrorCode::MissingKey);
  errorOf([] { loadText(blocks(R"({"id": 3, "type": "Sink"})")); }, ErrorCode::ParamKind);
  Error key = errorOf([] { loadText(blocks(R"({"id": "g", "type": "Sink", "parms": {}})")); },
                          ErrorCode::UnknownKey);
  EXPECT_EQ(key.where().pointer, "/blocks/0/parms");
  EXPECT_NE(key.message().find("did you mean 'params'?"), std::string::npos);
  Error diagram = errorOf(
      [] { loadText(blocks(R"({"id": "g", "type": "Sink", "diagram": "x.json"})")); },
      ErrorCode::UnknownKey);
  EXPECT_EQ(diagram.where().pointer, "/blocks/0/diagram");
}

TEST(LoaderBlocks, UnknownTypeSuggestsARegisteredOne) {
  Error e = errorOf([] { loadText(blocks(R"({"id": "g", "type": "Gian", "params": {"K": 1}})")); },
                        ErrorCode::UnknownBlockType);
  EXPECT_EQ(e.where().pointer, "/blocks/0/type");
  EXPECT_EQ(e.where().block_path, "g");
  EXPECT_NE(e.message().find("did you mean 'Gain'?"), std::string::npos) << e.message();
}

TEST(LoaderBlocks, NodesCarryIdTypePathAndLocation) {
  DiagramNode d = loadText(blocks(R"({"id": "s", "type": "Sink"}, {"id": "g", "type": "Gain",
                                      "params": {"K": 2}, "doc": "a gain"})"));
  ASSERT_EQ(d.blocks.size(), 2u);
  const BlockNode& g = d.blocks[1];
  EXPECT_EQ(g.id, "g");
  EXPECT_EQ(g.type, "Gain");
  EXPECT_EQ(g.path, "g");
  EXPECT_EQ(g.where.file, "mem.json");
  EXPECT_EQ(g.where.pointer, "/blocks/1");
  EXPECT_EQ(g.where.block_path, "g");
  EXPECT_FALSE(g.sub);
  EXPECT_DOUBLE_EQ(g.params.scalar("K"), 2.0);
}

TEST(LoaderConnections, SyntaxIsCheckedAndLocated) {
  DiagramNode d = loadText(blocks(R"({"id": "a", "type": "Sink"}, {"id": "b", "type": "Sink"})",
                                  R"(, "connections": [["a.y", "b.u"], ["b.y2", "a.u_1"]])"));
  ASSERT_EQ(d.connections.size(), 2u);
  EXPECT_EQ(d.connections[1].from, "b.y2");
  EXPECT_EQ(d.connections[1].to, "a.u_1");
  EXPECT_EQ(d.connections[1].where.pointer, "/connections/1");
  EXPECT_EQ(d.connections[1].where.file, "mem.json");

  const auto conn = [](const std::string& c) {
    return [c] { loadText(blocks(R"({"id": "a", "type": "Sink"})", R"(, "connections": [)" + c + "]")); };
  };
  Error deep = errorOf(conn(R"(["a.y", "ctrl.k1.u"])"), ErrorCode::Connection);
  EXPECT_EQ(deep.where().pointer, "/connections/0/1");
  errorOf(conn(R"(["a.y"])"), ErrorCode::Connection);
  errorOf(conn(R"(["a.y", "b.u", "c.u"])"), ErrorCode::Connection);
  errorOf(conn(R"(["ay", "b.u"])"), ErrorCode::Connection);
  errorOf(conn(R"([".y", "b.u"])"), ErrorCode::Connection);
  errorOf(conn(R"(["a.", "b.u"])"), ErrorCode::Connection);
  errorOf(conn(R"([1, "b.u"])"), ErrorCode::Connection);
}

TEST(LoaderLog, StringAndObjectEntries) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  ASSERT_EQ(d.logs.size(), 3u);
  EXPECT_EQ(d.logs[0].signal, "plant.y");
  EXPECT_EQ(d.logs[0].name, "plant.y");
  EXPECT_EQ(d.logs[1].signal, "cmd.y");
  EXPECT_EQ(d.logs[1].name, "command");
  EXPECT_EQ(d.logs[1].group, "inputs");
  EXPECT_EQ(d.logs[1].where.pointer, "/log/1");
  EXPECT_EQ(d.logs[2].signal, "ctrl.g.y");  // descends into the superblock

  const auto log = [](const std::string& l) {
    return [l] { loadText(blocks(R"({"id": "a", "type": "Sink"})", R"(, "log": [)" + l + "]")); };
  };
  errorOf(log(R"("a")"), ErrorCode::Connection);
  errorOf(log(R"("a..y")"), ErrorCode::Connection);
  Error missing = errorOf(log(R"({"name": "x"})"), ErrorCode::MissingKey);
  EXPECT_EQ(missing.where().pointer, "/log/0");
  Error key = errorOf(log(R"({"signal": "a.y", "grup": "g"})"), ErrorCode::UnknownKey);
  EXPECT_NE(key.message().find("did you mean 'group'?"), std::string::npos);
  errorOf(log("3"), ErrorCode::ParamKind);
}

TEST(LoaderResolved, ContainsEvaluatedNumbersAndInlinedSubDiagrams) {
  DiagramNode d = loadDiagram(dataDir() / "second_order.json", testRegistry());
  const nlohmann::json& r = d.resolved;
  EXPECT_EQ(r["format"], "superblock/1");
  EXPECT_DOUBLE_EQ(r["variables"]["wn"].get<double>(), 4.0);
  // A variable that declares a unit keeps it: {"value", "unit"}, as a diagram may write it.
  EXPECT_DOUBLE_EQ(r["variables"]["wn2"]["value"].get<double>(), 16.0);
  EXPECT_EQ(r["variables"]["wn2"]["unit"], "rad^2/s^2");
  EXPECT_EQ(r["variables"]["command_file"], "data/cmd.csv");
  const nlohmann::json& plant = r["blocks"][1];
  ASSERT_EQ(plant["id"], "plant");
  EXPECT_DOUBLE_EQ(plant["params"]["den"][1].get<double>(), 5.6);
  EXPECT_DOUBLE_EQ(plant["params"]["num"][0].get<double>(), 16.0);
  // Defaults are recorded too: what the run used.
  EXPECT_DOUBLE_EQ(r["blocks"][0]["params"]["before"].get<double>(), 0.0);
  const nlohmann::json& ctrl = r["blocks"][3];
  EXPECT_DOUBLE_EQ(ctrl["sample_time"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(ctrl["params"]["k"].get<double>(), 1.4);
  ASSERT_TRUE(ctrl["diagram"].is_object());
  EXPECT_DOUBLE_EQ(ctrl["diagram"]["variables"]["k2"].get<double>(), 2.8);
  EXPECT_DOUBLE_EQ(ctrl["diagram"]["blocks"][0]["params"]["K"].get<double>(), 2.8);
  EXPECT_FALSE(ctrl["diagram"].contains("simulation"));
  EXPECT_DOUBLE_EQ(r["simulation"]["t_final"].get<double>(), 5.0);
  EXPECT_EQ(r["connections"], nlohmann::json::parse(R"([["cmd.y", "plant.u"]])"));
  // Loading the resolved document again gives the same document: it is self-contained.
  DiagramNode again = loadDiagram(r, dataDir() / "resolved.json", testRegistry());
  EXPECT_EQ(again.resolved, r);
}
