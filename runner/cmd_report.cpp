// superblock report DIR: figures of a run folder (signals.csv + run.json) or a sweep folder
// (results.csv + manifest.json) in DIR/report/, drawn by scripts/report.py with matplotlib.
#include <filesystem>
#include <iostream>

#include <QProcess>

#include "cli_common.hpp"
#include "commands.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::cli {

namespace {

namespace fs = std::filesystem;

// SUPERBLOCK_REPORT_SCRIPT, else the installed share/superblock/report.py, else the source tree's.
fs::path reportScript() {
  if (const char* env = std::getenv("SUPERBLOCK_REPORT_SCRIPT")) return env;
  // The executable's own folder, never one guessed from the working folder (Qt's fallback when
  // /proc/self/exe cannot be read): a script there would be run.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.is_absolute()) {
    const fs::path installed = exe.parent_path() / ".." / "share" / "superblock" / "report.py";
    if (fs::is_regular_file(installed)) return installed.lexically_normal();
  }
  return SUPERBLOCK_SOURCE_REPORT_SCRIPT;
}

// SUPERBLOCK_PYTHON, else Debian's python (which has python3-matplotlib), else python3 on PATH.
std::string python() {
  if (const char* env = std::getenv("SUPERBLOCK_PYTHON")) return env;
  return fs::is_regular_file("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace

int reportCommand(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Draw the figures of a run folder (time histories of the logged signals, one figure per log "
      "group) or of a sweep folder (each collected metric against each swept variable) as PNG "
      "files in DIR/report/, with scripts/report.py (python3 and matplotlib).");
  parser.addPositionalArgument("DIR", "A folder written by superblock run or superblock sweep.");
  int code = kExitOk;
  if (!parse(parser, args, code)) return code;
  return guarded([&]() -> int {
    if (parser.positionalArguments().size() != 1)
      throw Error(ErrorCode::Usage, {}, "report expects exactly one DIR argument");
    const fs::path dir = parser.positionalArguments().at(0).toStdString();
    if (!fs::is_regular_file(dir / "run.json") && !fs::is_regular_file(dir / "results.csv"))
      throw Error(ErrorCode::Io, {dir.string(), "", "", -1.0},
                  "expected a run folder (run.json and signals.csv) or a sweep folder (results.csv), "
                  "found neither in " + dir.string());
    const fs::path script = reportScript();
    if (!fs::is_regular_file(script))
      throw Error(ErrorCode::Io, {script.string(), "", "", -1.0},
                  "the report script " + script.string() + " is missing (set SUPERBLOCK_REPORT_SCRIPT)");
    const int rc = QProcess::execute(QString::fromStdString(python()),
                                     {QString::fromStdString(script.string()), QString::fromStdString(dir.string())});
    if (rc == -2)
      throw Error(ErrorCode::Io, {}, "cannot start " + python() + " (set SUPERBLOCK_PYTHON to a python3 with matplotlib)");
    if (rc != 0) {
      std::cerr << "superblock: error: " << script.string() << " failed (exit " << rc << ")\n";
      return kExitRunFailed;
    }
    return kExitOk;
  });
}

}  // namespace superblock::cli
