// The declaration (sdk/declare.hpp): the documentation the registry derives from it (ports,
// variadic and conditional ports, feedthrough pairs with conditions, states, metrics), the answers
// of Block's defaults for an instance (widths, feedthrough, states, metrics), and the errors of a
// declaration written wrong.
#include <gtest/gtest.h>

#include "superblock/sdk.hpp"
#include "superblock/testing.hpp"

namespace {

using namespace superblock;
namespace sbt = superblock::testing;

// n terms u1..un summed into y, an optional bias b, and e (one element per term). Feedthrough from
// the terms only when D != 0; states and metrics that depend on the instance.
class Terms final : public Block {
 public:
  static auto declare() {
    return Declaration<Terms>("Terms", "math", "Sums its terms, with a bias when asked.")
        .param("n", &Terms::n_, 2, "number of terms").atLeast(1)
        .param("bias", &Terms::bias_, false, "whether there is a bias input")
        .param("D", &Terms::d_, 0.0, "direct gain")
        .param("mode", &Terms::mode_, "sum", "sum or mean").choices({"sum", "mean"})
        .inputs("u", "a term", [](const Terms& b) { return b.n_; })
        .input("b", "the bias").width(1).when("bias is true", [](const Terms& b) { return b.bias_; })
        .input("w", "a weight per term").width("the number of terms", [](const Terms& b) { return b.n_; })
        .output("y", "the sum").sameWidthAs("u1")
        .output("e", "one element per term").width("the number of terms", [](const Terms& b) { return b.n_; })
        .feedthrough("y", "u").when("D != 0", [](const Terms& b) { return b.d_ != 0.0; })
        .feedthrough("y", "b")
        .continuousStates("one per term", [](const Terms& b) { return b.n_; })
        .discreteStates("two", [](const Terms&) { return 2; })
        .metric("calls", &Terms::calls_, "output() calls")
        .metric("mean_of", "the terms averaged", [](const Terms& b) { return nlohmann::json(b.n_); })
        .when("mode is mean", [](const Terms& b) { return b.mode_ == "mean"; })
        .sampleTime(SampleTimeRule::Continuous)
        .example(R"({"id": "t", "params": {"n": 3, "bias": true}})");
  }
  void output(const StepContext&) override {
    ++calls_;
    out(0) = in(0);
    for (int k = 1; k < n_; ++k) out(0) += in(k);
    out(1).setConstant(static_cast<double>(calls_));
  }

 private:
  long n_ = 2;
  bool bias_ = false;
  double d_ = 0.0;
  std::string mode_;
  long calls_ = 0;
};

// Nothing declared but one output: the defaults (every pair feeds through, no states, no metrics).
class Plain final : public Block {
 public:
  static auto declare() {
    return Declaration<Plain>("Plain", "sources", "One output.").input("u", "in").output("y", "out").sameWidthAs("u");
  }
  void output(const StepContext&) override { out(0) = in(0); }
};

const Registry& registry() {
  static const Registry r = [] {
    Registry reg;
    reg.add<Terms>();
    reg.add<Plain>();
    return reg;
  }();
  return r;
}

const sbt::Options kTest{.registry = &registry()};

std::vector<std::string> names(const std::vector<PortSpec>& ports) {
  std::vector<std::string> out;
  for (const PortSpec& p : ports) out.push_back(p.name);
  return out;
}

TEST(DeclarationDocs, PortsAreDocumentedAsDeclared) {
  const BlockTypeInfo& info = *registry().find("Terms");
  ASSERT_EQ(info.inputs.size(), 3u);
  EXPECT_EQ(info.inputs[0].name, "u1..un");
  EXPECT_EQ(info.inputs[0].doc, "a term");
  EXPECT_EQ(info.inputs[0].width, -1);
  EXPECT_EQ(info.inputs[1].name, "b");
  EXPECT_EQ(info.inputs[1].width, 1);
  EXPECT_EQ(info.inputs[1].when, "bias is true");
  EXPECT_EQ(info.inputs[2].width_rule, "the number of terms");
  ASSERT_EQ(info.outputs.size(), 2u);
  EXPECT_EQ(info.outputs[0].width_rule, "same as u1");
  EXPECT_EQ(info.outputs[1].width_rule, "the number of terms");
  const nlohmann::json j = toJson(info);
  EXPECT_EQ(j["inputs"][0]["width"], "inferred");
  EXPECT_EQ(j["inputs"][1]["width"], 1);
  EXPECT_EQ(j["inputs"][1]["when"], "bias is true");
  EXPECT_FALSE(j["inputs"][0].contains("when"));
  EXPECT_EQ(j["outputs"][0]["width_rule"], "same as u1");
  EXPECT_EQ(j["category"], "math");
  EXPECT_EQ(j["sample_time"], "continuous");
  EXPECT_EQ(j["example"], nlohmann::json::parse(R"({"id": "t", "type": "Terms", "params": {"n": 3, "bias": true}})"));
}

TEST(DeclarationDocs, FeedthroughStatesAndMetricsAreDerived) {
  const BlockTypeInfo& info = *registry().find("Terms");
  EXPECT_EQ(info.feedthrough, "y from every u1..un when D != 0; y from b");
  EXPECT_EQ(info.states, "continuous: one per term; discrete: two");
  ASSERT_EQ(info.metrics.size(), 2u);
  EXPECT_EQ(info.metrics[0].name, "calls");
  EXPECT_EQ(info.metrics[0].when, "");
  EXPECT_EQ(info.metrics[1].when, "mode is mean");
  EXPECT_EQ(toJson(info)["metrics"][1]["when"], "mode is mean");
  const BlockTypeInfo& plain = *registry().find("Plain");
  EXPECT_EQ(plain.feedthrough, "every output from every input");
  EXPECT_EQ(plain.states, "none");
  EXPECT_TRUE(plain.metrics.empty());
}

TEST(DeclarationDocs, ParametersWithTheirKindsDefaultsAndLimits) {
  const nlohmann::json p = toJson(*registry().find("Terms"))["params"];
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0]["name"], "n");
  EXPECT_EQ(p[0]["kind"], "integer");
  EXPECT_EQ(p[0]["default"], 2);
  EXPECT_EQ(p[0]["at_least"], 1.0);
  EXPECT_FALSE(p[0].contains("above"));
  EXPECT_EQ(p[1]["kind"], "boolean");
  EXPECT_EQ(p[2]["kind"], "scalar");
  EXPECT_EQ(p[3]["choices"], nlohmann::json({"sum", "mean"}));
  EXPECT_EQ(p[3]["required"], false);
}

// The instance: its ports from the counts and conditions, the default answers from the rules.
TEST(DeclarationInstance, PortsFollowTheParameters) {
  sbt::Bench three("Terms", {{"n", 3}, {"bias", true}}, kTest);
  EXPECT_EQ(names(three.inputs()), (std::vector<std::string>{"u1", "u2", "u3", "b", "w"}));
  EXPECT_EQ(three.inputs()[1].doc, "a term");
  EXPECT_EQ(three.inputs()[3].width, 1);
  sbt::Bench one("Terms", {{"n", 1}}, kTest);
  EXPECT_EQ(names(one.inputs()), (std::vector<std::string>{"u1", "w"}));
  EXPECT_EQ(names(one.outputs()), (std::vector<std::string>{"y", "e"}));
}

TEST(DeclarationInstance, FeedthroughStatesAndMetricsAnswerForTheInstance) {
  sbt::Bench direct("Terms", {{"n", 2}, {"bias", true}, {"D", 0.5}, {"mode", "mean"}}, kTest);
  const Block& b = direct.instance();
  // inputs u1 u2 b w; outputs y e
  EXPECT_TRUE(b.feedthrough(0, 0));
  EXPECT_TRUE(b.feedthrough(1, 0));
  EXPECT_TRUE(b.feedthrough(2, 0));   // y from b
  EXPECT_FALSE(b.feedthrough(3, 0));  // w feeds nothing
  EXPECT_FALSE(b.feedthrough(0, 1));  // e from nothing
  EXPECT_EQ(b.continuousStates(), 2);
  EXPECT_EQ(b.discreteStates(), 2);
  EXPECT_EQ(b.metrics(), nlohmann::json({{"calls", 0}, {"mean_of", 2}}));
  sbt::Bench held("Terms", {{"n", 4}, {"bias", true}}, kTest);
  EXPECT_FALSE(held.instance().feedthrough(0, 0));  // D = 0
  EXPECT_TRUE(held.instance().feedthrough(4, 0));   // b is input 4 now
  EXPECT_EQ(held.instance().continuousStates(), 4);
  EXPECT_EQ(held.instance().metrics(), nlohmann::json({{"calls", 0}}));
  sbt::Bench plain("Plain", {}, kTest);
  EXPECT_TRUE(plain.instance().feedthrough(0, 0));
  EXPECT_EQ(plain.instance().continuousStates(), 0);
  EXPECT_TRUE(plain.instance().metrics().is_null());
}

// Block::inferWidths: y takes u1's width, e and w the count, b is a scalar; the metrics after a run.
TEST(DeclarationInstance, WidthsFromTheDeclaredRules) {
  sbt::Bench bench("Terms", {{"n", 3}}, kTest);
  const auto y = bench.run({{"u1", sbt::constant({1.0, 2.0})}, {"u2", sbt::constant({10.0, 20.0})},
                            {"u3", sbt::constant({100.0, 200.0})}, {"w", sbt::constant({0.0, 0.0, 0.0})}},
                           0.02, 0.01);
  ASSERT_TRUE(y.complete());
  EXPECT_EQ(y.columns(), (std::vector<std::string>{"time", "y[0]", "y[1]", "e[0]", "e[1]", "e[2]"}));
  EXPECT_EQ(y.at("y", 0.02, 1), 222.0);
  // e holds the output() count of its step: the last one is the run's metric.
  EXPECT_EQ(y.metrics()["calls"].get<double>(), y.at("e", 0.02, 2));
  EXPECT_GE(y.at("e", 0.02), 3.0);
  EXPECT_FALSE(y.metrics().contains("mean_of"));
}

TEST(DeclarationInstance, WidthErrorsGiveTheDeclaredReason) {
  sbt::Bench bench("Terms", {{"n", 3}, {"bias", true}}, kTest);
  const auto feed = [&](sbt::Signal b, sbt::Signal w) {
    return sbt::errorOf([&] {
      bench.run({{"u1", sbt::constant(1.0)}, {"u2", sbt::constant(1.0)}, {"u3", sbt::constant(1.0)},
                 {"b", std::move(b)}, {"w", std::move(w)}}, 0.01, 0.01);
    }, ErrorCode::Width);
  };
  const Error scalar = feed(sbt::constant({1.0, 2.0}), sbt::constant({0.0, 0.0, 0.0}));
  EXPECT_EQ(scalar.message(), "input 'b' is fed a signal of width 2 but needs width 1: 'b' is a scalar ('b' is fed by 'in_b.y')");
  EXPECT_EQ(scalar.where().block_path, sbt::Bench::kBlock);
  const Error count = feed(sbt::constant(1.0), sbt::constant({0.0, 0.0}));
  EXPECT_EQ(count.message(),
            "input 'w' is fed a signal of width 2 but needs width 3: the width of 'w' is the number of terms (3) ('w' is fed by 'in_w.y')");
}

// A declaration written wrong is Error(Plugin) naming the type and the misuse.
TEST(DeclarationMisuse, AModifierWithoutItsItem) {
  const auto misuse = [](const std::function<void()>& f) { return sbt::errorOf(f, ErrorCode::Plugin).message(); };
  const auto d = [] { return Declaration<Plain>("Bad", "test", "misused"); };
  const std::string type = "the declaration of block type 'Bad': ";
  EXPECT_EQ(misuse([&] { d().unit("s"); }), type + "unit() follows a parameter");
  EXPECT_EQ(misuse([&] { d().input("u", "in").above(0.0); }), type + "above() follows a parameter");
  EXPECT_EQ(misuse([&] { d().atMost(1.0); }), type + "atMost() follows a parameter");
  EXPECT_EQ(misuse([&] { d().choices({"a"}); }), type + "choices() follows a parameter");
  EXPECT_EQ(misuse([&] { d().width(1); }), type + "width() follows a port");
  EXPECT_EQ(misuse([&] { d().output("y", "out").feedthrough(none).sameWidthAs("u"); }), type + "sameWidthAs() follows a port");
  EXPECT_EQ(misuse([&] { d().when("never", [](const Plain&) { return false; }); }),
            type + "when() follows a port, a feedthrough pair or a metric");
  EXPECT_EQ(misuse([&] { d().output("y", "out").feedthrough(none).when("x", [](const Plain&) { return true; }); }),
            type + "when() follows a port, a feedthrough pair or a metric");
}

class Kinded final : public Block {
 public:
  void output(const StepContext&) override {}
  double k_ = 0;
  std::string s_;
};

TEST(DeclarationMisuse, AModifierOfTheWrongKindOfParameter) {
  const auto misuse = [](const std::function<void()>& f) { return sbt::errorOf(f, ErrorCode::Plugin).message(); };
  const auto d = [] { return Declaration<Kinded>("Bad", "test", "misused"); };
  const std::string type = "the declaration of block type 'Bad': ";
  EXPECT_EQ(misuse([&] { d().param("k", &Kinded::k_, 1.0, "k").file(); }), type + "file() applies to a std::string parameter");
  EXPECT_EQ(misuse([&] { d().param("k", &Kinded::k_, 1.0, "k").choices({"a"}); }),
            type + "choices() applies to a std::string parameter");
  EXPECT_EQ(misuse([&] { d().param("s", &Kinded::s_, "x", "s").below(1.0); }), type + "below() applies to a numeric parameter");
}

TEST(DeclarationMisuse, NamesThatNoPortHas) {
  Registry r;
  const auto add = [&](Declaration<Plain> d) {
    return sbt::errorOf([&] { r.add(std::move(d).done()); }, ErrorCode::Plugin).message();
  };
  const std::string type = "the declaration of block type 'Bad': ";
  EXPECT_EQ(add(Declaration<Plain>("Bad", "test", "").input("u", "in").output("y", "out").feedthrough("y", "v")),
            type + "feedthrough names 'v', which is not a declared port");
  EXPECT_EQ(add(Declaration<Plain>("Bad", "test", "").input("u", "in").output("y", "out").sameWidthAs("v")),
            type + "sameWidthAs names 'v', which is not a declared port");
  EXPECT_EQ(add(Declaration<Plain>("Bad", "test", "").output("y", "out").example("[1]")),
            type + "its example is not a JSON object: [1]");
  // A declared unit must parse: refused when the type is registered, not when a diagram uses it.
  const std::string unit = sbt::errorOf([&] {
    Declaration<Kinded> d("Bad", "test", "");
    d.param("k", &Kinded::k_, 1.0, "k").unit("furlongs");
    r.add(std::move(d).done());
  }, ErrorCode::Plugin).message();
  EXPECT_NE(unit.find("unit \"furlongs\" of 'k' of Bad"), std::string::npos) << unit;
  EXPECT_EQ(r.find("Bad"), nullptr);
  // A variadic list is named by its ports: u1, u2, ...
  Declaration<Plain> good("Good", "test", "");
  good.inputs("u", "in", [](const Plain&) { return 2; }).output("y", "out").sameWidthAs("u2");
  EXPECT_NO_THROW(r.add(std::move(good).done()));
  EXPECT_EQ(r.find("Good")->outputs.at(0).width_rule, "same as u2");
}

}  // namespace
