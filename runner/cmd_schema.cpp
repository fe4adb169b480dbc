#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "superblock/host/schema.hpp"

namespace superblock::cli {

int schemaCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Print the JSON Schema (draft 2020-12) of the diagram format for the loaded block types.");
  addPluginOptions(parser);
  parser.addOption({"out", "Write the schema to FILE instead of stdout.", "FILE"});
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    if (!parser.positionalArguments().isEmpty())
      throw Error(ErrorCode::Usage, {}, "schema takes no positional arguments");
    Registry registry;
    loadAllPlugins(registry, parser);
    writeText(diagramSchema(registry).dump(2) + "\n", parser.value("out").toStdString());
    return kExitOk;
  });
}

}  // namespace superblock::cli
