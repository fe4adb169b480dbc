#include "superblock/fmi/model_description.hpp"

#include "superblock/sdk/error.hpp"

namespace superblock::fmi {

std::size_t Variable::size() const {
  std::size_t n = 1;
  for (std::size_t d : dimensions) n *= d;
  return n;
}

int ModelDescription::find(std::string_view name) const {
  for (std::size_t i = 0; i < variables.size(); ++i)
    if (variables[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string portName(std::string_view variable_name) {
  std::string s(variable_name);
  for (char& c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) c = '_';
  }
  return s;
}

const char* toString(Causality c) {
  switch (c) {
    case Causality::Parameter: return "parameter";
    case Causality::CalculatedParameter: return "calculatedParameter";
    case Causality::Input: return "input";
    case Causality::Output: return "output";
    case Causality::Local: return "local";
    case Causality::Independent: return "independent";
    case Causality::StructuralParameter: return "structuralParameter";
  }
  return "?";
}

const char* toString(Variability v) {
  switch (v) {
    case Variability::Constant: return "constant";
    case Variability::Fixed: return "fixed";
    case Variability::Tunable: return "tunable";
    case Variability::Discrete: return "discrete";
    case Variability::Continuous: return "continuous";
  }
  return "?";
}

const char* toString(Type t) {
  switch (t) {
    case Type::Float64: return "Float64";
    case Type::Float32: return "Float32";
    case Type::Int8: return "Int8";
    case Type::UInt8: return "UInt8";
    case Type::Int16: return "Int16";
    case Type::UInt16: return "UInt16";
    case Type::Int32: return "Int32";
    case Type::UInt32: return "UInt32";
    case Type::Int64: return "Int64";
    case Type::UInt64: return "UInt64";
    case Type::Boolean: return "Boolean";
    case Type::String: return "String";
    case Type::Binary: return "Binary";
    case Type::Enumeration: return "Enumeration";
    case Type::Clock: return "Clock";
  }
  return "?";
}

const char* toString(Initial i) {
  switch (i) {
    case Initial::None: return "";
    case Initial::Exact: return "exact";
    case Initial::Approx: return "approx";
    case Initial::Calculated: return "calculated";
  }
  return "?";
}

ModelDescription parseModelDescription(std::string_view xml, const std::string& origin) {
  return parseModelDescription(xml, origin, ModelDescriptionLimits{});
}

ModelDescription parseModelDescription(std::string_view, const std::string& origin, const ModelDescriptionLimits&) {
  throw Error(ErrorCode::Fmu, {}, origin + ": not implemented yet");
}

}  // namespace superblock::fmi
