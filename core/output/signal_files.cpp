// --format csv|mat.
#include "superblock/sdk/error.hpp"
#include "superblock/host/signal_files.hpp"

namespace superblock {

SignalFormat parseSignalFormat(const std::string& text, const std::string& option) {
  if (text == "csv") return SignalFormat::Csv;
  if (text == "mat") return SignalFormat::Mat;
  throw Error(ErrorCode::Usage, {}, option + " expects csv or mat, got '" + text + "'");
}

const char* signalFileName(SignalFormat format) {
  return format == SignalFormat::Mat ? "signals.mat" : "signals.csv";
}

}  // namespace superblock
