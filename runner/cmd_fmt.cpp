#include <iostream>

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "commands.hpp"
#include "superblock/host/diagram_format.hpp"

namespace superblock::cli {

int fmtCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Write each DIAGRAM in canonical key order and layout (to stdout, or --in-place).");
  parser.addPositionalArgument("DIAGRAM", "Diagram files (format superblock/1).", "DIAGRAM...");
  parser.addOption({"check", "Change nothing; exit 1 listing the files that are not formatted."});
  parser.addOption({"in-place", "Rewrite the files that are not formatted."});
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;

  return guarded([&]() -> int {
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) throw Error(ErrorCode::Usage, {}, "fmt expects at least one DIAGRAM argument");
    if (parser.isSet("check") && parser.isSet("in-place"))
      throw Error(ErrorCode::Usage, {}, "fmt takes --check or --in-place, not both");
    if (files.size() > 1 && !parser.isSet("check") && !parser.isSet("in-place"))
      throw Error(ErrorCode::Usage, {}, "fmt of several files needs --check or --in-place");
    int unformatted = 0;
    for (const QString& f : files) {
      const std::string file = f.toStdString();
      const std::string text = readText(file);
      const std::string formatted = formatDiagramText(text, file);
      if (parser.isSet("check")) {
        if (formatted != text) {
          std::cout << file << ": not formatted (run superblock fmt --in-place " << file << ")\n";
          ++unformatted;
        }
      } else if (parser.isSet("in-place")) {
        if (formatted != text) writeText(formatted, file);
      } else {
        writeText(formatted, "");
      }
    }
    return unformatted ? kExitRunFailed : kExitOk;
  });
}

}  // namespace superblock::cli
