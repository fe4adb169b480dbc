// Table: a time table (inline points or a CSV file) interpolated linearly or held.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "block_util.hpp"
#include "std_blocks.hpp"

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

// Reads a CSV table: optional header line, then rows of numbers, first column time.
Eigen::MatrixXd readCsv(const Params& p) {
  const std::string& file = p.string("file");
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
      p.fail("file", prefix + "line " + std::to_string(lineno) + ": field " + std::to_string(bad + 1) +
                         " '" + fields[bad] + "' is not a number");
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

Eigen::MatrixXd readPoints(const Params& p) {
  Eigen::MatrixXd m = p.matrix("points");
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

class Table final : public Block, public Memoryless, public GeneratesCode {
 public:
  explicit Table(const Params& p) {
    const bool has_points = p.given("points"), has_file = p.given("file");
    if (has_points == has_file)
      p.failBlock(has_points ? "give either points or file, not both"
                             : "Table needs points ([[t, v1, ...], ...]) or file (a CSV file)");
    const Eigen::MatrixXd m = has_points ? readPoints(p) : readCsv(p);
    times_ = m.col(0);
    values_ = m.rightCols(m.cols() - 1);
    const std::string& mode = p.string("interpolation");
    if (mode == "linear") linear_ = true;
    else if (mode == "hold") linear_ = false;
    else p.fail("interpolation", "interpolation is '" + mode + "'; expected 'linear' or 'hold'");
    addOutput("y", static_cast<int>(values_.cols()));
  }

  void initialize(const InitContext&) override {
    cursor_ = 0;
    tp_ = times_.data(), vp_ = values_.data();
  }

  // output() statement for statement: the end rows held, else the segment found from the cursor.
  bool writeCode(Method m, CodeWriter& w) override {
    if (m != Method::Output) return false;
    const Eigen::Index last = times_.size() - 1, rows = values_.rows(), width = values_.cols();
    const std::string T = w.local(), V = w.local(), c = w.field(&cursor_, "long"), t = w.time();
    auto at = [&](const std::string& row, Eigen::Index j) { return V + "[" + row + " + " + std::to_string(j * rows) + "]"; };
    const std::string L = std::to_string(last);
    w.line("const double* " + T + " = " + w.field(&tp_, "const double*") + ";");
    w.line("const double* " + V + " = " + w.field(&vp_, "const double*") + ";");
    std::string first, end;
    for (Eigen::Index j = 0; j < width; ++j) {
      first += w.out(0, static_cast<int>(j)) + " = " + at("0", j) + "; ";
      end += w.out(0, static_cast<int>(j)) + " = " + at(L, j) + "; ";
    }
    w.line("if (" + t + " <= " + T + "[0] || " + L + " == 0) { " + first + "}");
    w.line("else if (" + t + " >= " + T + "[" + L + "]) { " + end + "}");
    w.line("else {");
    w.line("  while (" + c + " + 1 < " + L + " && " + t + " >= " + T + "[" + c + " + 1]) ++" + c + ";");
    w.line("  while (" + c + " > 0 && " + t + " < " + T + "[" + c + "]) --" + c + ";");
    const std::string i = w.local();
    w.line("  const long " + i + " = " + c + ";");
    if (!linear_) {
      for (Eigen::Index j = 0; j < width; ++j) w.line("  " + w.out(0, static_cast<int>(j)) + " = " + at(i, j) + ";");
    } else {
      const std::string f = w.local();
      w.line("  const double " + f + " = (" + t + " - " + T + "[" + i + "]) / (" + T + "[" + i + " + 1] - " + T + "[" + i + "]);");
      for (Eigen::Index j = 0; j < width; ++j)
        w.line("  " + w.out(0, static_cast<int>(j)) + " = " + at(i, j) + " + " + f + " * (" + at(i + " + 1", j) + " - " +
               at(i, j) + ");");
    }
    w.line("}");
    return true;
  }

  void output(const StepContext& ctx) override {
    double* y = outData(0);
    const Eigen::Index last = times_.size() - 1, w = values_.cols();
    const double t = ctx.t;
    if (t <= times_(0) || last == 0) {
      for (Eigen::Index j = 0; j < w; ++j) y[j] = values_(0, j);
      return;
    }
    if (t >= times_(last)) {
      for (Eigen::Index j = 0; j < w; ++j) y[j] = values_(last, j);
      return;
    }
    // Segment [times_(cursor_), times_(cursor_ + 1)) containing t; time moves mostly forward.
    while (cursor_ + 1 < last && t >= times_(cursor_ + 1)) ++cursor_;
    while (cursor_ > 0 && t < times_(cursor_)) --cursor_;
    const Eigen::Index i = cursor_;
    if (!linear_) {
      for (Eigen::Index j = 0; j < w; ++j) y[j] = values_(i, j);
      return;
    }
    const double f = (t - times_(i)) / (times_(i + 1) - times_(i));
    for (Eigen::Index j = 0; j < w; ++j) y[j] = values_(i, j) + f * (values_(i + 1, j) - values_(i, j));
  }

 private:
  Eigen::VectorXd times_;
  Eigen::MatrixXd values_;  // one row per time, one column per output element
  bool linear_ = true;
  Eigen::Index cursor_ = 0;
  const double* tp_ = nullptr;  // times_ and values_ (column-major), for writeCode
  const double* vp_ = nullptr;
};

}  // namespace

void registerTable(Registry& registry) {
  BlockTypeInfo info;
  info.type = "Table";
  info.category = "sources";
  info.doc = "A function of time given as a table: rows [t, v1, v2, ...] with strictly increasing "
             "t, either inline (points) or in a CSV file (file; an optional header line, '#' "
             "comments, comma- or blank-separated, first column time). Exactly one of points and "
             "file. Between rows the output is interpolated linearly or held; before the first "
             "and after the last row it holds the end values. Output width = columns - 1.";
  info.params = {
      param("points", ParamKind::Matrix, nlohmann::json::array(), "", "table rows [[t, v1, ...], ...]; required unless file is given"),
      param("file", ParamKind::Path, "none", "", "CSV file with the table (first column time); required unless points is given"),
      param("interpolation", ParamKind::String, "linear", "", "between rows: linear, or hold the earlier row", {"linear", "hold"}),
  };
  info.outputs = {{"y", -1, "interpolated values (width = table columns - 1)"}};
  info.sample_time = SampleTimeRule::Source;
  info.feedthrough = "none (no inputs)";
  info.states = "none";
  info.example = {{"id", "profile"},
                  {"type", "Table"},
                  {"params", {{"points", nlohmann::json::parse("[[0, 0], [1, 1], [3, 1], [4, 0]]")},
                              {"interpolation", "linear"}}}};
  info.create = [](const Params& p) { return std::make_unique<Table>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
