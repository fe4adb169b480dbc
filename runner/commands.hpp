// The superblock subcommands. Each takes the arguments after the program name, args[0] being
// "superblock <command>", and returns the process exit code.
#pragma once

#include <QStringList>

namespace superblock::cli {

int runCommand(const QStringList& args);
int checkCommand(const QStringList& args);
int blocksCommand(const QStringList& args);

}  // namespace superblock::cli
