// Errors while authoring suggest the near miss: block types, parameters, ports, keys, variables,
// choices and commands, regardless of letter case.
#include <gtest/gtest.h>

#include "shipped_diagrams.hpp"
#include "cli_helpers.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"

using namespace authoring_test;

namespace {

// Loads and compiles `text`; returns the error's full text ("" when it compiled).
std::string errorOf(const std::string& text) {
  try {
    const auto d = superblock::loadDiagram(nlohmann::json::parse(text), "a.json", registry());
    superblock::compile(d, registry());
  } catch (const superblock::Error& e) {
    return e.what();
  }
  return "";
}

// A Constant feeding one block written as `block`, with extra top-level text.
std::string diagram(const std::string& block, const std::string& connection = R"(["u.y", "b.u"])",
                    const std::string& extra = "") {
  return R"({"format": "superblock/1", "variables": {"wn": 2}, )" + extra +
         R"( "blocks": [{"id": "u", "type": "Constant", "params": {"value": 1}}, )" + block +
         R"(], "connections": [)" + connection + "]}";
}

}  // namespace

TEST(NearMiss, ParameterOfABlockType) {
  EXPECT_EQ(errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"Gian": 2}})")),
            "a.json: /blocks/1/params/Gian: block 'b': unknown parameter 'Gian' of Gain; did you mean 'K'?");
  // Case only.
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "TransferFunction", "params": {"NUM": [1], "den": [1, 1]}})"))
                .find("unknown parameter 'NUM' of TransferFunction; did you mean 'num'?"),
            std::string::npos);
}

TEST(NearMiss, BlockTypeIgnoringCase) {
  const std::string e = errorOf(diagram(R"({"id": "b", "type": "Statespace", "params": {}})"));
  EXPECT_NE(e.find("/blocks/1/type"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown block type 'Statespace'; did you mean 'StateSpace'?"), std::string::npos) << e;
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "gain"})")).find("did you mean 'Gain'?"),
            std::string::npos);
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "Intgrator"})")).find("did you mean 'Integrator'?"),
            std::string::npos);
  // Nothing close: no guess.
  const std::string far = errorOf(diagram(R"({"id": "b", "type": "Xylophone"})"));
  EXPECT_NE(far.find("unknown block type 'Xylophone'"), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(NearMiss, PortOfABlock) {
  const std::string e = errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"K": 2}})", R"(["u.y", "b.U"])"));
  EXPECT_NE(e.find("did you mean 'u'?"), std::string::npos) << e;
  const std::string out = errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"K": 2}})",
                                          R"(["u.yy", "b.u"])"));
  EXPECT_NE(out.find("did you mean 'y'?"), std::string::npos) << out;
  const std::string id = errorOf(diagram(R"({"id": "gain", "type": "Gain", "params": {"K": 2}})",
                                         R"(["u.y", "Gian.u"])"));
  EXPECT_NE(id.find("did you mean 'gain'?"), std::string::npos) << id;
}

TEST(NearMiss, FormatKeys) {
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "Gain", "parmas": {"K": 2}})"))
                .find("unknown key 'parmas' in block 'b'; did you mean 'params'?"),
            std::string::npos);
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"K": 2}})", R"(["u.y", "b.u"])",
                            R"("Simulation": {},)"))
                .find("did you mean 'simulation'?"),
            std::string::npos);
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"K": 2}})", R"(["u.y", "b.u"])",
                            R"("simulation": {"t_fianl": 1},)"))
                .find("did you mean 't_final'?"),
            std::string::npos);
  EXPECT_NE(errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"K": 2}})", R"(["u.y", "b.u"])",
                            R"("simulation": {"solver": "RK4"},)"))
                .find("did you mean 'rk4'?"),
            std::string::npos);
}

TEST(NearMiss, VariablesInExpressions) {
  const std::string e = errorOf(diagram(R"({"id": "b", "type": "Gain", "params": {"K": "2*WN"}})"));
  EXPECT_NE(e.find("did you mean 'wn'?"), std::string::npos) << e;
}

TEST(NearMiss, UnknownCommand) {
  const auto out = sbtest::superblock("drwa x.json");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_NE(out.output.find("unknown command 'drwa'; did you mean 'draw'?"), std::string::npos) << out.output;
}
