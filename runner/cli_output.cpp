#include "cli_output.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "superblock/sdk/error.hpp"

namespace superblock::cli {

void writeText(const std::string& text, const std::string& file) {
  if (file.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error(ErrorCode::Io, {file, "", ""}, "cannot write the file");
}

std::string readText(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCode::Io, {file, "", ""}, "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace superblock::cli
