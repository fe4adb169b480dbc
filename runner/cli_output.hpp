// Writing a command's text result to --out FILE or to stdout (schema, draw, blocks --markdown, fmt).
#pragma once

#include <optional>
#include <string>

namespace superblock::cli {

// Writes `text` to `file` (a new file renamed over it: output_files.hpp), or to stdout when `file`
// is empty. Throws Error(Io).
void writeText(const std::string& text, const std::string& file);

// The whole file; throws Error(Io) naming it when it cannot be read.
std::string readText(const std::string& file);

}  // namespace superblock::cli
