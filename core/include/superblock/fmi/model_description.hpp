// The model description of an FMU (modelDescription.xml, FMI 2.0 and 3.0) as one structure for
// both versions. parseModelDescription reads and validates the XML; openFmu (archive.hpp) calls it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace superblock::fmi {

enum class Version { Fmi2, Fmi3 };
enum class Causality { Parameter, CalculatedParameter, Input, Output, Local, Independent, StructuralParameter };
enum class Variability { Constant, Fixed, Tunable, Discrete, Continuous };
enum class Type { Float64, Float32, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64,
                  Boolean, String, Binary, Enumeration, Clock };  // FMI 2: Real=Float64, Integer=Int32
enum class Initial { None, Exact, Approx, Calculated };

struct Variable {
  std::string name, description, unit, declared_type;
  std::uint32_t vr = 0;                       // value reference
  Causality causality = Causality::Local;
  Variability variability = Variability::Continuous;
  Type type = Type::Float64;
  Initial initial = Initial::None;
  std::vector<std::string> start;             // as written; FMI 3 arrays: one per element; empty: none
  std::vector<std::size_t> dimensions;        // FMI 3 arrays: resolved sizes (structural parameters' start); empty: scalar
  std::optional<std::size_t> derivative_of;   // index into variables of the state this is the derivative of
  int line = 0;                               // line in modelDescription.xml, for errors
  std::size_t size() const;                   // product of dimensions, 1 for a scalar
};

struct Unknown {                              // <ModelStructure> entry
  std::size_t variable = 0;                   // index into variables
  std::optional<std::vector<std::size_t>> dependencies;  // indices into variables; nullopt: depends on every input/state
};

struct Interface {
  bool present = false;
  std::string model_identifier;
  bool can_handle_variable_step = false, can_get_and_set_state = false,
       can_be_instantiated_only_once_per_process = false, needs_execution_tool = false,
       provides_directional_derivatives = false, has_event_mode = false;  // has_event_mode: FMI 3 CS
};

struct DefaultExperiment { std::optional<double> start_time, stop_time, tolerance, step_size; };

struct ModelDescription {
  Version version = Version::Fmi2;
  std::string fmi_version, model_name, instantiation_token /* FMI 2 guid */, description, generation_tool;
  Interface model_exchange, co_simulation;
  Interface scheduled_execution;               // FMI 3; read, not supported by the FMU block
  DefaultExperiment default_experiment;
  std::size_t number_of_event_indicators = 0;  // FMI 2 attribute, FMI 3: count of <EventIndicator> elements' sizes
  std::vector<Variable> variables;
  std::vector<Unknown> outputs, continuous_state_derivatives, initial_unknowns, event_indicators;
  // -1 when absent
  int find(std::string_view name) const;
};

// Limits of what a model description may declare, so that a small file cannot make a large
// structure (docs/reliability.md lists them).
struct ModelDescriptionLimits {
  std::size_t max_variables = 1000000;
  std::size_t max_array_elements = 1u << 24;  // elements of one FMI 3 array variable
  std::size_t max_dependencies = 1u << 24;    // all <ModelStructure> dependency indices together
  int max_depth = 64;                         // XML element nesting
};

// Parses and validates (well-formed XML, fmiVersion 2.0 or 3.0, required attributes, value
// references unique per type (FMI 2) / unique (FMI 3), indices in range, at most one interface
// missing). `origin` names the file in errors ("models/x.fmu: modelDescription.xml").
// Error(ErrorCode::Fmu) "<origin>:<line>: what is wrong" otherwise.
ModelDescription parseModelDescription(std::string_view xml, const std::string& origin);
ModelDescription parseModelDescription(std::string_view xml, const std::string& origin,
                                       const ModelDescriptionLimits& limits);

// The name of the FMU block's port for a variable: every character that is not [A-Za-z0-9_]
// replaced by '_' ("der(x)" -> "der_x_", "a.b[1]" -> "a_b_1_").
std::string portName(std::string_view variable_name);

// "parameter", "input", ... / "fixed", ... / "Float64", ... : the words of the standard (FMI 3).
const char* toString(Causality c);
const char* toString(Variability v);
const char* toString(Type t);
const char* toString(Initial i);

}  // namespace superblock::fmi
