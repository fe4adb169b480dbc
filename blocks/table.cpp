// Table: a time table (inline points or a CSV file) interpolated linearly or held.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kernels/sources.hpp"
#include "law_block.hpp"

namespace superblock::stdblocks {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Fields separated by commas, or by blanks when the line has no comma.
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  if (line.find(',') != std::string::npos) {
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  } else {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

bool parseNumber(const std::string& field, double& value) {
  if (field.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE && std::isfinite(value);
}

// Reads a CSV table: optional header line, then rows of numbers, first column time. `p` locates
// the errors at the parameter.
Eigen::MatrixXd readCsv(const std::string& file, const Params& p) {
  std::error_code ec;
  const bool is_dir = std::filesystem::is_directory(file, ec);  // opens fine, then reads nothing
  std::ifstream in(file);
  if (!in || is_dir) {
    Location where = p.value("file").where;
    where.block_path = p.blockLocation().block_path;
    throw Error(ErrorCode::Io, where, "cannot read table file '" + file + "'" +
                                          (is_dir ? ": it is a directory; expected a CSV file" : ""));
  }
  const std::string prefix = "table file '" + file + "': ";
  std::vector<std::vector<double>> rows;
  std::size_t expected = 0;
  bool header_allowed = true;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> fields = splitFields(t);
    std::vector<double> row(fields.size());
    std::size_t bad = fields.size();
    for (std::size_t k = 0; k < fields.size() && bad == fields.size(); ++k)
      if (!parseNumber(fields[k], row[k])) bad = k;
    if (bad < fields.size()) {
      if (header_allowed) {  // the first line may name the columns
        header_allowed = false;
        expected = fields.size();
        continue;
      }
      // No file content in the message: a diagram may name a file its reader must not see.
      p.fail("file", prefix + "line " + std::to_string(lineno) + ": field " + std::to_string(bad + 1) +
                         " is not a number");
    }
    header_allowed = false;
    if (expected == 0) expected = fields.size();
    if (fields.size() != expected)
      p.fail("file", prefix + "line " + std::to_string(lineno) + ": expected " +
                         std::to_string(expected) + " numbers, found " + std::to_string(fields.size()));
    if (!rows.empty() && !(row[0] > rows.back()[0]))
      p.fail("file", prefix + "line " + std::to_string(lineno) + ": time " + num(row[0]) +
                         " is not greater than the previous time " + num(rows.back()[0]));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) p.fail("file", prefix + "no data rows (expected lines of: time, value, ...)");
  if (expected < 2)
    p.fail("file", prefix + "expected at least 2 columns (time, value, ...), found " + std::to_string(expected));
  Eigen::MatrixXd m(rows.size(), expected);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < expected; ++c) m(r, c) = rows[r][c];
  return m;
}

Eigen::MatrixXd checkPoints(const Eigen::MatrixXd& m, const Params& p) {
  if (m.cols() < 2)
    p.fail("points", "points is " + shape(m) + "; expected rows [t, v1, v2, ...] with at least 2 columns");
  if (m.rows() < 1) p.fail("points", "points has no rows");
  for (Eigen::Index r = 1; r < m.rows(); ++r)
    if (!(m(r, 0) > m(r - 1, 0)))
      p.fail("points", "row " + std::to_string(r) + ": time " + num(m(r, 0)) +
                           " is not greater than the previous time " + num(m(r - 1, 0)) +
                           " (times must be strictly increasing)");
  return m;
}

class Table final : public LawBlock<Table>, public Memoryless {
 public:
  static auto declare() {
    return Declaration<Table>("Table", "sources",
                              "A function of time given as a table: rows [t, v1, v2, ...] with strictly increasing "
                              "t, either inline (points) or in a CSV file (file; an optional header line, '#' "
                              "comments, comma- or blank-separated, first column time). Exactly one of points and "
                              "file. Between rows the output is interpolated linearly or held; before the first "
                              "and after the last row it holds the end values.")
        .param("points", &Table::points_, nlohmann::json::array(), "table rows [[t, v1, ...], ...]; required unless file is given")
        .param("file", &Table::file_, "none", "CSV file with the table (first column time); required unless points is given")
        .file()
        .param("interpolation", &Table::interpolation_, "linear", "between rows: linear, or hold the earlier row")
        .choices({"linear", "hold"})
        .output("y", "interpolated values")
        .width("table columns - 1", [](const Table& b) { return b.values_.cols(); })
        .feedthrough(none)
        .sampleTime(SampleTimeRule::Source)
        .example(R"({"id": "profile", "params": {"points": [[0, 0], [1, 1], [3, 1], [4, 0]], "interpolation": "linear"}})");
  }

  void setup(const Params& p) {
    const bool has_points = p.given("points"), has_file = p.given("file");
    if (has_points == has_file)
      p.failBlock(has_points ? "give either points or file, not both"
                             : "Table needs points ([[t, v1, ...], ...]) or file (a CSV file)");
    const Eigen::MatrixXd m = has_points ? checkPoints(points_, p) : readCsv(file_, p);
    times_ = m.col(0);
    values_ = m.rightCols(m.cols() - 1);
    linear_ = interpolation_ == "linear";  // else "hold" (the declared choices)
  }

  void initialize(const InitContext&) override { cursor_ = 0; }

  template <class L>
  void outputLaw(L& l) {
    const long rows = static_cast<long>(times_.size()), width = static_cast<long>(values_.cols());
    l.call(SUPERBLOCK_KERNEL(sbstd::table), l.time(), l.numbers(times_.data(), static_cast<int>(rows)),
           l.numbers(values_.data(), static_cast<int>(values_.size())), l.constant(rows), l.constant(width),
           l.constant(linear_), l.field(cursor_), l.outputs(0));
  }

 private:
  Eigen::MatrixXd points_;
  std::string file_, interpolation_;
  Eigen::VectorXd times_;
  Eigen::MatrixXd values_;  // one row per time, one column per output element
  bool linear_ = true;
  long cursor_ = 0;  // the segment of the latest output
};
SUPERBLOCK_BLOCK(Table);

}  // namespace
}  // namespace superblock::stdblocks
