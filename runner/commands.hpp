// The superblock subcommands. Each takes the arguments after the program name, args[0] being
// "superblock <command>", and returns the process exit code.
#pragma once

#include <QCommandLineParser>
#include <QStringList>

#include "superblock/host/analysis/linearize.hpp"

namespace superblock::cli {

int runCommand(const QStringList& args);
int checkCommand(const QStringList& args);
int blocksCommand(const QStringList& args);
int linearizeCommand(const QStringList& args);
int analyzeCommand(const QStringList& args);
int sweepCommand(const QStringList& args);
int reportCommand(const QStringList& args);
int schemaCommand(const QStringList& args);
int drawCommand(const QStringList& args);
int fmtCommand(const QStringList& args);
int fmuCommand(const QStringList& args);

// Options shared by linearize and analyze: --at, --block, --inputs, --outputs, --delta, --json.
void addLinearizeOptions(QCommandLineParser& parser);
analysis::LinearizeOptions linearizeOptions(const QCommandLineParser& parser);

}  // namespace superblock::cli
