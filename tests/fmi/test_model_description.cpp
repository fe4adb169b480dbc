// parseModelDescription on handwritten modelDescription.xml texts (FMI 2.0 and 3.0): the values
// asserted are the ones written in the text; every validation failure is an Error(Fmu) that
// names the origin and the line of the element at fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "superblock/fmi/model_description.hpp"
#include "superblock/sdk/error.hpp"

namespace {

using namespace superblock;
using namespace superblock::fmi;

const char* kOrigin = "models/x.fmu: modelDescription.xml";

// Line 1 is the XML declaration; the line numbers below count from it.
const std::string kFmi2 = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Ball" guid="{abc}" description="a ball"
  generationTool="by hand" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="ball_me" canGetAndSetFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ball_cs" canHandleVariableCommunicationStepSize="true"
    canBeInstantiatedOnlyOncePerProcess="true" needsExecutionTool="false"/>
  <TypeDefinitions>
    <SimpleType name="Position"><Real quantity="Position" unit="m"/></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0.5" stopTime="3" tolerance="1e-6" stepSize="1e-2"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" initial="exact" description="height">
      <Real start="1" declaredType="Position"/>
    </ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2" causality="local" initial="calculated">
      <Real derivative="2" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="3" causality="parameter" variability="fixed" initial="exact">
      <Real start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="1" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="on" valueReference="1" causality="input"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="h_alias" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="5"/>
    </Outputs>
    <Derivatives><Unknown index="3" dependencies="2 4"/></Derivatives>
    <InitialUnknowns><Unknown index="3"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
)xml";

TEST(ModelDescription, ReadsFmi2) {
  const ModelDescription md = parseModelDescription(kFmi2, kOrigin);
  EXPECT_EQ(md.version, Version::Fmi2);
  EXPECT_EQ(md.fmi_version, "2.0");
  EXPECT_EQ(md.model_name, "Ball");
  EXPECT_EQ(md.instantiation_token, "{abc}");
  EXPECT_EQ(md.description, "a ball");
  EXPECT_EQ(md.generation_tool, "by hand");
  EXPECT_EQ(md.number_of_event_indicators, 1u);
  ASSERT_TRUE(md.model_exchange.present);
  EXPECT_EQ(md.model_exchange.model_identifier, "ball_me");
  EXPECT_TRUE(md.model_exchange.can_get_and_set_state);
  EXPECT_TRUE(md.model_exchange.provides_directional_derivatives);
  EXPECT_FALSE(md.model_exchange.can_be_instantiated_only_once_per_process);
  ASSERT_TRUE(md.co_simulation.present);
  EXPECT_EQ(md.co_simulation.model_identifier, "ball_cs");
  EXPECT_TRUE(md.co_simulation.can_handle_variable_step);
  EXPECT_TRUE(md.co_simulation.can_be_instantiated_only_once_per_process);
  EXPECT_FALSE(md.co_simulation.can_get_and_set_state);
  EXPECT_FALSE(md.scheduled_execution.present);
  EXPECT_EQ(md.default_experiment.start_time, 0.5);
  EXPECT_EQ(md.default_experiment.stop_time, 3.0);
  EXPECT_EQ(md.default_experiment.tolerance, 1e-6);
  EXPECT_EQ(md.default_experiment.step_size, 1e-2);

  ASSERT_EQ(md.variables.size(), 7u);
  const Variable& h = md.variables[1];
  EXPECT_EQ(h.name, "h");
  EXPECT_EQ(h.description, "height");
  EXPECT_EQ(h.vr, 1u);
  EXPECT_EQ(h.causality, Causality::Output);
  EXPECT_EQ(h.variability, Variability::Continuous);
  EXPECT_EQ(h.type, Type::Float64);
  EXPECT_EQ(h.initial, Initial::Exact);
  EXPECT_EQ(h.start, std::vector<std::string>{"1"});
  EXPECT_EQ(h.declared_type, "Position");
  EXPECT_EQ(h.unit, "m");  // from the type definition
  EXPECT_EQ(h.line, 13);
  EXPECT_EQ(h.size(), 1u);
  const Variable& dh = md.variables[2];
  EXPECT_EQ(dh.unit, "m/s");
  ASSERT_TRUE(dh.derivative_of.has_value());
  EXPECT_EQ(*dh.derivative_of, 1u);
  EXPECT_EQ(md.variables[3].causality, Causality::Parameter);
  EXPECT_EQ(md.variables[3].variability, Variability::Fixed);
  EXPECT_EQ(md.variables[3].start, std::vector<std::string>{"-9.81"});
  EXPECT_EQ(md.variables[4].type, Type::Int32);
  EXPECT_EQ(md.variables[4].variability, Variability::Discrete);
  EXPECT_EQ(md.variables[5].type, Type::Boolean);
  EXPECT_EQ(md.variables[5].variability, Variability::Discrete);  // the default of a non-Real
  EXPECT_EQ(md.variables[5].start, std::vector<std::string>{"true"});
  EXPECT_EQ(md.variables[0].causality, Causality::Independent);
  EXPECT_EQ(md.variables[6].causality, Causality::Local);  // the default
  EXPECT_EQ(md.find("der(h)"), 2);
  EXPECT_EQ(md.find("nope"), -1);

  ASSERT_EQ(md.outputs.size(), 2u);
  EXPECT_EQ(md.outputs[0].variable, 1u);
  ASSERT_TRUE(md.outputs[0].dependencies.has_value());
  EXPECT_TRUE(md.outputs[0].dependencies->empty());
  EXPECT_EQ(md.outputs[1].variable, 4u);
  EXPECT_FALSE(md.outputs[1].dependencies.has_value());
  ASSERT_EQ(md.continuous_state_derivatives.size(), 1u);
  EXPECT_EQ(md.continuous_state_derivatives[0].variable, 2u);
  EXPECT_EQ(md.continuous_state_derivatives[0].dependencies, (std::vector<std::size_t>{1, 3}));
  ASSERT_EQ(md.initial_unknowns.size(), 1u);
  EXPECT_EQ(md.initial_unknowns[0].variable, 2u);
}

const std::string kFmi3 = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Arr" instantiationToken="{tok}">
  <ModelExchange modelIdentifier="arr" canGetAndSetFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="arr" hasEventMode="true" canHandleVariableCommunicationStepSize="false"/>
  <TypeDefinitions>
    <Float64Type name="Len" unit="mm"/>
  </TypeDefinitions>
  <DefaultExperiment stopTime="10"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="10" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="x" valueReference="1" causality="output" declaredType="Len" start="1 2 3">
      <Dimension valueReference="10"/>
    </Float64>
    <Float64 name="der(x)" valueReference="2" derivative="1">
      <Dimension valueReference="10"/>
    </Float64>
    <Float32 name="m" valueReference="3" causality="input" start="1 2 3 4 5 6">
      <Dimension start="2"/><Dimension start="3"/>
    </Float32>
    <Int8 name="k" valueReference="4" causality="parameter" variability="tunable" start="-3"/>
    <String name="s" valueReference="5" causality="parameter" variability="fixed"><Start value="hello world"/></String>
    <Enumeration name="e" valueReference="6" declaredType="Opt" causality="output"/>
    <Float64 name="z" valueReference="7">
      <Dimension start="2"/>
    </Float64>
    <Clock name="c" valueReference="8" causality="input"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="6" dependencies="3 4"/>
    <ContinuousStateDerivative valueReference="2" dependencies="1"/>
    <InitialUnknown valueReference="2"/>
    <EventIndicator valueReference="7"/>
  </ModelStructure>
</fmiModelDescription>
)xml";

TEST(ModelDescription, ReadsFmi3) {
  const ModelDescription md = parseModelDescription(kFmi3, kOrigin);
  EXPECT_EQ(md.version, Version::Fmi3);
  EXPECT_EQ(md.model_name, "Arr");
  EXPECT_EQ(md.instantiation_token, "{tok}");
  EXPECT_TRUE(md.model_exchange.can_get_and_set_state);
  EXPECT_TRUE(md.model_exchange.provides_directional_derivatives);
  EXPECT_TRUE(md.co_simulation.has_event_mode);
  EXPECT_FALSE(md.co_simulation.can_handle_variable_step);
  EXPECT_FALSE(md.default_experiment.start_time.has_value());
  EXPECT_EQ(md.default_experiment.stop_time, 10.0);
  ASSERT_EQ(md.variables.size(), 10u);
  const Variable& x = md.variables[2];
  EXPECT_EQ(x.dimensions, std::vector<std::size_t>{3});  // n's start
  EXPECT_EQ(x.size(), 3u);
  EXPECT_EQ(x.start, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(x.unit, "mm");
  EXPECT_EQ(x.variability, Variability::Continuous);
  EXPECT_EQ(md.variables[1].causality, Causality::StructuralParameter);
  EXPECT_EQ(md.variables[1].type, Type::UInt64);
  ASSERT_TRUE(md.variables[3].derivative_of.has_value());
  EXPECT_EQ(*md.variables[3].derivative_of, 2u);  // value reference 1 is variable 2
  const Variable& m = md.variables[4];
  EXPECT_EQ(m.type, Type::Float32);
  EXPECT_EQ(m.dimensions, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(m.size(), 6u);
  EXPECT_EQ(m.start.size(), 6u);
  EXPECT_EQ(m.start[5], "6");
  EXPECT_EQ(md.variables[5].type, Type::Int8);
  EXPECT_EQ(md.variables[5].variability, Variability::Tunable);
  EXPECT_EQ(md.variables[6].type, Type::String);
  EXPECT_EQ(md.variables[6].start, std::vector<std::string>{"hello world"});
  EXPECT_EQ(md.variables[7].type, Type::Enumeration);
  EXPECT_EQ(md.variables[7].variability, Variability::Discrete);  // the default of a non-float
  EXPECT_EQ(md.variables[9].type, Type::Clock);
  ASSERT_EQ(md.outputs.size(), 2u);
  EXPECT_EQ(md.outputs[1].variable, 7u);
  EXPECT_EQ(md.outputs[1].dependencies, (std::vector<std::size_t>{4, 5}));
  ASSERT_EQ(md.continuous_state_derivatives.size(), 1u);
  EXPECT_EQ(md.continuous_state_derivatives[0].variable, 3u);
  ASSERT_EQ(md.event_indicators.size(), 1u);
  EXPECT_EQ(md.event_indicators[0].variable, 8u);
  EXPECT_EQ(md.number_of_event_indicators, 2u);  // z has two elements
}

TEST(ModelDescription, ScheduledExecutionOnlyIsRead) {
  const ModelDescription md = parseModelDescription(
      R"(<fmiModelDescription fmiVersion="3.0" modelName="C" instantiationToken="t">
<ScheduledExecution modelIdentifier="C"/><ModelVariables/></fmiModelDescription>)",
      kOrigin);
  EXPECT_TRUE(md.scheduled_execution.present);
  EXPECT_FALSE(md.model_exchange.present);
  EXPECT_FALSE(md.co_simulation.present);
}

// The error of parsing `xml`, which must be an Error(Fmu) located at `line`.
std::string failure(const std::string& xml, int line, const ModelDescriptionLimits& limits = {}) {
  try {
    parseModelDescription(xml, kOrigin, limits);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Fmu) << e.what();
    EXPECT_EQ(e.exitCode(), 2);
    EXPECT_EQ(e.where().file, std::string(kOrigin) + ":" + std::to_string(line)) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(std::string(kOrigin) + ":" + std::to_string(line) + ": ", 0), 0u) << e.what();
    return e.message();
  }
  ADD_FAILURE() << "no error for:\n" << xml;
  return "";
}

// An FMI 2 document whose <ModelVariables> (from line 3) are `variables`, then `structure`.
std::string fmi2(const std::string& variables, const std::string& structure = "") {
  return "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n"
         "<CoSimulation modelIdentifier=\"m\"/>\n<ModelVariables>\n" + variables +
         "</ModelVariables>\n" + structure + "</fmiModelDescription>\n";
}
std::string fmi3(const std::string& variables, const std::string& structure = "") {
  return "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"M\" instantiationToken=\"g\">\n"
         "<CoSimulation modelIdentifier=\"m\"/>\n<ModelVariables>\n" + variables +
         "</ModelVariables>\n" + structure + "</fmiModelDescription>\n";
}
const std::string kReal = "<ScalarVariable name=\"a\" valueReference=\"1\"><Real/></ScalarVariable>\n";

TEST(ModelDescription, MalformedXmlIsLocated) {
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\"\nmodelName=\"M\" guid=\"g\">\n<ModelVariables>\n</ModelVar>\n", 4)
                .find("malformed XML"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<ModelVariables>\n", 3).find("malformed XML"),
            std::string::npos);
  EXPECT_NE(failure("", 1).find("XML"), std::string::npos);
  EXPECT_NE(failure("<other/>", 1).find("<fmiModelDescription> expected"), std::string::npos);
}

TEST(ModelDescription, RootAttributes) {
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"1.0\" modelName=\"M\" guid=\"g\"/>", 1).find("fmiVersion \"1.0\" is not supported"),
            std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\"/>", 1).find("'guid'"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"3.0\" modelName=\"M\" guid=\"g\"/>", 1).find("'instantiationToken'"),
            std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" guid=\"g\"/>", 1).find("'modelName'"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<CoSimulation modelIdentifier=\"m\"/>\n</fmiModelDescription>", 1)
                .find("no <ModelVariables>"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<ModelVariables/>\n</fmiModelDescription>", 1)
                .find("no interface"), std::string::npos);
}

TEST(ModelDescription, InterfaceAttributes) {
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<CoSimulation modelIdentifier=\"../evil\"/>\n"
                    "<ModelVariables/></fmiModelDescription>", 2).find("a C identifier expected"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<CoSimulation/>\n"
                    "<ModelVariables/></fmiModelDescription>", 2).find("'modelIdentifier'"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n\n<CoSimulation modelIdentifier=\"m\" canGetAndSetFMUstate=\"yes\"/>\n"
                    "<ModelVariables/></fmiModelDescription>", 3).find("true or false expected"), std::string::npos);
  EXPECT_NE(failure("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n<DefaultExperiment stopTime=\"ten\"/>\n"
                    "<ModelVariables/></fmiModelDescription>", 2).find("a number expected"), std::string::npos);
}

TEST(ModelDescription, VariableAttributes) {
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\"><Real/></ScalarVariable>\n"), 4).find("'valueReference'"), std::string::npos);
  EXPECT_NE(failure(fmi2("\n<ScalarVariable valueReference=\"1\"><Real/></ScalarVariable>\n"), 5).find("'name'"), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"-1\"><Real/></ScalarVariable>\n"), 4).find("unsigned integer"),
            std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"4294967296\"><Real/></ScalarVariable>\n"), 4).find("unsigned integer"),
            std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" causality=\"sideways\"><Real/></ScalarVariable>\n"), 4)
                .find("causality \"sideways\""), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" causality=\"structuralParameter\"><Real/></ScalarVariable>\n"), 4)
                .find("causality \"structuralParameter\""), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" variability=\"often\"><Real/></ScalarVariable>\n"), 4)
                .find("variability \"often\""), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" initial=\"maybe\"><Real/></ScalarVariable>\n"), 4)
                .find("initial \"maybe\""), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\"/>\n"), 4).find("no type element"), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" variability=\"continuous\"><Integer/></ScalarVariable>\n"), 4)
                .find("only Real variables"), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\"><Enumeration/></ScalarVariable>\n"), 4).find("declaredType"),
            std::string::npos);
  EXPECT_NE(failure(fmi2("<Variable name=\"a\" valueReference=\"1\"/>\n"), 4).find("<ScalarVariable> expected"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float65 name=\"a\" valueReference=\"1\"/>\n"), 4).find("a variable element"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Int32 name=\"a\" valueReference=\"1\" variability=\"continuous\"/>\n"), 4).find("only Float32 and Float64"),
            std::string::npos);
  EXPECT_NE(failure(fmi3("<String name=\"a\" valueReference=\"1\" start=\"x\"/>\n"), 4).find("<Start value"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\" start=\"1 2\"/>\n"), 4).find("scalar variable 'a' has 2 start values"),
            std::string::npos);
}

TEST(ModelDescription, NamesAndValueReferences) {
  EXPECT_NE(failure(fmi2(kReal + "<ScalarVariable name=\"a\" valueReference=\"2\"><Real/></ScalarVariable>\n"), 5)
                .find("a second variable named 'a' (the first is at line 4)"), std::string::npos);
  // FMI 2: the same reference in another type is another variable; in the same type an alias,
  // of which only one may have a start value.
  EXPECT_NO_THROW(parseModelDescription(fmi2(kReal + "<ScalarVariable name=\"b\" valueReference=\"1\"><Integer/></ScalarVariable>\n"), kOrigin));
  EXPECT_NO_THROW(parseModelDescription(fmi2(kReal + "<ScalarVariable name=\"b\" valueReference=\"1\"><Real start=\"1\"/></ScalarVariable>\n"), kOrigin));
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\"><Real start=\"2\"/></ScalarVariable>\n"
                         "<ScalarVariable name=\"b\" valueReference=\"1\"><Real start=\"1\"/></ScalarVariable>\n"), 5)
                .find("alias of 'a'"), std::string::npos);
  // Enumeration shares Integer's references.
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\"><Integer start=\"2\"/></ScalarVariable>\n"
                         "<ScalarVariable name=\"b\" valueReference=\"1\"><Enumeration declaredType=\"E\" start=\"1\"/></ScalarVariable>\n"), 5)
                .find("alias of 'a'"), std::string::npos);
  // FMI 3: unique over all types.
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\"/>\n<Int32 name=\"b\" valueReference=\"1\"/>\n"), 5)
                .find("value references must be unique"), std::string::npos);
}

TEST(ModelDescription, References) {
  EXPECT_NE(failure(fmi2(kReal, "<ModelStructure><Outputs>\n<Unknown index=\"2\"/>\n</Outputs></ModelStructure>\n"), 7)
                .find("index 2 of <Unknown>: no such variable (1 to 1 expected)"), std::string::npos);
  EXPECT_NE(failure(fmi2(kReal, "<ModelStructure><Outputs>\n<Unknown index=\"0\"/>\n</Outputs></ModelStructure>\n"), 7)
                .find("no such variable"), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" causality=\"output\"><Real/></ScalarVariable>\n",
                         "<ModelStructure><Outputs>\n<Unknown index=\"1\" dependencies=\"1 7\"/>\n</Outputs></ModelStructure>\n"), 7)
                .find("dependency 7"), std::string::npos);
  EXPECT_NE(failure(fmi2(kReal, "<ModelStructure><Outputs>\n<Unknown index=\"1\"/>\n</Outputs></ModelStructure>\n"), 4)
                .find("listed in <ModelStructure> as an output but its causality is local"), std::string::npos);
  EXPECT_NE(failure(fmi2(kReal, "<ModelStructure><Derivatives>\n<Unknown index=\"1\"/>\n</Derivatives></ModelStructure>\n"), 4)
                .find("has no derivative attribute"), std::string::npos);
  EXPECT_NE(failure(fmi2(kReal + "<ScalarVariable name=\"b\" valueReference=\"2\"><Real derivative=\"9\"/></ScalarVariable>\n"), 5)
                .find("derivative=\"9\""), std::string::npos);
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"n\" valueReference=\"1\"><Integer/></ScalarVariable>\n"
                         "<ScalarVariable name=\"b\" valueReference=\"2\"><Real derivative=\"1\"/></ScalarVariable>\n"), 5)
                .find("cannot be a continuous state"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\"/>\n<Float64 name=\"b\" valueReference=\"2\" derivative=\"5\"/>\n"), 5)
                .find("no variable has this value reference"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\"/>\n", "<ModelStructure>\n<Output valueReference=\"3\"/>\n</ModelStructure>\n"), 7)
                .find("valueReference 3 of <Output>: no variable has it"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\"/>\n", "<ModelStructure>\n<Outputs/>\n</ModelStructure>\n"), 7)
                .find("<Outputs> in <ModelStructure>"), std::string::npos);
}

TEST(ModelDescription, Dimensions) {
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\" start=\"1 2\">\n<Dimension start=\"3\"/></Float64>\n"), 4)
                .find("of 3 elements has 2 start values"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\">\n<Dimension/></Float64>\n"), 5)
                .find("exactly one of 'start' and 'valueReference'"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\">\n<Dimension valueReference=\"9\"/></Float64>\n"), 5)
                .find("no variable has this value reference"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"p\" valueReference=\"2\" causality=\"parameter\" variability=\"fixed\" start=\"3\"/>\n"
                         "<Float64 name=\"a\" valueReference=\"1\">\n<Dimension valueReference=\"2\"/></Float64>\n"), 6)
                .find("not a scalar integer structural parameter"), std::string::npos);
  ModelDescriptionLimits small;
  small.max_array_elements = 100;
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\">\n<Dimension start=\"10\"/><Dimension start=\"11\"/></Float64>\n"), 4, small)
                .find("more than 100 elements"), std::string::npos);
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\">\n<Dimension start=\"101\"/></Float64>\n"), 5, small)
                .find("more than the limit 100"), std::string::npos);
  // A huge product that would overflow size_t is caught by the same limit.
  EXPECT_NE(failure(fmi3("<Float64 name=\"a\" valueReference=\"1\">\n<Dimension start=\"4000000000\"/><Dimension start=\"4000000000\"/>"
                         "<Dimension start=\"4000000000\"/></Float64>\n"), 5)
                .find("more than the limit"), std::string::npos);
}

TEST(ModelDescription, Limits) {
  ModelDescriptionLimits small;
  small.max_variables = 2;
  EXPECT_NE(failure(fmi2(kReal + "<ScalarVariable name=\"b\" valueReference=\"2\"><Real/></ScalarVariable>\n"
                             "<ScalarVariable name=\"c\" valueReference=\"3\"><Real/></ScalarVariable>\n"), 6, small)
                .find("more than 2 variables"), std::string::npos);
  small.max_depth = 5;
  EXPECT_NE(failure(fmi2(kReal + "<ScalarVariable name=\"b\" valueReference=\"2\"><Real><a>\n<b/></a></Real></ScalarVariable>\n"), 6, small)
                .find("nested more than 5 deep"), std::string::npos);
  // The default depth limit holds for a deeply nested annotation (the reader's tag stack grows with it).
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"b\" valueReference=\"2\"><Real/>" + deep), 4).find("nested more than 64 deep"),
            std::string::npos);
  small = {};
  small.max_dependencies = 3;
  EXPECT_NE(failure(fmi2("<ScalarVariable name=\"a\" valueReference=\"1\" causality=\"output\"><Real/></ScalarVariable>\n",
                         "<ModelStructure><Outputs>\n<Unknown index=\"1\" dependencies=\"1 1 1 1\"/>\n</Outputs></ModelStructure>\n"), 7, small)
                .find("more than 3 dependencies"), std::string::npos);
}

// Entities that expand to more and more (the "billion laughs"): the reader's expansion limit ends
// them with an error instead of gigabytes.
TEST(ModelDescription, EntityExpansionIsBounded) {
  std::string dtd = "<?xml version=\"1.0\"?>\n<!DOCTYPE fmiModelDescription [\n<!ENTITY e0 \"lollollollollollollollollollol\">\n";
  for (int i = 1; i < 10; ++i) {
    dtd += "<!ENTITY e" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k) dtd += "&e" + std::to_string(i - 1) + ";";
    dtd += "\">\n";
  }
  dtd += "]>\n";  // line 13
  const std::string xml = dtd + "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"&e9;\" guid=\"g\">\n"
                                "<CoSimulation modelIdentifier=\"m\"/><ModelVariables/></fmiModelDescription>\n";
  try {
    const ModelDescription md = parseModelDescription(xml, kOrigin);
    EXPECT_LT(md.model_name.size(), 1000000u);
    ADD_FAILURE() << "accepted, model name of " << md.model_name.size() << " characters";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Fmu);
    EXPECT_NE(e.message().find("malformed XML"), std::string::npos) << e.what();
  }
}

TEST(ModelDescription, PortName) {
  EXPECT_EQ(portName("der(x)"), "der_x_");
  EXPECT_EQ(portName("a.b[1]"), "a_b_1_");
  EXPECT_EQ(portName("Float64_continuous_input"), "Float64_continuous_input");
  EXPECT_EQ(portName("h ft"), "h_ft");
  EXPECT_EQ(portName("\xc3\xa4"), "__");  // UTF-8 bytes, each replaced
}

}  // namespace

namespace {

// The Reference FMUs' model descriptions (../shared/reference-fmus, when present): every one
// is read, and BouncingBall's values are those written in its FMI2.xml and FMI3.xml.
const std::filesystem::path kReference = std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / ".." / "shared" / "reference-fmus";

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ModelDescription, ReadsEveryReferenceFmu) {
  if (!std::filesystem::is_directory(kReference)) GTEST_SKIP() << "no Reference FMUs at " << kReference;
  int read = 0;
  for (const auto& model : std::filesystem::directory_iterator(kReference)) {
    for (const char* file : {"FMI2.xml", "FMI3.xml"}) {
      const auto p = model.path() / file;
      if (!std::filesystem::exists(p)) continue;
      const ModelDescription md = parseModelDescription(readText(p), p.string());
      const Interface& any = md.co_simulation.present ? md.co_simulation
                             : md.model_exchange.present ? md.model_exchange : md.scheduled_execution;
      EXPECT_EQ(any.model_identifier, model.path().filename().string()) << p;
      EXPECT_FALSE(md.variables.empty()) << p;
      ++read;
    }
  }
  EXPECT_EQ(read, 12);  // 5 FMI 2 and 7 FMI 3 model descriptions in this copy
}

TEST(ModelDescription, ReferenceBouncingBall) {
  if (!std::filesystem::is_directory(kReference)) GTEST_SKIP() << "no Reference FMUs at " << kReference;
  for (const char* file : {"FMI2.xml", "FMI3.xml"}) {
    const auto p = kReference / "BouncingBall" / file;
    const ModelDescription md = parseModelDescription(readText(p), p.string());
    EXPECT_EQ(md.instantiation_token, "{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}");
    EXPECT_EQ(md.number_of_event_indicators, 1u);
    EXPECT_EQ(md.model_exchange.model_identifier, "BouncingBall");
    EXPECT_TRUE(md.co_simulation.can_handle_variable_step);
    EXPECT_EQ(md.default_experiment.stop_time, 3.0);
    EXPECT_EQ(md.default_experiment.step_size, 1e-2);
    ASSERT_EQ(md.variables.size(), 8u);
    const int h = md.find("h"), dv = md.find("der(v)"), g = md.find("g");
    ASSERT_GE(h, 0);
    ASSERT_GE(dv, 0);
    EXPECT_EQ(md.variables[h].start, std::vector<std::string>{"1"});
    EXPECT_EQ(md.variables[h].unit, "m");
    EXPECT_EQ(md.variables[g].start, std::vector<std::string>{"-9.81"});
    EXPECT_EQ(md.variables[g].variability, Variability::Fixed);
    EXPECT_EQ(md.variables[dv].derivative_of, std::optional<std::size_t>(md.find("v")));
    EXPECT_EQ(md.variables[dv].unit, "m/s2");
    ASSERT_EQ(md.outputs.size(), 2u);
    ASSERT_EQ(md.continuous_state_derivatives.size(), 2u);
    EXPECT_EQ(md.continuous_state_derivatives[1].variable, static_cast<std::size_t>(dv));
    EXPECT_EQ(md.continuous_state_derivatives[1].dependencies, std::vector<std::size_t>{static_cast<std::size_t>(g)});
  }
}

}  // namespace
