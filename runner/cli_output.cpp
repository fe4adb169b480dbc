#include "cli_output.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "superblock/host/output_files.hpp"

#include "superblock/sdk/error.hpp"

namespace superblock::cli {

void writeText(const std::string& text, const std::string& file) {
  if (file.empty()) {
    std::cout << text;
    return;
  }
  output::writeFileReplacing(file, text);
}

std::string readText(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCode::Io, {file, "", ""}, "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace superblock::cli
