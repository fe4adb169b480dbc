#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "export_fmu.hpp"
#include "superblock/host/registry.hpp"

namespace superblock::cli {

int exportFmuCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Export DIAGRAM as a co-simulation FMU: inputs and outputs are its top-level Inport and Outport "
      "blocks, parameters its top-level scalar variables. The FMU carries the engine, the plugins the "
      "diagram uses and their libraries, and runs with no Superblock installed.");
  parser.addPositionalArgument("DIAGRAM", "Diagram file (format superblock/1).");
  parser.addOption({"out", "The FMU file to write (NAME.fmu; NAME is the model identifier).", "NAME.fmu"});
  parser.addOption({"fmi", "FMI version: 3 (default) or 2.", "3|2"});
  parser.addOption({"set", "Override the top-level diagram variable VAR (repeatable): the FMU's default.", "VAR=VALUE"});
  addPluginOptions(parser);
  parser.addOption({"quiet", "Print nothing but errors."});
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    const std::filesystem::path file = diagramArgument(parser, "export-fmu");
    if (!parser.isSet("out")) throw Error(ErrorCode::Usage, {}, "export-fmu needs --out NAME.fmu");
    fmu::ExportOptions options;
    for (const QString& s : parser.values("set")) {
      const std::string text = s.toStdString();
      const auto eq = text.find('=');
      if (eq == std::string::npos || eq == 0) throw Error(ErrorCode::Usage, {}, "--set expects VAR=VALUE, got '" + text + "'");
      options.set[text.substr(0, eq)] = text.substr(eq + 1);
    }
    if (parser.isSet("fmi")) {
      const QString v = parser.value("fmi");
      if (v != "3" && v != "2") throw Error(ErrorCode::Usage, {}, "--fmi expects 3 or 2, got '" + v.toStdString() + "'");
      options.fmi = v.toInt();
    }
    Registry registry;
    loadAllPlugins(registry, parser);
    const fmu::ExportReport r = fmu::exportFmu(file, parser.value("out").toStdString(), registry, options);
    if (!parser.isSet("quiet")) {
      const auto list = [](const std::vector<std::string>& v) {
        std::string s;
        for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
        return s.empty() ? std::string("none") : s;
      };
      std::cout << r.fmu.string() << ": FMI " << options.fmi << " co-simulation FMU '" << r.model_identifier << "', "
                << r.bytes << " bytes\n"
                << "  inputs: " << list(r.inputs) << "\n  outputs: " << list(r.outputs)
                << "\n  parameters: " << list(r.parameters) << "\n  plugins: " << list(r.plugins)
                << "\n  libraries: " << r.libraries.size() << " bundled\n";
      if (!r.left_out.empty()) std::cout << "  not parameters: " << list(r.left_out) << "\n";
    }
    return kExitOk;
  });
}

}  // namespace superblock::cli
