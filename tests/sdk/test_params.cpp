// Parameters bound to members (sdk/declare.hpp): every kind read through the loader into its
// member, the limits checked for every element with an error located at the parameter, setup()
// after the members and before the ports, and the kinds Expressions and Object.
#include <gtest/gtest.h>

#include "superblock/sdk.hpp"
#include "superblock/testing.hpp"

namespace {

using namespace superblock;
namespace sbt = superblock::testing;

class Kinds final : public Block {
 public:
  static auto declare() {
    return Declaration<Kinds>("Kinds", "test", "One parameter of each kind.")
        .param("s", &Kinds::s, 1.5, "scalar").unit("s").above(0.0).atMost(10.0)
        .param("n", &Kinds::n, 3, "integer").atLeast(1).below(100)
        .param("i", &Kinds::i, 7, "int")
        .param("b", &Kinds::b, false, "boolean")
        .param("v", &Kinds::v, {1, 2}, "vector").atLeast(0.0)
        .param("m", &Kinds::m, nlohmann::json::parse("[[1, 0], [0, 1]]"), "matrix")
        .param("str", &Kinds::str, "abc", "string").choices({"abc", "xyz"})
        .param("file", &Kinds::file, "data.csv", "path").file()
        .param("expr", &Kinds::expr, "x + 1", "expressions")
        .param("fields", &Kinds::fields, nlohmann::json::object(), "object")
        .output("y", "s").width(1);
  }
  // After the members are read, before the ports are made.
  void setup(const Params& p) {
    if (n > static_cast<long>(v.size()) + 10) p.fail("n", "n is more than 10 above the length of v");
    setup_saw_n = n;
  }
  void output(const StepContext&) override { out(0)(0) = s; }

  double s = 0;
  long n = 0;
  int i = 0;
  bool b = true;
  Eigen::VectorXd v;
  Eigen::MatrixXd m;
  std::string str, file;
  std::vector<std::string> expr;
  ParamObject fields;
  long setup_saw_n = -1;
};

const Registry& kindsRegistry() {
  static const Registry r = [] {
    Registry reg;
    reg.add<Kinds>();
    return reg;
  }();
  return r;
}

const Kinds& made(const nlohmann::json& params, const std::string& file = "dir/test.json") {
  static std::vector<std::unique_ptr<sbt::Bench>> kept;  // the instances outlive the call
  kept.push_back(std::make_unique<sbt::Bench>("Kinds", params, sbt::Options{.registry = &kindsRegistry(), .file = file}));
  return dynamic_cast<const Kinds&>(kept.back()->instance());
}

Error madeError(const nlohmann::json& params, ErrorCode code) {
  return sbt::errorOf([&] { made(params); }, code);
}

TEST(Params, DefaultsAreReadIntoTheMembers) {
  const Kinds& k = made(nlohmann::json::object());
  EXPECT_EQ(k.s, 1.5);
  EXPECT_EQ(k.n, 3);
  EXPECT_EQ(k.i, 7);
  EXPECT_FALSE(k.b);
  EXPECT_EQ(k.v, Eigen::Vector2d(1, 2));
  EXPECT_EQ(k.m, Eigen::Matrix2d::Identity());
  EXPECT_EQ(k.str, "abc");
  EXPECT_EQ(k.file, "dir/data.csv");  // resolved from the diagram's folder
  EXPECT_EQ(k.expr, std::vector<std::string>{"x + 1"});
  EXPECT_TRUE(k.fields.empty());
  EXPECT_EQ(k.setup_saw_n, 3);
}

TEST(Params, GivenValuesOfEveryKind) {
  const Kinds& k = made({{"s", "2 * 1.5"}, {"n", 12}, {"i", -4}, {"b", true}, {"v", {0, 5, 9}}, {"m", {1, 2, 3}},
                         {"str", "xyz"}, {"file", "/abs/x.csv"}});
  EXPECT_EQ(k.s, 3.0);
  EXPECT_EQ(k.n, 12);
  EXPECT_EQ(k.i, -4);
  EXPECT_TRUE(k.b);
  EXPECT_EQ(k.v, Eigen::Vector3d(0, 5, 9));
  EXPECT_EQ(k.m, (Eigen::MatrixXd(1, 3) << 1, 2, 3).finished());  // a flat array is one row
  EXPECT_EQ(k.str, "xyz");
  EXPECT_EQ(k.file, "/abs/x.csv");
  EXPECT_EQ(k.setup_saw_n, 12);
}

TEST(Params, LimitsAreCheckedWithALocatedError) {
  Error e = madeError({{"s", 0}}, ErrorCode::ParamValue);
  EXPECT_EQ(e.message(), "parameter 's': s = 0; expected > 0 s");
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/s");
  EXPECT_EQ(e.where().block_path, sbt::Bench::kBlock);
  EXPECT_EQ(e.where().file, "dir/test.json");
  EXPECT_EQ(madeError({{"s", 10.5}}, ErrorCode::ParamValue).message(), "parameter 's': s = 10.5; expected <= 10 s");
  EXPECT_NO_THROW(made({{"s", 10}}));
  EXPECT_EQ(madeError({{"n", 0}}, ErrorCode::ParamValue).message(), "parameter 'n': n = 0; expected >= 1");
  EXPECT_EQ(madeError({{"n", 100}}, ErrorCode::ParamValue).message(), "parameter 'n': n = 100; expected < 100");
  // Every element, named by its index.
  e = madeError({{"v", {3, 0, -1}}}, ErrorCode::ParamValue);
  EXPECT_EQ(e.message(), "parameter 'v': v[2] = -1; expected >= 0");
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/v");
}

TEST(Params, KindAndChoiceErrorsComeFromTheLoader) {
  EXPECT_EQ(madeError({{"n", 2.5}}, ErrorCode::ParamKind).message(), "parameter 'n' of Kinds must be an integer, got 2.5");
  EXPECT_EQ(madeError({{"i", 3e9}}, ErrorCode::ParamValue).message(),
            "parameter 'i': 3000000000 is out of range; expected an integer of magnitude below 2^31");
  const Error c = madeError({{"str", "xzy"}}, ErrorCode::ParamValue);
  EXPECT_NE(c.message().find("must be one of 'abc', 'xyz', got 'xzy'; did you mean 'xyz'?"), std::string::npos) << c.message();
  EXPECT_EQ(c.where().pointer, "/blocks/0/params/str");
}

TEST(Params, SetupChecksAcrossParametersAtTheParameter) {
  const Error e = madeError({{"n", 13}, {"v", {1}}}, ErrorCode::ParamValue);
  EXPECT_EQ(e.message(), "parameter 'n': n is more than 10 above the length of v");
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/n");
}

TEST(Params, ExpressionsAreKeptAsText) {
  EXPECT_EQ(made({{"expr", "sin(u1) * k"}}).expr, std::vector<std::string>{"sin(u1) * k"});
  EXPECT_EQ(made({{"expr", {"u1 + u2", "2 * t"}}}).expr, (std::vector<std::string>{"u1 + u2", "2 * t"}));
  Error e = madeError({{"expr", {"u1", 2}}}, ErrorCode::ParamKind);
  EXPECT_NE(e.message().find("must be an expression (a string), got a number"), std::string::npos) << e.message();
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/expr/1");
  e = madeError({{"expr", 3}}, ErrorCode::ParamKind);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/expr");
}

// An Object's values are evaluated like parameters (numbers, expressions, arrays, booleans, text),
// each located at its key, in the order the file writes them.
TEST(Params, ObjectFieldsAreEvaluatedInWrittenOrder) {
  const sbt::TempDir dir;
  const auto file = dir.write("object.json", R"({"format": "superblock/1", "blocks": [{"id": "k", "type": "Kinds",
      "params": {"fields": {"gain": "2 * 3", "on": true, "A": [[1, 2], [3, 4]], "name": {"text": "pitch"}}}}]})");
  const DiagramNode d = loadDiagram(file, kindsRegistry());
  const std::unique_ptr<Block> block = kindsRegistry().find("Kinds")->create(d.blocks.at(0).params);
  const ParamObject& f = dynamic_cast<const Kinds&>(*block).fields;
  ASSERT_EQ(f.size(), 4u);
  std::vector<std::string> keys;
  for (const auto& [key, value] : f) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"gain", "on", "A", "name"}));
  EXPECT_EQ(f[0].second.kind, ParamKind::Scalar);
  EXPECT_EQ(f[0].second.number(0, 0), 6.0);
  EXPECT_EQ(f[0].second.where.pointer, "/blocks/0/params/fields/gain");
  EXPECT_EQ(f[1].second.kind, ParamKind::Boolean);
  EXPECT_EQ(f[1].second.number(0, 0), 1.0);
  EXPECT_EQ(f[2].second.kind, ParamKind::Matrix);
  EXPECT_EQ(f[2].second.number, (Eigen::MatrixXd(2, 2) << 1, 2, 3, 4).finished());
  EXPECT_EQ(f[3].second.kind, ParamKind::String);
  EXPECT_EQ(f[3].second.text, "pitch");
  const Error e = madeError({{"fields", {{"bad", {{"x", 1}}}}}}, ErrorCode::ParamKind);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/fields/bad");
  EXPECT_EQ(madeError({{"fields", 1}}, ErrorCode::ParamKind).message(),
            "parameter 'fields' of Kinds must be an object of named values, got a number");
}

}  // namespace
