#include "sweep_helpers.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "superblock/host/sweep.hpp"

namespace sbtest {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw std::runtime_error("no column " + name);
}

const std::string& Table::at(std::size_t row, const std::string& name) const {
  return rows.at(row).at(static_cast<std::size_t>(column(name)));
}

Table readTable(const std::filesystem::path& file) {
  std::stringstream in(readText(file));
  Table t;
  std::string line;
  std::getline(in, line);
  t.header = superblock::sweep::splitCsvLine(line);
  while (std::getline(in, line)) t.rows.push_back(superblock::sweep::splitCsvLine(line));
  return t;
}

std::string sweepData(const std::string& name) { return (std::filesystem::path(SWEEP_DATA) / name).string(); }

Outcome sweep(const std::string& file, const std::filesystem::path& out, const std::string& extra) {
  return superblock("sweep " + file + " --out " + out.string() + " --quiet " + extra);
}

}  // namespace sbtest
