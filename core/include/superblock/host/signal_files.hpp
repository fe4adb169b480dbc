// The signal file of a run, as CSV (signals.csv) or as a MATLAB MAT file (signals.mat, through
// libmatio), selected with --format.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace superblock {

struct DiagramNode;
struct RunResult;
class Model;
class Registry;

enum class SignalFormat { Csv, Mat };

// "csv" or "mat"; anything else is Error(Usage) naming `option`.
SignalFormat parseSignalFormat(const std::string& text, const std::string& option = "--format");
// "signals.csv" or "signals.mat".
const char* signalFileName(SignalFormat format);

// writeRun() of engine.hpp with the signal file in the given format: DIR/signals.csv or
// DIR/signals.mat, and DIR/run.json. Throws Error(Io).
void writeRun(const std::filesystem::path& dir, const DiagramNode& diagram, const Model& model,
              const RunResult& result, const Registry& registry,
              const std::vector<std::string>& command_line, SignalFormat format);

// MAT-file (level 5, readable by MATLAB's and Octave's `load`) holding
//   time       N x 1
//   <entry>    N x width, one per log entry, named after the entry (characters other than
//              [A-Za-z0-9_] become '_', a leading non-letter gets an 'x' prefix, clashes get _2, _3..)
//   columns    1 x M cell of char: the signals.csv column names, in order ("time" first)
//   variables  1 x M cell of char: for each column, the MAT variable that holds it
// Throws Error(Io).
void writeSignalsMat(const std::filesystem::path& file, const RunResult& result);

}  // namespace superblock
