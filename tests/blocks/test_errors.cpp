// Bad parameters and bad port signatures: each is a superblock::Error naming the file, the JSON
// pointer or block path, and what was expected.
#include "blocks_support.hpp"

namespace blocks_test {
namespace {

using superblock::Error;
using superblock::ErrorCode;

// A diagram whose block 1 is `block`, fed by block 0 (`source`) on input `port`.
json fed(const json& source, const json& block, const std::string& port = "u") {
  return diagram(json::array({source, block}),
                 json::array({json::array({source["id"].get<std::string>() + ".y", block["id"].get<std::string>() + "." + port})}),
                 json::array(), 1.0, 0.1);
}
json constant(const json& value) { return {{"id", "src"}, {"type", "Constant"}, {"params", {{"value", value}}}}; }
json blockOf(const std::string& type, const json& params) {
  return {{"id", "b"}, {"type", type}, {"params", params}};
}

// The error of building `doc`, which must be `code` at `pointer` of test.json mentioning every fragment.
void expectParamError(const json& doc, const std::string& pointer, std::initializer_list<std::string> fragments,
                      ErrorCode code = ErrorCode::ParamValue) {
  const Error e = expectError([&] { build(doc); }, code);
  EXPECT_EQ(e.where().file, "test.json") << e.what();
  EXPECT_EQ(e.where().pointer, pointer) << e.what();
  EXPECT_EQ(e.where().block_path, "b") << e.what();
  for (const auto& f : fragments) EXPECT_NE(e.message().find(f), std::string::npos) << "missing '" << f << "' in: " << e.what();
}

TEST(Errors, StateSpaceShapesNameBothMatrices) {
  const json src = constant(1);
  expectParamError(fed(src, blockOf("StateSpace", {{"A", json::parse("[[0, 1], [-1, 0]]")}, {"B", json::parse("[[0], [1], [2]]")}, {"C", json::parse("[[1, 0]]")}})),
                   "/blocks/1/params/B", {"A is 2x2 but B has 3 rows"});
  expectParamError(fed(src, blockOf("StateSpace", {{"A", json::parse("[[0, 1, 2], [-1, 0, 3]]")}, {"B", 1}, {"C", 1}})),
                   "/blocks/1/params/A", {"A is 2x3", "square"});
  expectParamError(fed(src, blockOf("StateSpace", {{"A", json::parse("[[0, 1], [-1, 0]]")}, {"B", json::parse("[[0], [1]]")}, {"C", json::parse("[[1, 0, 0]]")}})),
                   "/blocks/1/params/C", {"A is 2x2 but C has 3 columns"});
  expectParamError(fed(src, blockOf("StateSpace", {{"A", json::parse("[[0, 1], [-1, 0]]")}, {"B", json::parse("[[0], [1]]")}, {"C", json::parse("[[1, 0]]")}, {"D", json::parse("[[1, 2]]")}})),
                   "/blocks/1/params/D", {"B is 2x1 but D has 2 columns"});
  expectParamError(fed(src, blockOf("StateSpace", {{"A", json::parse("[[0, 1], [-1, 0]]")}, {"B", json::parse("[[0], [1]]")}, {"C", json::parse("[[1, 0]]")}, {"x0", json::parse("[1, 2, 3]")}})),
                   "/blocks/1/params/x0", {"A is 2x2 but x0 has 3 elements"});
  expectParamError(fed(src, blockOf("DiscreteStateSpace", {{"A", json::parse("[[1, 0], [0, 1]]")}, {"B", 1}, {"C", json::parse("[[1, 0]]")}})),
                   "/blocks/1/params/B", {"A is 2x2 but B has 1 rows"});
}

TEST(Errors, ImproperOrDegenerateTransferFunction) {
  const json src = constant(1);
  expectParamError(fed(src, blockOf("TransferFunction", {{"num", json::parse("[1, 0, 0]")}, {"den", json::parse("[1, 1]")}})),
                   "/blocks/1/params/num", {"improper", "num has degree 2 but den has degree 1"});
  expectParamError(fed(src, blockOf("TransferFunction", {{"num", 1}, {"den", json::parse("[0, 1]")}})),
                   "/blocks/1/params/den", {"leading coefficient of den"});
}

TEST(Errors, BadSignAndOpCharactersAreNamed) {
  const json src = constant(1);
  expectParamError(fed(src, blockOf("Sum", {{"signs", "+*"}}), "u1"), "/blocks/1/params/signs",
                   {"character '*' at position 2", "'+' or '-'"});
  expectParamError(fed(src, blockOf("Sum", {{"signs", ""}}), "u1"), "/blocks/1/params/signs", {"empty"});
  expectParamError(fed(src, blockOf("Product", {{"ops", "*x"}}), "u1"), "/blocks/1/params/ops",
                   {"character 'x' at position 2", "'*' or '/'"});
}

TEST(Errors, NegativeStddevAndBadSeed) {
  const auto noise = [](const json& params) {
    return diagram(json::array({{{"id", "b"}, {"type", "WhiteNoise"}, {"sample_time", 0.1}, {"params", params}}}),
                   json::array(), json::array(), 1.0, 0.1);
  };
  expectParamError(noise({{"stddev", -1}}), "/blocks/0/params/stddev", {"stddev is -1", ">= 0"});
  expectParamError(noise({{"stddev", json::parse("[1, -0.5]")}}), "/blocks/0/params/stddev", {"stddev[1] is -0.5"});
  expectParamError(noise({{"stddev", json::parse("[1, 2]")}, {"mean", json::parse("[0, 0, 0]")}}),
                   "/blocks/0/params/mean", {"mean has 3 elements but stddev has 2"});
  expectParamError(noise({{"seed", -5}}), "/blocks/0/params/seed", {"seed is -5"});
}

json tableDoc(const json& params) {
  return diagram(json::array({{{"id", "b"}, {"type", "Table"}, {"params", params}}}), json::array(), json::array(), 1.0, 0.1);
}

TEST(Errors, MalformedCsvRowsNameTheFileAndTheLine) {
  TempDir dir;
  const auto csvError = [&](const std::string& text, std::initializer_list<std::string> fragments) {
    const auto file = dir.write("bad.csv", text);
    const Error e = expectError([&] { build(tableDoc({{"file", "bad.csv"}}), dir.path() / "test.json"); },
                                ErrorCode::ParamValue);
    EXPECT_EQ(e.where().pointer, "/blocks/0/params/file") << e.what();
    EXPECT_EQ(e.where().block_path, "b") << e.what();
    EXPECT_NE(e.message().find(file.string()), std::string::npos) << e.what();
    for (const auto& f : fragments) EXPECT_NE(e.message().find(f), std::string::npos) << "missing '" << f << "' in: " << e.what();
  };
  csvError("time,a,b\n0,1,2\n1,1,2\n# note\n\n2,3\n3,1,2\n", {"line 6: expected 3 numbers, found 2"});
  csvError("0,1\n1,x\n", {"line 2: field 2 is not a number"});
  csvError("t,v\n0,1\n2,1\n1,1\n", {"line 4: time 1 is not greater than the previous time 2"});
  csvError("t,v\n", {"no data rows"});
  csvError("0\n1\n", {"at least 2 columns"});
  // A missing file is an I/O error at the parameter.
  const Error e = expectError([&] { build(tableDoc({{"file", "missing.csv"}}), dir.path() / "test.json"); }, ErrorCode::Io);
  EXPECT_EQ(e.where().pointer, "/blocks/0/params/file") << e.what();
  EXPECT_NE(e.message().find("missing.csv"), std::string::npos) << e.what();
}

TEST(Errors, TableNeedsExactlyOneOfPointsAndFileAndIncreasingTimes) {
  expectParamError(tableDoc(json::object()), "/blocks/0", {"points", "file"});
  expectParamError(tableDoc({{"points", json::parse("[[0, 1]]")}, {"file", "x.csv"}}), "/blocks/0", {"not both"});
  expectParamError(tableDoc({{"points", json::parse("[[0, 1], [1, 2], [1, 3]]")}}), "/blocks/0/params/points",
                   {"row 2: time 1 is not greater than the previous time 1"});
  expectParamError(tableDoc({{"points", json::parse("[[0], [1]]")}}), "/blocks/0/params/points", {"at least 2 columns"});
}

TEST(Errors, LimitsAndRates) {
  const json src = constant(1);
  expectParamError(fed(src, blockOf("Integrator", {{"x0", 3}, {"upper", 2}})), "/blocks/1/params/x0", {"x0 = 3 is above upper = 2"});
  expectParamError(fed(src, blockOf("Integrator", {{"lower", json::parse("[0, 5]")}, {"upper", 4}})), "/blocks/1/params/lower",
                   {"lower[1] = 5 is above upper[1] = 4"});
  expectParamError(fed(src, blockOf("Saturation", {{"lower", 1}, {"upper", -1}})), "/blocks/1/params/lower", {"above upper"});
  expectParamError(fed(src, blockOf("RateLimiter", {{"rising", 1}, {"falling", -1}})), "/blocks/1/params/falling",
                   {"falling is -1", "magnitudes"});
  expectParamError(fed(src, blockOf("Sine", {{"amplitude", json::parse("[1, 2]")}, {"bias", json::parse("[1, 2, 3]")}})),
                   "/blocks/1/params/bias", {"bias has 3 elements but amplitude has 2"});
  expectParamError(fed(src, blockOf("Mux", {{"widths", json::parse("[1, 0]")}}), "u1"), "/blocks/1/params/widths",
                   {"widths[1] is 0"});
  expectParamError(fed(src, blockOf("Demux", {{"widths", json::parse("[-1, -1]")}})), "/blocks/1/params/widths",
                   {"at most one"});
}

// Width errors surface at wiring time, located at the block and naming the port and the reason.
void expectWidthError(const json& doc, std::initializer_list<std::string> fragments) {
  const Error e = expectError([&] { build(doc); }, ErrorCode::Width);
  EXPECT_EQ(e.where().block_path, "b") << e.what();
  EXPECT_EQ(e.where().file, "test.json") << e.what();
  for (const auto& f : fragments) EXPECT_NE(e.message().find(f), std::string::npos) << "missing '" << f << "' in: " << e.what();
}

TEST(Errors, GainMatrixFedTheWrongWidthNamesKAndThePort) {
  expectWidthError(fed(constant(json::parse("[1, 2]")), blockOf("Gain", {{"K", json::parse("[[1, 2, 3], [4, 5, 6]]")}})),
                   {"K is 2x3", "input 'u'", "width 2", "width 3"});
}

TEST(Errors, OtherPortSignatures) {
  // Sum inputs of different widths.
  json doc = diagram(json::parse(R"([
      {"id": "a", "type": "Constant", "params": {"value": [1, 2]}},
      {"id": "c", "type": "Constant", "params": {"value": [1, 2, 3]}},
      {"id": "b", "type": "Sum", "params": {"signs": "++"}}])"),
      json::parse(R"([["a.y", "b.u1"], ["c.y", "b.u2"]])"), json::array(), 1.0, 0.1);
  expectWidthError(doc, {"'u2' has width 3", "'u1' has width 2"});
  // Demux widths that do not add up to the input.
  expectWidthError(fed(constant(json::parse("[1, 2, 3]")), blockOf("Demux", {{"widths", json::parse("[2, 2]")}})),
                   {"input 'u'", "width 3", "width 4"});
  // StateSpace input of the wrong width names B, and the block and port that produce the signal.
  expectWidthError(fed(constant(json::parse("[1, 2]")), blockOf("StateSpace", {{"A", -1}, {"B", 1}, {"C", 1}})),
                   {"input 'u'", "B is 1x1 and D is 1x1 ('u' is fed by 'src.y')"});
  // A TransferFunction has scalar ports (the declared widths, whatever its realisation).
  expectWidthError(fed(constant(json::parse("[1, 2]")), blockOf("TransferFunction", {{"num", 1}, {"den", json::parse("[1, 2, 3]")}})),
                   {"input 'u' is fed a signal of width 2 but needs width 1: 'u' is a scalar"});
  // A written scalar x0 makes a scalar delay.
  expectWidthError(fed(constant(json::parse("[1, 2]")), blockOf("UnitDelay", {{"x0", 0}})), {"input 'u'", "x0 has 1 element"});
  // Switch control must be a scalar; u1 and u2 must agree.
  doc = diagram(json::parse(R"([
      {"id": "v2", "type": "Constant", "params": {"value": [1, 2]}},
      {"id": "v3", "type": "Constant", "params": {"value": [1, 2, 3]}},
      {"id": "b", "type": "Switch"}])"),
      json::parse(R"([["v2.y", "b.u1"], ["v2.y", "b.control"], ["v2.y", "b.u2"]])"), json::array(), 1.0, 0.1);
  const Error e = expectError([&] { build(doc); }, ErrorCode::Width);
  EXPECT_NE(e.message().find("input 'control' is fed a signal of width 2 but needs width 1: 'control' is a scalar"),
            std::string::npos)
      << e.what();
  doc["connections"] = json::parse(R"([["v2.y", "b.u1"], ["v2.y", "b.control"], ["v3.y", "b.u2"]])");
  doc["blocks"][0]["params"]["value"] = 1;
  doc["connections"] = json::parse(R"([["v3.y", "b.u1"], ["v2.y", "b.control"], ["v2.y", "b.u2"]])");
  expectWidthError(doc, {"'u1' has width 3", "'u2' has width 1"});
}

}  // namespace
}  // namespace blocks_test
