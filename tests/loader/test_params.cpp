// Block parameters of every kind, defaults, sample times, and the Params accessors.
#include <numbers>

#include <gtest/gtest.h>

#include "loader_blocks.hpp"

using namespace superblock;
using namespace loader_test;

namespace {
std::string oneBlock(const std::string& block, const std::string& variables = "{}") {
  return R"({"format": "superblock/1", "variables": )" + variables + R"(, "blocks": [)" + block + "]}";
}
Params kinds(const std::string& params, const std::string& variables = "{}") {
  DiagramNode d = loadText(oneBlock(R"({"id": "k", "type": "Kinds", "params": )" + params + "}", variables));
  return d.blocks.at(0).params;
}
}  // namespace

TEST(LoaderParams, UnknownParameterSuggestsTheDeclaredOne) {
  Error e = errorOf([] {
    loadText(R"({"format": "superblock/1", "blocks": [{"id": "s", "type": "Sink"},
                {"id": "g", "type": "Gain", "params": {"Gian": 2}}]})");
  }, ErrorCode::UnknownKey);
  EXPECT_EQ(e.where().pointer, "/blocks/1/params/Gian");
  EXPECT_EQ(e.where().block_path, "g");
  EXPECT_NE(e.message().find("unknown parameter 'Gian' of Gain; did you mean 'K'?"), std::string::npos)
      << e.message();
}

TEST(LoaderParams, MissingRequiredParameter) {
  Error e = errorOf([] { loadText(oneBlock(R"({"id": "g", "type": "Gain"})")); },
                        ErrorCode::MissingKey);
  EXPECT_EQ(e.where().pointer, "/blocks/0");
  EXPECT_NE(e.message().find("'K' of Gain"), std::string::npos);
}

TEST(LoaderParams, DefaultsAreEvaluatedAndMarked) {
  Params p = kinds("{}");
  EXPECT_DOUBLE_EQ(p.scalar("s"), 1.5);
  EXPECT_EQ(p.integer("n"), 3);
  EXPECT_FALSE(p.boolean("b"));
  EXPECT_EQ(p.vector("v"), Eigen::Vector2d(1, 2));
  EXPECT_EQ(p.matrix("m"), Eigen::Matrix2d::Identity());
  EXPECT_EQ(p.string("str"), "abc");
  EXPECT_EQ(p.string("p"), "default.csv");  // relative to the diagram's (empty) directory
  EXPECT_TRUE(p.has("n"));
  EXPECT_FALSE(p.given("n"));
  EXPECT_EQ(p.value("n").where.pointer, "/blocks/0/params");
  EXPECT_FALSE(p.has("nope"));
  Params g = kinds(R"({"n": "2*3"})");
  EXPECT_TRUE(g.given("n"));
  EXPECT_EQ(g.integer("n"), 6);
  EXPECT_EQ(g.value("n").where.pointer, "/blocks/0/params/n");
  EXPECT_EQ(g.value("n").where.file, "mem.json");
}

TEST(LoaderParams, IntegerMustBeIntegral) {
  Error e = errorOf([] { kinds(R"({"n": 2.5})"); }, ErrorCode::ParamKind);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/n");
  EXPECT_NE(e.message().find("integer"), std::string::npos);
}

TEST(LoaderParams, BooleanFromLiteralNumberOrExpression) {
  EXPECT_TRUE(kinds(R"({"b": true})").boolean("b"));
  EXPECT_FALSE(kinds(R"({"b": 0})").boolean("b"));
  EXPECT_TRUE(kinds(R"({"b": "x > 1"})", R"({"x": 2})").boolean("b"));
  EXPECT_FALSE(kinds(R"({"b": "x > 1"})", R"({"x": 0.5})").boolean("b"));
  errorOf([] { kinds(R"({"s": true})"); }, ErrorCode::ParamKind);
}

TEST(LoaderParams, VectorShapes) {
  EXPECT_EQ(kinds(R"({"v": 4})").vector("v"), Eigen::VectorXd::Constant(1, 4.0));
  EXPECT_EQ(kinds(R"({"v": [[1], [2], [3]]})").vector("v"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(kinds(R"({"v": [[1, 2, 3]]})").vector("v"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(kinds(R"({"v": []})").vector("v").size(), 0);
  Error e = errorOf([] { kinds(R"({"v": [[1, 2], [3, 4]]})"); }, ErrorCode::ParamKind);
  EXPECT_NE(e.message().find("2x2 matrix"), std::string::npos) << e.message();
  Error mixed = errorOf([] { kinds(R"({"v": [[1], 2]})"); }, ErrorCode::ParamKind);
  EXPECT_EQ(mixed.where().pointer, "/blocks/0/params/v/1");
  Error el = errorOf([] { kinds(R"({"v": [1, "q"]})"); }, ErrorCode::UnknownVariable);
  EXPECT_EQ(el.where().pointer, "/blocks/0/params/v/1");
}

TEST(LoaderParams, MatrixShapes) {
  const Eigen::MatrixXd row = kinds(R"({"m": [1, 2, 3]})").matrix("m");
  EXPECT_EQ(row.rows(), 1);
  EXPECT_EQ(row.cols(), 3);
  EXPECT_DOUBLE_EQ(row(0, 2), 3.0);
  const Eigen::MatrixXd one = kinds(R"({"m": "2*pi"})").matrix("m");
  ASSERT_EQ(one.size(), 1);
  EXPECT_DOUBLE_EQ(one(0, 0), 2 * std::numbers::pi);
  const Eigen::MatrixXd m = kinds(R"({"m": [[1, 2], [3, "x"]]})", R"({"x": 7})").matrix("m");
  EXPECT_DOUBLE_EQ(m(1, 1), 7.0);
  EXPECT_DOUBLE_EQ(m(0, 1), 2.0);
  Error e = errorOf([] { kinds(R"({"m": [[1, 2], [3]]})"); }, ErrorCode::ParamKind);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/m/1");
  EXPECT_NE(e.message().find("row 1"), std::string::npos) << e.message();
}

TEST(LoaderParams, StringChoicesAndStringVariables) {
  Error e = errorOf([] {
    loadText(oneBlock(R"({"id": "t", "type": "Table", "params": {"file": "x.csv", "method": "lnear"}})"));
  }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/method");
  EXPECT_NE(e.message().find("did you mean 'linear'?"), std::string::npos) << e.message();
  EXPECT_EQ(kinds(R"({"str": "name"})", R"({"name": "from the variable"})").string("str"),
            "from the variable");
  EXPECT_EQ(kinds(R"({"str": "name"})").string("str"), "name");
  errorOf([] { kinds(R"({"str": 3})"); }, ErrorCode::ParamKind);
  // A numeric parameter cannot take a string variable.
  errorOf([] { kinds(R"({"s": "name"})", R"({"name": "text"})"); }, ErrorCode::ParamKind);
}

TEST(LoaderParams, PathIsRelativeToTheFileThatWroteIt) {
  DiagramNode d = loadText(oneBlock(R"({"id": "k", "type": "Kinds", "params": {"p": "../data/x.csv"}})"),
                           {}, "/project/diagrams/top.json");
  EXPECT_EQ(d.blocks[0].params.string("p"), "/project/data/x.csv");
  DiagramNode abs = loadText(oneBlock(R"({"id": "k", "type": "Kinds", "params": {"p": "/abs/x.csv"}})"),
                             {}, "/project/diagrams/top.json");
  EXPECT_EQ(abs.blocks[0].params.string("p"), "/abs/x.csv");
  // Empty stays empty ("no file"), not the diagram's directory.
  DiagramNode none = loadText(oneBlock(R"({"id": "k", "type": "Kinds", "params": {"p": ""}})"),
                              {}, "/project/diagrams/top.json");
  EXPECT_EQ(none.blocks[0].params.string("p"), "");
}

TEST(LoaderParams, SampleTimeForms) {
  const auto st = [](const std::string& v) {
    DiagramNode d = loadText(oneBlock(R"({"id": "g", "type": "Sink", "sample_time": )" + v + "}",
                                      R"({"Ts": 0.05})"));
    return *d.blocks[0].sample_time;
  };
  EXPECT_EQ(st("0.01"), SampleTime::discrete(0.01));
  EXPECT_EQ(st("\"2*Ts\""), SampleTime::discrete(0.1));
  EXPECT_EQ(st("\"continuous\""), SampleTime::continuous());
  EXPECT_EQ(st("\"constant\""), SampleTime::constant());
  EXPECT_EQ(st("[0.1, 0.05]"), SampleTime::discrete(0.1, 0.05));
  for (const char* bad : {"0", "-0.1", "[0.1, 0.1]", "[0.1, -0.01]", "\"1/0\"", "true", "[0.1]"})
    errorOf([&] { st(bad); }, ErrorCode::SampleTime);
  Error typo = errorOf([&] { st("\"continous\""); }, ErrorCode::SampleTime);
  EXPECT_NE(typo.message().find("did you mean 'continuous'?"), std::string::npos) << typo.message();
  EXPECT_EQ(typo.where().pointer, "/blocks/0/sample_time");

  DiagramNode none = loadText(oneBlock(R"({"id": "g", "type": "Sink"})"));
  EXPECT_FALSE(none.blocks[0].sample_time);
}

TEST(LoaderParams, SampleTimeInsideParamsMovesToTheBlock) {
  DiagramNode d = loadText(oneBlock(R"({"id": "g", "type": "Gain", "params": {"K": 1, "sample_time": 0.2}})"));
  EXPECT_EQ(*d.blocks[0].sample_time, SampleTime::discrete(0.2));
  EXPECT_EQ(d.blocks[0].sample_time_where.pointer, "/blocks/0/params/sample_time");
  EXPECT_FALSE(d.blocks[0].params.has("sample_time"));
  errorOf([] {
    loadText(oneBlock(R"({"id": "g", "type": "Gain", "sample_time": 0.1, "params": {"K": 1, "sample_time": 0.2}})"));
  }, ErrorCode::SampleTime);
}

TEST(LoaderParams, AccessorsCheckTheDeclaredKind) {
  Params p = kinds(R"({"v": [1, 2, 3]})");
  errorOf([&] { p.scalar("v"); }, ErrorCode::ParamKind);
  errorOf([&] { p.string("s"); }, ErrorCode::ParamKind);
  errorOf([&] { p.integer("s"); }, ErrorCode::ParamKind);
  errorOf([&] { p.scalar("absent"); }, ErrorCode::ParamKind);
  // Widening reads are fine: an integer as a scalar, a scalar as a 1-vector, a vector as a column.
  EXPECT_DOUBLE_EQ(p.scalar("n"), 3.0);
  EXPECT_EQ(p.vector("s").size(), 1);
  EXPECT_EQ(p.matrix("v").cols(), 1);
  EXPECT_EQ(p.matrix("v").rows(), 3);
  EXPECT_EQ(p.blockType(), "Kinds");
  EXPECT_EQ(p.blockLocation().block_path, "k");
  EXPECT_EQ(p.all().size(), 7u);
}

TEST(LoaderParams, FailLocatesTheParameter) {
  Params p = kinds(R"({"s": -1})");
  Error e = errorOf([&] { p.fail("s", "must be >= 0"); }, ErrorCode::ParamValue);
  EXPECT_EQ(e.where().file, "mem.json");
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/s");
  EXPECT_EQ(e.where().block_path, "k");
  EXPECT_NE(e.message().find("must be >= 0"), std::string::npos);
  Error b = errorOf([&] { p.failBlock("inconsistent"); }, ErrorCode::ParamValue);
  EXPECT_EQ(b.where().pointer, "/blocks/0");
  EXPECT_EQ(b.where().block_path, "k");
}

TEST(LoaderParams, ToStringOfKinds) {
  EXPECT_STREQ(toString(ParamKind::Scalar), "scalar");
  EXPECT_STREQ(toString(ParamKind::Matrix), "matrix");
  EXPECT_STREQ(toString(ParamKind::Path), "path");
}
