// superblock analyze: the thesis design checks (4.3.1) and Appendix A models of one block's
// continuous linear model: eigenvalues, ranks (4-5), (4-6), (4-8), transmission zeros, the ZOH
// discretisation, H(T) (2-45) and the difference equation (3-9).
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "superblock/host/analysis/linearize.hpp"
#include "superblock/host/analysis/properties.hpp"
#include "superblock/host/analysis/report.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/host/model.hpp"

namespace superblock::cli {

int analyzeCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Analyze the continuous linear model of one block of DIAGRAM (see linearize --block): "
      "eigenvalues, controllability and observability ranks, transmission zeros, the rank test "
      "(4-8), the ZOH discretisation at --period, H(T) and the difference equation (3-9).");
  parser.addPositionalArgument("DIAGRAM", "Diagram file (format superblock/1).");
  addDiagramOptions(parser);
  addLinearizeOptions(parser);
  parser.addOption({"period", "Sample period T for the discrete forms (default 0.01 s).", "T"});
  addPluginOptions(parser);
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    const std::string file = diagramArgument(parser, "analyze");
    const analysis::LinearizeOptions opt = linearizeOptions(parser);
    if (opt.block.empty()) throw Error(ErrorCode::Usage, {}, "analyze needs --block PATH");
    double T = 0.01;
    if (parser.isSet("period")) {
      bool ok = false;
      T = parser.value("period").toDouble(&ok);
      if (!ok || !(T > 0.0))
        throw Error(ErrorCode::Usage, {}, "--period expects a positive number of seconds, got '" +
                                              parser.value("period").toStdString() + "'");
    }
    Registry registry;
    loadAllPlugins(registry, parser);
    const DiagramNode diagram = loadDiagram(file, registry, diagramOptions(parser));
    std::unique_ptr<Model> model = compile(diagram, registry);
    const analysis::LinearModel lm = analysis::linearize(diagram, *model, opt);
    const analysis::PlantProperties p = analysis::analyzePlant(lm.A, lm.B, lm.C, lm.D, T);
    if (parser.isSet("json")) {
      nlohmann::json j = analysis::toJson(p);
      j["diagram"] = file;
      j["block"] = opt.block;
      j["model"] = analysis::toJson(lm);
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << file << ": block " << opt.block << "\n" << analysis::formatText(lm) << "\n"
                << analysis::formatText(p);
    }
    return kExitOk;
  });
}

}  // namespace superblock::cli
