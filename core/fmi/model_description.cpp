// modelDescription.xml (FMI 2.0 and 3.0) with QXmlStreamReader: one pass that reads the elements
// into ModelDescription, then the checks that need all of it (references, dimensions, interfaces).
#include "superblock/fmi/model_description.hpp"

#include <charconv>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include <QByteArray>
#include <QXmlStreamReader>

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

namespace {

bool isFloat(Type t) { return t == Type::Float64 || t == Type::Float32; }
bool isInteger(Type t) {
  return t == Type::Int8 || t == Type::UInt8 || t == Type::Int16 || t == Type::UInt16 || t == Type::Int32 ||
         t == Type::UInt32 || t == Type::Int64 || t == Type::UInt64 || t == Type::Enumeration;
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < s.size() && !(s[j] == ' ' || s[j] == '\t' || s[j] == '\n' || s[j] == '\r')) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// A model identifier names the binary file and prefixes C functions: a C identifier, so that it
// cannot name a path outside binaries/<platform>/.
bool isIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 200) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

class Reader {
 public:
  Reader(std::string_view xml, const std::string& origin, const ModelDescriptionLimits& limits)
      : bytes_(QByteArray::fromRawData(xml.data(), static_cast<qsizetype>(xml.size()))),
        xml_(bytes_),
        origin_(origin),
        limits_(limits) {}

  ModelDescription read();

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw Error(ErrorCode::Fmu, Location{origin_ + ":" + std::to_string(line)}, what);
  }
  int line() const { return static_cast<int>(xml_.lineNumber()); }
  std::string tag() const { return xml_.name().toString().toStdString(); }

  std::optional<std::string> attr(const char* name) const {
    const auto a = xml_.attributes();
    const QLatin1StringView key(name);
    if (!a.hasAttribute(key)) return std::nullopt;
    return a.value(key).toString().toStdString();
  }
  std::string required(const char* name) const {
    auto v = attr(name);
    if (!v) fail(line(), "<" + tag() + "> has no attribute '" + name + "'");
    return *v;
  }
  bool flag(const char* name) const {
    const auto v = attr(name);
    if (!v) return false;
    const auto t = trim(*v);
    if (t == "true" || t == "1") return true;
    if (t == "false" || t == "0") return false;
    fail(line(), "attribute " + std::string(name) + "=\"" + *v + "\" of <" + tag() + ">: true or false expected");
  }
  template <class T>
  static std::optional<T> parseUnsigned(std::string_view text) {
    const auto t = trim(text);
    T value{};
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || ec != std::errc{} || end != t.data() + t.size()) return std::nullopt;
    return value;
  }
  template <class T>
  T unsignedNumber(std::string_view text, const char* what) const {
    const auto value = parseUnsigned<T>(text);
    if (!value)
      fail(line(), std::string(what) + " '" + std::string(text) + "' of <" + tag() + ">: an unsigned integer expected");
    return *value;
  }
  std::optional<double> real(const char* name) const {
    const auto v = attr(name);
    if (!v) return std::nullopt;
    const auto t = std::string(trim(*v));
    char* end = nullptr;
    const double d = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size())
      fail(line(), "attribute " + std::string(name) + "=\"" + *v + "\" of <" + tag() + ">: a number expected");
    return d;
  }
  // The next token; counts the element nesting against the limit (the reader's own tag stack
  // grows with it).
  QXmlStreamReader::TokenType next();
  // Reads to the next start element inside the current one; false at the current one's end.
  bool nextChild();
  // Reads past the end of the current element.
  void skip();
  [[noreturn]] void failXml() const;

  void readInterface(Interface& which);
  void readTypeDefinitions();
  void readDefaultExperiment();
  void readVariables();
  void readVariable2();
  void readVariable3();
  void readStructure();
  void readUnknown2(std::vector<Unknown>& into);
  void readUnknown3(std::vector<Unknown>& into);
  void resolve();

  Causality causality(const std::string& s) const;
  Variability variability(const std::string& s) const;
  Initial initial(const std::string& s) const;

  QByteArray bytes_;
  QXmlStreamReader xml_;
  const std::string& origin_;
  ModelDescriptionLimits limits_;
  ModelDescription md_;
  std::map<std::string, std::string> type_units_;      // declared type -> unit
  std::vector<std::string> derivative_refs_;           // per variable: the derivative attribute or ""
  std::vector<int> derivative_lines_;
  struct DimensionRef { std::size_t variable, slot; std::optional<std::uint64_t> start; std::uint32_t vr; int line; };
  std::vector<DimensionRef> dimension_refs_;
  std::unordered_map<std::uint32_t, std::size_t> by_vr_;  // FMI 3: value reference -> variable
  int depth_ = 0;
  int root_line_ = 1;
  std::vector<bool> has_start_;
  std::size_t dependency_count_ = 0;
};

QXmlStreamReader::TokenType Reader::next() {
  const auto token = xml_.readNext();
  if (token == QXmlStreamReader::StartElement) {
    if (++depth_ > limits_.max_depth)
      fail(line(), "elements nested more than " + std::to_string(limits_.max_depth) + " deep (the limit)");
  } else if (token == QXmlStreamReader::EndElement) {
    --depth_;
  }
  return token;
}

void Reader::failXml() const {
  if (xml_.hasError()) fail(line(), "malformed XML: " + xml_.errorString().toStdString());
  fail(line(), "malformed XML: the document ends inside an element");
}

bool Reader::nextChild() {
  while (!xml_.atEnd()) {
    const auto token = next();
    if (token == QXmlStreamReader::StartElement) return true;
    if (token == QXmlStreamReader::EndElement) return false;
  }
  failXml();
}

void Reader::skip() {
  const int outside = depth_ - 1;
  while (depth_ > outside) {
    if (xml_.atEnd()) failXml();
    next();
  }
}

Causality Reader::causality(const std::string& s) const {
  if (s == "parameter") return Causality::Parameter;
  if (s == "calculatedParameter") return Causality::CalculatedParameter;
  if (s == "input") return Causality::Input;
  if (s == "output") return Causality::Output;
  if (s == "local") return Causality::Local;
  if (s == "independent") return Causality::Independent;
  if (s == "structuralParameter" && md_.version == Version::Fmi3) return Causality::StructuralParameter;
  fail(line(), "causality \"" + s + "\" of <" + tag() + ">: one of parameter, calculatedParameter, input, output, local, independent" +
                   (md_.version == Version::Fmi3 ? ", structuralParameter" : "") + " expected");
}

Variability Reader::variability(const std::string& s) const {
  if (s == "constant") return Variability::Constant;
  if (s == "fixed") return Variability::Fixed;
  if (s == "tunable") return Variability::Tunable;
  if (s == "discrete") return Variability::Discrete;
  if (s == "continuous") return Variability::Continuous;
  fail(line(), "variability \"" + s + "\" of <" + tag() + ">: one of constant, fixed, tunable, discrete, continuous expected");
}

Initial Reader::initial(const std::string& s) const {
  if (s == "exact") return Initial::Exact;
  if (s == "approx") return Initial::Approx;
  if (s == "calculated") return Initial::Calculated;
  fail(line(), "initial \"" + s + "\" of <" + tag() + ">: one of exact, approx, calculated expected");
}

ModelDescription Reader::read() {
  // The root element.
  bool root = false;
  while (!xml_.atEnd()) {
    if (next() == QXmlStreamReader::StartElement) {
      root = true;
      break;
    }
  }
  if (!root) {
    if (xml_.hasError()) fail(line(), "malformed XML: " + xml_.errorString().toStdString());
    fail(line(), "no XML element (an <fmiModelDescription> expected)");
  }
  if (tag() != "fmiModelDescription") fail(line(), "root element <" + tag() + ">: <fmiModelDescription> expected");
  md_.fmi_version = required("fmiVersion");
  if (md_.fmi_version == "2.0") {
    md_.version = Version::Fmi2;
  } else if (md_.fmi_version == "3.0") {
    md_.version = Version::Fmi3;
  } else {
    fail(line(), "fmiVersion \"" + md_.fmi_version + "\" is not supported (2.0 or 3.0 expected)");
  }
  const bool v2 = md_.version == Version::Fmi2;
  md_.model_name = required("modelName");
  md_.instantiation_token = required(v2 ? "guid" : "instantiationToken");
  md_.description = attr("description").value_or("");
  md_.generation_tool = attr("generationTool").value_or("");
  if (v2) {
    if (auto n = attr("numberOfEventIndicators")) {
      md_.number_of_event_indicators = unsignedNumber<std::size_t>(*n, "numberOfEventIndicators");
      if (md_.number_of_event_indicators > limits_.max_variables)
        fail(line(), "numberOfEventIndicators " + *n + " is more than the limit " + std::to_string(limits_.max_variables));
    }
  }
  root_line_ = line();
  bool saw_variables = false;
  while (nextChild()) {
    const std::string t = tag();
    if (t == "ModelExchange") {
      readInterface(md_.model_exchange);
    } else if (t == "CoSimulation") {
      readInterface(md_.co_simulation);
    } else if (t == "ScheduledExecution" && !v2) {
      readInterface(md_.scheduled_execution);
    } else if (t == "TypeDefinitions") {
      readTypeDefinitions();
    } else if (t == "DefaultExperiment") {
      readDefaultExperiment();
    } else if (t == "ModelVariables") {
      if (saw_variables) fail(line(), "a second <ModelVariables>");
      saw_variables = true;
      readVariables();
    } else if (t == "ModelStructure") {
      readStructure();
    } else {
      skip();  // UnitDefinitions, LogCategories, VendorAnnotations, Annotations: not used
    }
  }
  // Anything after the root (a second root is malformed XML) or a truncated document.
  while (!xml_.atEnd()) xml_.readNext();
  if (xml_.hasError()) fail(line(), "malformed XML: " + xml_.errorString().toStdString());
  if (!saw_variables) fail(root_line_, "no <ModelVariables>");
  resolve();
  return std::move(md_);
}

void Reader::readInterface(Interface& which) {
  if (which.present) fail(line(), "a second <" + tag() + ">");
  which.present = true;
  which.model_identifier = required("modelIdentifier");
  if (!isIdentifier(which.model_identifier))
    fail(line(), "modelIdentifier \"" + which.model_identifier + "\" of <" + tag() +
                     ">: a C identifier expected (letters, digits, '_'; it names the binary)");
  const bool v2 = md_.version == Version::Fmi2;
  which.needs_execution_tool = flag("needsExecutionTool");
  which.can_be_instantiated_only_once_per_process = flag("canBeInstantiatedOnlyOncePerProcess");
  which.can_get_and_set_state = flag(v2 ? "canGetAndSetFMUstate" : "canGetAndSetFMUState");
  which.provides_directional_derivatives = flag(v2 ? "providesDirectionalDerivative" : "providesDirectionalDerivatives");
  if (tag() == "CoSimulation") {
    which.can_handle_variable_step = flag("canHandleVariableCommunicationStepSize");
    if (!v2) which.has_event_mode = flag("hasEventMode");
  }
  skip();
}

void Reader::readTypeDefinitions() {
  const bool v2 = md_.version == Version::Fmi2;
  while (nextChild()) {
    if (v2) {
      if (tag() != "SimpleType") { skip(); continue; }
      const std::string name = required("name");
      while (nextChild()) {
        if (tag() == "Real") {
          if (auto u = attr("unit")) type_units_[name] = *u;
        }
        skip();
      }
    } else {
      if (tag() == "Float64Type" || tag() == "Float32Type") {
        const std::string name = required("name");
        if (auto u = attr("unit")) type_units_[name] = *u;
      }
      skip();
    }
  }
}

void Reader::readDefaultExperiment() {
  auto& e = md_.default_experiment;
  e.start_time = real("startTime");
  e.stop_time = real("stopTime");
  e.tolerance = real("tolerance");
  e.step_size = real("stepSize");
  skip();
}

void Reader::readVariables() {
  while (nextChild()) {
    if (md_.variables.size() >= limits_.max_variables)
      fail(line(), "more than " + std::to_string(limits_.max_variables) + " variables (the limit)");
    if (md_.version == Version::Fmi2) {
      if (tag() != "ScalarVariable") fail(line(), "<" + tag() + "> in <ModelVariables>: <ScalarVariable> expected");
      readVariable2();
    } else {
      readVariable3();
    }
  }
  if (md_.version == Version::Fmi3) {
    by_vr_.reserve(md_.variables.size());
    for (std::size_t i = 0; i < md_.variables.size(); ++i) by_vr_.emplace(md_.variables[i].vr, i);
  }
}

void Reader::readVariable2() {
  Variable v;
  v.line = line();
  v.name = required("name");
  v.vr = unsignedNumber<std::uint32_t>(required("valueReference"), "valueReference");
  v.description = attr("description").value_or("");
  const auto c = attr("causality");
  const auto var = attr("variability");
  const auto ini = attr("initial");
  if (c) v.causality = causality(*c);
  if (ini) v.initial = initial(*ini);
  std::string derivative;
  int derivative_line = 0;
  bool typed = false;
  while (nextChild()) {
    const std::string t = tag();
    Type type{};
    if (t == "Real") type = Type::Float64;
    else if (t == "Integer") type = Type::Int32;
    else if (t == "Boolean") type = Type::Boolean;
    else if (t == "String") type = Type::String;
    else if (t == "Enumeration") type = Type::Enumeration;
    else { skip(); continue; }  // Annotations
    if (typed) fail(line(), "variable '" + v.name + "' has a second type element <" + t + ">");
    typed = true;
    v.type = type;
    v.declared_type = attr("declaredType").value_or("");
    if (t == "Enumeration" && v.declared_type.empty())
      fail(line(), "<Enumeration> of variable '" + v.name + "' has no attribute 'declaredType'");
    if (auto s = attr("start")) v.start.push_back(*s);
    if (type == Type::Float64) {
      v.unit = attr("unit").value_or("");
      if (auto d = attr("derivative")) {
        derivative = *d;
        derivative_line = line();
      }
    }
    skip();
  }
  if (!typed)
    fail(v.line, "variable '" + v.name + "' has no type element (<Real>, <Integer>, <Boolean>, <String> or <Enumeration>)");
  if (var) {
    v.variability = variability(*var);
  } else {
    v.variability = v.type == Type::Float64 ? Variability::Continuous : Variability::Discrete;
  }
  if (v.variability == Variability::Continuous && v.type != Type::Float64)
    fail(v.line, "variable '" + v.name + "' of type " + toString(v.type) + " is continuous: only Real variables can be");
  if (v.unit.empty() && !v.declared_type.empty()) {
    if (auto u = type_units_.find(v.declared_type); u != type_units_.end()) v.unit = u->second;
  }
  derivative_refs_.push_back(derivative);
  derivative_lines_.push_back(derivative_line);
  has_start_.push_back(!v.start.empty());
  md_.variables.push_back(std::move(v));
}

void Reader::readVariable3() {
  static const std::unordered_map<std::string, Type> types = {
      {"Float64", Type::Float64}, {"Float32", Type::Float32}, {"Int8", Type::Int8},     {"UInt8", Type::UInt8},
      {"Int16", Type::Int16},     {"UInt16", Type::UInt16},   {"Int32", Type::Int32},   {"UInt32", Type::UInt32},
      {"Int64", Type::Int64},     {"UInt64", Type::UInt64},   {"Boolean", Type::Boolean}, {"String", Type::String},
      {"Binary", Type::Binary},   {"Enumeration", Type::Enumeration}, {"Clock", Type::Clock}};
  const std::string t = tag();
  const auto found = types.find(t);
  if (found == types.end())
    fail(line(), "<" + t + "> in <ModelVariables>: a variable element (<Float64>, <Int32>, <Boolean>, ...) expected");
  Variable v;
  v.type = found->second;
  v.line = line();
  v.name = required("name");
  v.vr = unsignedNumber<std::uint32_t>(required("valueReference"), "valueReference");
  v.description = attr("description").value_or("");
  v.declared_type = attr("declaredType").value_or("");
  if (v.type == Type::Enumeration && v.declared_type.empty())
    fail(line(), "<Enumeration> variable '" + v.name + "' has no attribute 'declaredType'");
  if (auto c = attr("causality")) v.causality = causality(*c);
  if (auto var = attr("variability")) {
    v.variability = variability(*var);
  } else {
    v.variability = isFloat(v.type) ? Variability::Continuous : Variability::Discrete;
  }
  if (v.variability == Variability::Continuous && !isFloat(v.type))
    fail(v.line, "variable '" + v.name + "' of type " + t + " is continuous: only Float32 and Float64 variables can be");
  if (auto ini = attr("initial")) v.initial = initial(*ini);
  if (isFloat(v.type)) v.unit = attr("unit").value_or("");
  std::string derivative;
  int derivative_line = 0;
  if (auto d = attr("derivative")) {
    if (!isFloat(v.type)) fail(line(), "variable '" + v.name + "' of type " + t + " has a derivative attribute");
    derivative = *d;
    derivative_line = line();
  }
  const auto start = attr("start");
  if (start) {
    if (v.type == Type::String || v.type == Type::Binary)
      fail(line(), "variable '" + v.name + "' of type " + t + ": its start values are <Start value=\"...\"/> elements, not an attribute");
    for (auto w : words(*start)) {
      if (v.start.size() >= limits_.max_array_elements)
        fail(line(), "variable '" + v.name + "' has more than " + std::to_string(limits_.max_array_elements) + " start values (the limit)");
      v.start.emplace_back(w);
    }
    if (v.start.empty()) fail(line(), "variable '" + v.name + "' has an empty start attribute");
  }
  const std::size_t index = md_.variables.size();
  while (nextChild()) {
    const std::string c = tag();
    if (c == "Dimension") {
      const auto s = attr("start");
      const auto r = attr("valueReference");
      if (s.has_value() == r.has_value())
        fail(line(), "<Dimension> of variable '" + v.name + "': exactly one of 'start' and 'valueReference' expected");
      DimensionRef d{index, v.dimensions.size(), std::nullopt, 0, line()};
      if (s) d.start = unsignedNumber<std::uint64_t>(*s, "start");
      else d.vr = unsignedNumber<std::uint32_t>(*r, "valueReference");
      if (dimension_refs_.size() >= limits_.max_variables)
        fail(line(), "more than " + std::to_string(limits_.max_variables) + " <Dimension> elements (the limit)");
      dimension_refs_.push_back(d);
      v.dimensions.push_back(0);  // resolved in resolve()
      skip();
    } else if (c == "Start" && (v.type == Type::String || v.type == Type::Binary)) {
      if (v.start.size() >= limits_.max_array_elements)
        fail(line(), "variable '" + v.name + "' has more than " + std::to_string(limits_.max_array_elements) + " start values (the limit)");
      v.start.push_back(required("value"));
      skip();
    } else {
      skip();  // Alias, Annotations, Item
    }
  }
  if (v.unit.empty() && !v.declared_type.empty()) {
    if (auto u = type_units_.find(v.declared_type); u != type_units_.end()) v.unit = u->second;
  }
  derivative_refs_.push_back(derivative);
  derivative_lines_.push_back(derivative_line);
  has_start_.push_back(!v.start.empty());
  md_.variables.push_back(std::move(v));
}

void Reader::readStructure() {
  const bool v2 = md_.version == Version::Fmi2;
  while (nextChild()) {
    const std::string t = tag();
    if (v2) {
      std::vector<Unknown>* list = t == "Outputs" ? &md_.outputs
                                   : t == "Derivatives" ? &md_.continuous_state_derivatives
                                   : t == "InitialUnknowns" ? &md_.initial_unknowns
                                                            : nullptr;
      if (!list) fail(line(), "<" + t + "> in <ModelStructure>: <Outputs>, <Derivatives> or <InitialUnknowns> expected");
      while (nextChild()) {
        if (tag() != "Unknown") fail(line(), "<" + tag() + "> in <" + t + ">: <Unknown> expected");
        readUnknown2(*list);
      }
    } else {
      std::vector<Unknown>* list = t == "Output" ? &md_.outputs
                                   : t == "ContinuousStateDerivative" ? &md_.continuous_state_derivatives
                                   : t == "InitialUnknown" ? &md_.initial_unknowns
                                   : t == "EventIndicator" ? &md_.event_indicators
                                                           : nullptr;
      if (!list) {
        if (t == "ClockedState") { skip(); continue; }
        fail(line(), "<" + t + "> in <ModelStructure>: <Output>, <ContinuousStateDerivative>, <ClockedState>, "
                               "<InitialUnknown> or <EventIndicator> expected");
      }
      readUnknown3(*list);
    }
  }
}

// FMI 2: index and dependencies are 1-based indices of <ScalarVariable>s, checked in resolve().
void Reader::readUnknown2(std::vector<Unknown>& into) {
  Unknown u;
  const auto index = unsignedNumber<std::size_t>(required("index"), "index");
  if (index == 0 || index > md_.variables.size())
    fail(line(), "index " + std::to_string(index) + " of <Unknown>: no such variable (1 to " +
                     std::to_string(md_.variables.size()) + " expected)");
  u.variable = index - 1;
  if (auto d = attr("dependencies")) {
    std::vector<std::size_t> deps;
    for (auto w : words(*d)) {
      if (++dependency_count_ > limits_.max_dependencies)
        fail(line(), "more than " + std::to_string(limits_.max_dependencies) + " dependencies in <ModelStructure> (the limit)");
      const auto i = unsignedNumber<std::size_t>(w, "dependency");
      if (i == 0 || i > md_.variables.size())
        fail(line(), "dependency " + std::string(w) + " of <Unknown index=\"" + std::to_string(index) +
                         "\">: no such variable (1 to " + std::to_string(md_.variables.size()) + " expected)");
      deps.push_back(i - 1);
    }
    u.dependencies = std::move(deps);
  }
  skip();
  into.push_back(std::move(u));
}

// FMI 3: value references, mapped to variable indices.
void Reader::readUnknown3(std::vector<Unknown>& into) {
  Unknown u;
  const auto vr = unsignedNumber<std::uint32_t>(required("valueReference"), "valueReference");
  const auto find = [&](std::uint32_t r) -> std::optional<std::size_t> {
    const auto it = by_vr_.find(r);
    if (it == by_vr_.end()) return std::nullopt;
    return it->second;
  };
  const auto index = find(vr);
  if (!index) fail(line(), "valueReference " + std::to_string(vr) + " of <" + tag() + ">: no variable has it");
  u.variable = *index;
  if (auto d = attr("dependencies")) {
    std::vector<std::size_t> deps;
    for (auto w : words(*d)) {
      if (++dependency_count_ > limits_.max_dependencies)
        fail(line(), "more than " + std::to_string(limits_.max_dependencies) + " dependencies in <ModelStructure> (the limit)");
      const auto r = unsignedNumber<std::uint32_t>(w, "dependency");
      const auto i = find(r);
      if (!i) fail(line(), "dependency " + std::string(w) + " of <" + tag() + " valueReference=\"" + std::to_string(vr) +
                               "\">: no variable has this value reference");
      deps.push_back(*i);
    }
    u.dependencies = std::move(deps);
  }
  skip();
  into.push_back(std::move(u));
}

void Reader::resolve() {
  auto& vars = md_.variables;
  const bool v2 = md_.version == Version::Fmi2;
  if (!md_.model_exchange.present && !md_.co_simulation.present && !md_.scheduled_execution.present)
    fail(root_line_, "neither <ModelExchange> nor <CoSimulation>: the FMU has no interface");
  // Names and value references.
  std::unordered_map<std::string, std::size_t> names;
  // FMI 2: a value reference is unique per base type (Enumeration shares Integer's); variables of
  // one type with the same reference are aliases, of which at most one has a start value.
  // FMI 3: unique, aliases are <Alias> elements.
  std::map<std::pair<int, std::uint32_t>, std::size_t> refs;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Variable& v = vars[i];
    if (!names.emplace(v.name, i).second)
      fail(v.line, "a second variable named '" + v.name + "' (the first is at line " + std::to_string(vars[names[v.name]].line) + ")");
    const int kind = v2 ? (v.type == Type::Enumeration ? static_cast<int>(Type::Int32) : static_cast<int>(v.type)) : 0;
    const auto [it, fresh] = refs.emplace(std::make_pair(kind, v.vr), i);
    if (!fresh) {
      const Variable& first = vars[it->second];
      if (!v2)
        fail(v.line, "variable '" + v.name + "' has valueReference " + std::to_string(v.vr) + " of variable '" +
                         first.name + "' (line " + std::to_string(first.line) + "): value references must be unique");
      if (has_start_[i] && has_start_[it->second] && v.variability != Variability::Constant &&
          first.variability != Variability::Constant)
        fail(v.line, "variable '" + v.name + "' is an alias of '" + first.name + "' (valueReference " +
                         std::to_string(v.vr) + ") and both have a start value");
    }
  }
  // Dimensions (FMI 3): a fixed size or a structural parameter's (or constant's) start.
  for (const auto& d : dimension_refs_) {
    Variable& v = vars[d.variable];
    std::uint64_t size = 0;
    if (d.start) {
      size = *d.start;
    } else {
      const auto r = refs.find({0, d.vr});
      if (r == refs.end()) fail(d.line, "<Dimension valueReference=\"" + std::to_string(d.vr) + "\"> of '" + v.name + "': no variable has this value reference");
      const Variable& p = vars[r->second];
      if (!isInteger(p.type) || p.type == Type::Enumeration || p.start.size() != 1 || !p.dimensions.empty() ||
          !(p.causality == Causality::StructuralParameter || p.variability == Variability::Constant))
        fail(d.line, "<Dimension valueReference=\"" + std::to_string(d.vr) + "\"> of '" + v.name + "': variable '" + p.name +
                         "' is not a scalar integer structural parameter or constant with a start value");
      const auto n = parseUnsigned<std::uint64_t>(p.start.front());
      if (!n) fail(d.line, "<Dimension valueReference=\"" + std::to_string(d.vr) + "\"> of '" + v.name + "': the start value '" +
                               p.start.front() + "' of '" + p.name + "' is not an unsigned integer");
      size = *n;
    }
    if (size > limits_.max_array_elements)
      fail(d.line, "dimension " + std::to_string(size) + " of '" + v.name + "' is more than the limit " + std::to_string(limits_.max_array_elements));
    v.dimensions[d.slot] = static_cast<std::size_t>(size);
  }
  for (Variable& v : vars) {
    if (v.dimensions.empty()) {
      if (v.start.size() > 1) fail(v.line, "scalar variable '" + v.name + "' has " + std::to_string(v.start.size()) + " start values");
      continue;
    }
    std::size_t n = 1;
    for (std::size_t d : v.dimensions) {
      if (d != 0 && n > limits_.max_array_elements / d)
        fail(v.line, "array variable '" + v.name + "' has more than " + std::to_string(limits_.max_array_elements) + " elements (the limit)");
      n *= d;
    }
    if (!v.start.empty() && v.start.size() != n)
      fail(v.line, "array variable '" + v.name + "' of " + std::to_string(n) + " elements has " + std::to_string(v.start.size()) + " start values");
  }
  // Derivatives: FMI 2 a 1-based variable index, FMI 3 a value reference; of a Float variable.
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const std::string& ref = derivative_refs_[i];
    if (ref.empty()) continue;
    const int at = derivative_lines_[i];
    std::size_t state = 0;
    if (v2) {
      const std::size_t n = parseUnsigned<std::size_t>(ref).value_or(0);
      if (n == 0 || n > vars.size())
        fail(at, "derivative=\"" + ref + "\" of '" + vars[i].name + "': a variable index from 1 to " + std::to_string(vars.size()) + " expected");
      state = n - 1;
    } else {
      const auto r = parseUnsigned<std::uint32_t>(ref);
      const auto found = r ? refs.find({0, *r}) : refs.end();
      if (found == refs.end())
        fail(at, "derivative=\"" + ref + "\" of '" + vars[i].name + "': no variable has this value reference");
      state = found->second;
    }
    if (!isFloat(vars[state].type) || state == i)
      fail(at, "derivative=\"" + ref + "\" of '" + vars[i].name + "' names '" + vars[state].name + "', which cannot be a continuous state");
    vars[i].derivative_of = state;
  }
  for (const Unknown& u : md_.outputs)
    if (vars[u.variable].causality != Causality::Output)
      fail(vars[u.variable].line, "variable '" + vars[u.variable].name + "' is listed in <ModelStructure> as an output but its causality is " +
                                      toString(vars[u.variable].causality));
  for (const Unknown& u : md_.continuous_state_derivatives)
    if (!vars[u.variable].derivative_of)
      fail(vars[u.variable].line, "variable '" + vars[u.variable].name +
                                      "' is listed in <ModelStructure> as a state derivative but has no derivative attribute");
  if (!v2) {
    std::size_t n = 0;
    for (const Unknown& u : md_.event_indicators) n += vars[u.variable].size();
    md_.number_of_event_indicators = n;
  }
}

}  // namespace

ModelDescription parseModelDescription(std::string_view xml, const std::string& origin) {
  return parseModelDescription(xml, origin, ModelDescriptionLimits{});
}

ModelDescription parseModelDescription(std::string_view xml, const std::string& origin, const ModelDescriptionLimits& limits) {
  Reader reader(xml, origin, limits);
  return reader.read();
}

}  // namespace superblock::fmi
