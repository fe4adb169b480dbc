// superblock fmu info FILE.fmu [--json]: what an FMU declares (as FMPy's `fmpy info`), and the
// port names the FMU block gives its inputs and outputs.
#include <algorithm>
#include <charconv>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "superblock/fmi/archive.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::cli {

namespace {

using namespace superblock::fmi;
using fmi::Variable;  // not the diagram variable superblock::Variable
namespace fs = std::filesystem;

std::vector<std::string> platforms(const UnpackedFmu& u) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(u.dir / "binaries", ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory()) out.push_back(it->path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t elements(const ModelDescription& md, const std::vector<Unknown>& list) {
  std::size_t n = 0;
  for (const Unknown& u : list) n += md.variables[u.variable].size();
  return n;
}

bool hasPort(const Variable& v) { return v.causality == Causality::Input || v.causality == Causality::Output; }

nlohmann::json interfaceJson(const Interface& i, bool cs, bool v3) {
  nlohmann::json j = {{"modelIdentifier", i.model_identifier},
                      {"canGetAndSetFMUState", i.can_get_and_set_state},
                      {"canBeInstantiatedOnlyOncePerProcess", i.can_be_instantiated_only_once_per_process},
                      {"needsExecutionTool", i.needs_execution_tool},
                      {"providesDirectionalDerivatives", i.provides_directional_derivatives}};
  if (cs) {
    j["canHandleVariableCommunicationStepSize"] = i.can_handle_variable_step;
    if (v3) j["hasEventMode"] = i.has_event_mode;
  }
  return j;
}

nlohmann::json infoJson(const UnpackedFmu& u) {
  const ModelDescription& md = u.description;
  const bool v3 = md.version == Version::Fmi3;
  nlohmann::json interfaces = nlohmann::json::object();
  if (md.model_exchange.present) interfaces["modelExchange"] = interfaceJson(md.model_exchange, false, v3);
  if (md.co_simulation.present) interfaces["coSimulation"] = interfaceJson(md.co_simulation, true, v3);
  if (md.scheduled_execution.present) interfaces["scheduledExecution"] = interfaceJson(md.scheduled_execution, false, v3);
  nlohmann::json experiment = nlohmann::json::object();
  const auto put = [&experiment](const char* key, const std::optional<double>& v) {
    if (v) experiment[key] = *v;
  };
  put("startTime", md.default_experiment.start_time);
  put("stopTime", md.default_experiment.stop_time);
  put("tolerance", md.default_experiment.tolerance);
  put("stepSize", md.default_experiment.step_size);
  nlohmann::json variables = nlohmann::json::array();
  for (const Variable& v : md.variables) {
    nlohmann::json j = {{"name", v.name},
                        {"valueReference", v.vr},
                        {"causality", toString(v.causality)},
                        {"variability", toString(v.variability)},
                        {"type", toString(v.type)}};
    if (hasPort(v)) j["port"] = portName(v.name);
    if (v.initial != Initial::None) j["initial"] = toString(v.initial);
    if (!v.dimensions.empty()) {
      j["dimensions"] = v.dimensions;
      j["start"] = v.start;
    } else if (!v.start.empty()) {
      j["start"] = v.start.front();
    }
    if (!v.unit.empty()) j["unit"] = v.unit;
    if (!v.declared_type.empty()) j["declaredType"] = v.declared_type;
    if (v.derivative_of) j["derivativeOf"] = md.variables[*v.derivative_of].name;
    if (!v.description.empty()) j["description"] = v.description;
    variables.push_back(std::move(j));
  }
  return {{"fmu", u.fmu.string()},
          {"sha256", u.sha256},
          {"fmiVersion", md.fmi_version},
          {"modelName", md.model_name},
          {"description", md.description},
          {"generationTool", md.generation_tool},
          {"instantiationToken", md.instantiation_token},
          {"interfaces", interfaces},
          {"platforms", platforms(u)},
          {"continuousStates", elements(md, md.continuous_state_derivatives)},
          {"eventIndicators", md.number_of_event_indicators},
          {"defaultExperiment", experiment},
          {"variables", variables}};
}

// The shortest text that reads back as x.
std::string number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

void printText(const UnpackedFmu& u, std::ostream& out) {
  const ModelDescription& md = u.description;
  const auto row = [&out](const std::string& key, const std::string& value) {
    out << "  " << key << std::string(key.size() < 20 ? 20 - key.size() : 1, ' ') << value << "\n";
  };
  const auto yes = [](bool b) { return b ? "yes" : "no"; };
  out << "Model Info\n\n";
  row("FMI Version", md.fmi_version);
  std::string types;
  if (md.model_exchange.present) types += "Model Exchange";
  if (md.co_simulation.present) types += std::string(types.empty() ? "" : ", ") + "Co-Simulation";
  if (md.scheduled_execution.present) types += std::string(types.empty() ? "" : ", ") + "Scheduled Execution";
  row("FMI Type", types);
  row("Model Name", md.model_name);
  row("Description", md.description);
  std::string plat;
  for (const auto& p : platforms(u)) plat += (plat.empty() ? "" : ", ") + p;
  row("Platforms", plat.empty() ? "none" : plat);
  row("Continuous States", std::to_string(elements(md, md.continuous_state_derivatives)));
  row("Event Indicators", std::to_string(md.number_of_event_indicators));
  row("Variables", std::to_string(md.variables.size()));
  row("Generation Tool", md.generation_tool);
  row("Token", md.instantiation_token);
  const auto interface = [&](const char* title, const Interface& i, bool cs) {
    if (!i.present) return;
    out << "\n" << title << "\n\n";
    row("Model Identifier", i.model_identifier);
    row("Get/Set State", yes(i.can_get_and_set_state));
    row("Once Per Process", yes(i.can_be_instantiated_only_once_per_process));
    row("Directional Deriv.", yes(i.provides_directional_derivatives));
    row("Needs Tool", yes(i.needs_execution_tool));
    if (cs) {
      row("Variable Step", yes(i.can_handle_variable_step));
      if (md.version == Version::Fmi3) row("Event Mode", yes(i.has_event_mode));
    }
  };
  interface("Model Exchange", md.model_exchange, false);
  interface("Co-Simulation", md.co_simulation, true);
  interface("Scheduled Execution", md.scheduled_execution, false);
  out << "\nDefault Experiment\n\n";
  const auto& e = md.default_experiment;
  if (!e.start_time && !e.stop_time && !e.tolerance && !e.step_size) out << "  (none)\n";
  if (e.start_time) row("Start Time", number(*e.start_time));
  if (e.stop_time) row("Stop Time", number(*e.stop_time));
  if (e.tolerance) row("Tolerance", number(*e.tolerance));
  if (e.step_size) row("Step Size", number(*e.step_size));

  // The variable table: columns as wide as their widest cell (bounded, so a long name or start
  // value does not push the others off the screen).
  std::vector<std::vector<std::string>> rows = {
      {"Name", "Port", "Causality", "Variability", "Type", "Start", "Unit", "Description"}};
  for (const Variable& v : md.variables) {
    std::string start;
    for (std::size_t i = 0; i < v.start.size() && i < 8; ++i) start += (i ? " " : "") + v.start[i];
    if (v.start.size() > 8) start += " ...";
    std::string type = toString(v.type);
    if (!v.dimensions.empty()) {
      type += "[";
      for (std::size_t i = 0; i < v.dimensions.size(); ++i) type += (i ? "," : "") + std::to_string(v.dimensions[i]);
      type += "]";
    }
    rows.push_back({v.name, hasPort(v) ? portName(v.name) : "-", toString(v.causality), toString(v.variability), type,
                    start.empty() ? "-" : start, v.unit.empty() ? "-" : v.unit, v.description});
  }
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c + 1 < r.size(); ++c) width[c] = std::min<std::size_t>(std::max(width[c], r[c].size()), 40);
  out << "\nVariables\n\n";
  for (const auto& r : rows) {
    std::string line = " ";
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += " " + r[c];
      if (c + 1 < r.size() && r[c].size() < width[c]) line += std::string(width[c] - r[c].size(), ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  }
}

}  // namespace

int fmuCommand(const QStringList& args) {
  const char* usage = "usage: superblock fmu info FILE.fmu [--json]\n";
  if (args.size() < 2 || args.at(1) == "--help" || args.at(1) == "-h") {
    (args.size() < 2 ? std::cerr : std::cout) << usage
        << "\nsubcommands:\n  info FILE.fmu   the FMU's model description: interfaces, variables (with the FMU block's\n"
           "                  port names), default experiment; --json for a JSON document\n";
    return args.size() < 2 ? kExitInvalid : kExitOk;
  }
  if (args.at(1) != "info") {
    std::cerr << "superblock: error: unknown fmu subcommand '" << args.at(1).toStdString() << "'"
              << didYouMean(args.at(1).toStdString(), {"info"}) << "\n" << usage;
    return kExitInvalid;
  }
  QCommandLineParser parser;
  parser.setApplicationDescription("Show what FILE.fmu declares: interfaces, variables and their FMU block port names, "
                                   "default experiment (FMI 2.0 and 3.0).");
  parser.addPositionalArgument("FILE", "The .fmu archive.");
  parser.addOption({"json", "Print a JSON document instead of the text."});
  QStringList rest = args.mid(1);
  rest[0] = "superblock fmu info";
  int code = kExitOk;
  if (!parse(parser, rest, code)) return code;
  return guarded([&]() -> int {
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) throw Error(ErrorCode::Usage, {}, "fmu info takes one FILE.fmu");
    const UnpackedFmu u = openFmu(files.front().toStdString());
    if (!u.cache_warning.empty()) std::cerr << "superblock: warning: " << u.cache_warning << "\n";
    if (parser.isSet("json")) {
      std::cout << infoJson(u).dump(2) << "\n";
    } else {
      printText(u, std::cout);
    }
    return kExitOk;
  });
}

}  // namespace superblock::cli
