// Shared by the sweep tests: running `superblock sweep`, reading results.csv as text fields.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli_helpers.hpp"

namespace sbtest {

std::string readText(const std::filesystem::path& file);
// Quote-aware results.csv reader: header and rows of text fields.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // throws when absent
  const std::string& at(std::size_t row, const std::string& column) const;
};
Table readTable(const std::filesystem::path& file);
// A sweep file in the test data folder.
std::string sweepData(const std::string& name);
// superblock sweep FILE --out DIR --quiet EXTRA; the outcome.
Outcome sweep(const std::string& file, const std::filesystem::path& out, const std::string& extra = "");

}  // namespace sbtest
