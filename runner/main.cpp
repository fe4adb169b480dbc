// superblock: the headless command-line front end.
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <QCoreApplication>

#include "commands.hpp"
#include "superblock/host/engine.hpp"
#include "superblock/sdk/error.hpp"

namespace {

const char* kUsage =
    "usage: superblock <command> [options]\n"
    "\n"
    "commands:\n"
    "  run DIAGRAM        simulate a diagram, writing DIR/signals.csv and DIR/run.json\n"
    "  check DIAGRAM      load, check and compile a diagram without running it\n"
    "  blocks             list the loaded block types (--json, --markdown for docs/blocks.md)\n"
    "  linearize DIAGRAM  linear model of a diagram or block; sampled-data roots; --sweep\n"
    "  analyze DIAGRAM    (--block PATH) ranks, zeros, ZOH model, H(T), difference equation\n"
    "  sweep SWEEP        run a grid / Monte Carlo sweep on threads (or mpirun ranks): results.csv\n"
    "  report DIR         PNG figures of a run or sweep folder in DIR/report/ (matplotlib)\n"
    "  schema             JSON Schema of the diagram format for the loaded block types\n"
    "  draw DIAGRAM       the diagram as Graphviz DOT, or SVG with --out FILE.svg\n"
    "  fmt DIAGRAM...     canonical key order and layout (--check, --in-place)\n"
    "  fmu info FILE.fmu  what an FMU declares: interfaces, variables, port names (--json)\n"
    "\n"
    "Run 'superblock <command> --help' for the options of a command.\n"
    "Exit codes: 0 done, 1 the run failed, 2 invalid input.\n";

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("superblock");
  QCoreApplication::setApplicationVersion(superblock::kEngineVersion);

  const QStringList all = QCoreApplication::arguments();
  if (all.size() < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const QString command = all.at(1);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "superblock " << superblock::kEngineVersion << "\n";
    return 0;
  }
  using Command = int (*)(const QStringList&);
  const std::map<QString, Command> commands = {
      {"run", superblock::cli::runCommand},
      {"check", superblock::cli::checkCommand},
      {"blocks", superblock::cli::blocksCommand},
      {"linearize", superblock::cli::linearizeCommand},
      {"analyze", superblock::cli::analyzeCommand},
      {"sweep", superblock::cli::sweepCommand},
      {"report", superblock::cli::reportCommand},
      {"schema", superblock::cli::schemaCommand},
      {"draw", superblock::cli::drawCommand},
      {"fmt", superblock::cli::fmtCommand},
      {"fmu", superblock::cli::fmuCommand},
  };
  const auto it = commands.find(command);
  if (it == commands.end()) {
    std::vector<std::string> names;
    for (const auto& [name, f] : commands) names.push_back(name.toStdString());
    std::cerr << "superblock: error: unknown command '" << command.toStdString() << "'"
              << superblock::didYouMean(command.toStdString(), names) << "\n\n" << kUsage;
    return 2;
  }
  QStringList args = all.mid(1);
  args[0] = "superblock " + command;
  return it->second(args);
}
