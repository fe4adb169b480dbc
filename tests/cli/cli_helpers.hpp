// Running the superblock CLI from tests and reading what it wrote.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sbtest {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, capturing stdout+stderr.
Outcome shell(const std::string& command);
// Runs the superblock binary with the given arguments (already shell-quoted where needed).
Outcome superblock(const std::string& args);

// A fresh empty folder under the build tree, named after the running test.
std::filesystem::path scratchDir(const std::string& name);

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
};
Csv readCsv(const std::filesystem::path& file);
nlohmann::json readJson(const std::filesystem::path& file);
void writeText(const std::filesystem::path& file, const std::string& text);

}  // namespace sbtest
