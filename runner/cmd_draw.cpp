#include <QProcess>

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "superblock/host/drawing.hpp"

namespace superblock::cli {

namespace {

// SVG from DOT through Graphviz's `dot`.
std::string svgOf(const std::string& dot, const std::string& file) {
  QProcess p;
  p.start("dot", {"-Tsvg"});
  if (!p.waitForStarted())
    throw Error(ErrorCode::Io, {file, "", ""},
                "cannot run Graphviz 'dot' to make an SVG (install the Debian package graphviz, "
                "or write DOT with --out FILE.dot)");
  p.write(dot.data(), static_cast<qint64>(dot.size()));
  p.closeWriteChannel();
  p.waitForFinished(-1);
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
    throw Error(ErrorCode::Io, {file, "", ""},
                "Graphviz 'dot' failed: " + p.readAllStandardError().toStdString());
  return p.readAllStandardOutput().toStdString();
}

}  // namespace

int drawCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Draw DIAGRAM: Graphviz DOT on stdout or in FILE.dot, or an SVG with --out FILE.svg.");
  parser.addPositionalArgument("DIAGRAM", "Diagram file (format superblock/1).");
  parser.addOption({"depth", "Draw superblocks as clusters down to N levels (default: all).", "N"});
  parser.addOption({"out", "Write to FILE: SVG when it ends in .svg, else DOT.", "FILE"});
  addDiagramOptions(parser);
  addPluginOptions(parser);
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    const std::string file = diagramArgument(parser, "draw");
    DrawOptions options;
    if (parser.isSet("depth")) {
      bool ok = false;
      options.depth = parser.value("depth").toInt(&ok);
      if (!ok || options.depth < 0)
        throw Error(ErrorCode::Usage, {}, "--depth expects an integer >= 0, got '" +
                                              parser.value("depth").toStdString() + "'");
    }
    Registry registry;
    loadAllPlugins(registry, parser);
    const DiagramNode diagram = loadDiagram(file, registry, diagramOptions(parser));
    const std::string dot = drawDiagram(diagram, registry, options);
    const std::string out = parser.value("out").toStdString();
    const bool svg = out.size() > 4 && out.compare(out.size() - 4, 4, ".svg") == 0;
    writeText(svg ? svgOf(dot, out) : dot, out);
    return kExitOk;
  });
}

}  // namespace superblock::cli
