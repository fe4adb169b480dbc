// FromFile: named columns of a CSV or MAT file played back as signals of time.
#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "mat/mat_columns.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

// What a file may hold: read whole before t = 0, so bounded.
constexpr std::uintmax_t kFromFileMaxBytes = std::uintmax_t{256} << 20;  // 256 MiB
constexpr std::size_t kFromFileMaxRows = 10'000'000;

std::string trimField(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trimField(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

bool parseFinite(const std::string& field, double& value) {
  if (field.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE && std::isfinite(value);
}

// The MAT reader module, loaded once: <libdir>/superblock/libsuperblock_std_mat.so, next to the
// core's MAT writer. Null with `failure` saying why.
ReadMatColumns matReader(std::string& failure) {
  static std::once_flag once;
  static ReadMatColumns fn = nullptr;
  static std::string why;
  std::call_once(once, [] {
    Dl_info info{};
    std::filesystem::path module = "libsuperblock_std_mat.so";
    if (dladdr(reinterpret_cast<const void*>(&eventKindName), &info) != 0 && info.dli_fname)
      module = std::filesystem::path(info.dli_fname).parent_path() / "superblock" / module;
    void* lib = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      const char* e = dlerror();
      why = "reading MAT files needs the module " + module.string() + ": " + (e ? e : "cannot load it");
      return;
    }
    fn = reinterpret_cast<ReadMatColumns>(dlsym(lib, "superblock_std_read_mat"));
    if (!fn) why = "the module " + module.string() + " has no superblock_std_read_mat";
  });
  failure = why;
  return fn;
}

class FromFile final : public Block, public Memoryless {
 public:
  static auto declare() {
    return Declaration<FromFile>(
               "FromFile", "sources",
               "Plays back a time series recorded elsewhere: the named columns of a CSV or MAT file, as "
               "functions of time. CSV (.csv): a header line naming the columns, then rows of numbers "
               "separated by commas, the first column time ('#' lines are comments). MAT (.mat, version 5 "
               "or 7.3): a double vector `time` and, per column name, a double variable with one row per "
               "time (N x 1, 1 x N, or N x w for w elements), as `superblock run --format mat` writes. "
               "Times must increase strictly. At most 256 MiB and 10,000,000 rows. Between rows the "
               "output is interpolated linearly or holds the earlier row (changing at major steps only); "
               "before the first and after the last time it holds the end row, extends the end segment "
               "linearly, or fails the run (extrapolation \"error\"). The sample times are time events: a "
               "variable-step solver makes a major step exactly at each.")
        .param("file", &FromFile::file_, required, "the CSV (.csv) or MAT (.mat) file, relative to the diagram")
        .file()
        .param("columns", &FromFile::columns_, nlohmann::json::array(),
               "the column (CSV) or variable (MAT) names to output, in order; [] is every one after time")
        .param("interpolation", &FromFile::interpolation_, "linear", "between rows: linear, or hold the earlier row")
        .choices({"linear", "hold"})
        .param("extrapolation", &FromFile::extrapolation_, "hold",
               "outside the times: hold the end row, extend linearly, or error (the run fails)")
        .choices({"hold", "linear", "error"})
        .output("y", "the columns at t, in the order of columns")
        .width("the elements of the columns read", [](const FromFile& b) { return b.values_.cols(); })
        .feedthrough(none)
        .metric("rows", "rows read from the file", [](const FromFile& b) { return b.times_.size(); })
        .timeEvents("the times of the file's rows")
        .sampleTime(SampleTimeRule::Source)
        .example(R"({"id": "recorded", "params": {"file": "data/command_maneuver.csv", "columns": ["gamma_cmd_deg"], "interpolation": "linear"}})");
  }

  void setup(const Params& p) {
    hold_ = interpolation_ == "hold";
    mode_ = extrapolation_ == "hold" ? Extrapolate::Hold : extrapolation_ == "linear" ? Extrapolate::Linear : Extrapolate::Fail;
    std::string ext = std::filesystem::path(file_).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".csv" && ext != ".mat")
      p.fail("file", "file '" + file_ + "' has neither the extension .csv nor .mat; expected a CSV or a MAT file");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file_, ec)) ioFail(p, "cannot read file '" + file_ + "'" +
                                                                 (std::filesystem::is_directory(file_, ec) ? ": it is a directory" : ""));
    const std::uintmax_t bytes = std::filesystem::file_size(file_, ec);
    if (!ec && bytes > kFromFileMaxBytes)
      p.fail("file", "file '" + file_ + "' has " + std::to_string(bytes) + " bytes, more than FromFile's limit of " +
                         std::to_string(kFromFileMaxBytes) + " (256 MiB)");
    if (ext == ".csv") readCsv(p);
    else readMat(p);
    for (Eigen::Index r = 1; r < times_.size(); ++r)
      if (!(times_(r) > times_(r - 1)))
        p.fail("file", "file '" + file_ + "': time " + num(times_(r)) + " (row " + std::to_string(r + 1) +
                           ") is not greater than the previous time " + num(times_(r - 1)) + "; times must increase strictly");
  }

  void initialize(const InitContext&) override { cursor_ = 0; }

  void output(const StepContext& ctx) override {
    if (hold_ && !ctx.major) return;  // held through the stages: a row's step lands at its time
    const double t = ctx.t;
    const Eigen::Index last = times_.size() - 1;
    double* y = outData(0);
    const Eigen::Index w = values_.cols();
    if (t < times_(0) || t > times_(last)) {
      const bool before = t < times_(0);
      if (mode_ == Extrapolate::Fail && ctx.major) outside(t, before);
      if (mode_ != Extrapolate::Linear || last == 0) {
        for (Eigen::Index j = 0; j < w; ++j) y[j] = values_(before ? 0 : last, j);
        return;
      }
      interpolate(before ? 0 : last - 1, t, y);
      return;
    }
    while (cursor_ < last && times_(cursor_ + 1) <= t) ++cursor_;
    while (cursor_ > 0 && times_(cursor_) > t) --cursor_;
    if (hold_ || cursor_ == last) {
      for (Eigen::Index j = 0; j < w; ++j) y[j] = values_(cursor_, j);
      return;
    }
    interpolate(cursor_, t, y);
  }

  // The first row time after t.
  double nextTimeEvent(const StepContext& ctx) override {
    const double* begin = times_.data();
    const double* end = begin + times_.size();
    const double* next = std::upper_bound(begin, end, ctx.t);
    return next == end ? std::numeric_limits<double>::infinity() : *next;
  }

 private:
  enum class Extrapolate { Hold, Linear, Fail };

  // On the segment [T[i], T[i + 1]], extended past its ends.
  void interpolate(Eigen::Index i, double t, double* y) const {
    const double f = (t - times_(i)) / (times_(i + 1) - times_(i));
    for (Eigen::Index j = 0; j < values_.cols(); ++j) y[j] = values_(i, j) + f * (values_(i + 1, j) - values_(i, j));
  }

  [[noreturn]] void outside(double t, bool before) const {
    const Eigen::Index last = times_.size() - 1;
    throw Error(ErrorCode::BlockFailure, {},
                "t = " + num(t) + " s is " + (before ? "before the first" : "after the last") + " time " +
                    num(times_(before ? 0 : last)) + " s of file '" + file_ + "', and extrapolation is \"error\"");
  }

  [[noreturn]] void ioFail(const Params& p, const std::string& what) const {
    Location where = p.value("file").where;
    where.block_path = p.blockLocation().block_path;
    throw Error(ErrorCode::Io, where, what);
  }

  // The columns asked for, as indexes into `names`; a located error naming the missing one.
  std::vector<std::size_t> select(const Params& p, const std::vector<std::string>& names) const {
    std::vector<std::size_t> pick;
    if (columns_.empty()) {
      for (std::size_t c = 1; c < names.size(); ++c) pick.push_back(c);
      if (pick.empty()) p.fail("file", "file '" + file_ + "' has only a time column; expected time and at least one column");
      return pick;
    }
    for (const std::string& want : columns_) {
      const auto at = std::find(names.begin() + 1, names.end(), want);
      if (at == names.end()) {
        std::string list;
        for (std::size_t c = 1; c < names.size(); ++c) list += (c > 1 ? ", " : "") + names[c];
        p.fail("columns", "column '" + want + "' is not in file '" + file_ + "' (its columns after time '" + names[0] +
                              "': " + list + ")");
      }
      pick.push_back(static_cast<std::size_t>(at - names.begin()));
    }
    return pick;
  }

  void readCsv(const Params& p) {
    std::ifstream in(file_);
    if (!in) ioFail(p, "cannot read file '" + file_ + "'");
    const std::string at = "file '" + file_ + "': ";
    std::vector<std::string> names;
    std::vector<double> flat;  // row-major, every column
    std::vector<double> row;
    std::string line;
    std::size_t rows = 0;
    for (long lineno = 1; std::getline(in, line); ++lineno) {
      const std::string t = trimField(line);
      if (t.empty() || t[0] == '#') continue;
      const std::vector<std::string> fields = splitCommas(t);
      if (names.empty()) {
        double ignored = 0.0;
        for (std::size_t k = 0; k < fields.size(); ++k)
          if (fields[k].empty() || parseFinite(fields[k], ignored))
            p.fail("file", at + "line " + std::to_string(lineno) + ": expected a header line naming the columns (time first), found " +
                               (fields[k].empty() ? "an empty field" : "a number") + " in field " + std::to_string(k + 1));
        if (fields.size() < 2) p.fail("file", at + "the header names " + std::to_string(fields.size()) + " column; expected time and at least one more");
        names = fields;
        continue;
      }
      if (fields.size() != names.size())
        p.fail("file", at + "line " + std::to_string(lineno) + ": expected " + std::to_string(names.size()) +
                           " numbers (as the header names), found " + std::to_string(fields.size()));
      row.resize(fields.size());
      for (std::size_t k = 0; k < fields.size(); ++k)
        if (!parseFinite(fields[k], row[k]))
          p.fail("file", at + "line " + std::to_string(lineno) + ": field " + std::to_string(k + 1) + " ('" + names[k] +
                             "') is not a finite number");
      if (rows > 0 && !(row[0] > flat[(rows - 1) * names.size()]))
        p.fail("file", at + "line " + std::to_string(lineno) + ": time " + num(row[0]) +
                           " is not greater than the previous time " + num(flat[(rows - 1) * names.size()]) +
                           "; times must increase strictly");
      if (++rows > kFromFileMaxRows) p.fail("file", at + "more than FromFile's limit of " + std::to_string(kFromFileMaxRows) + " rows");
      flat.insert(flat.end(), row.begin(), row.end());
    }
    if (names.empty()) p.fail("file", at + "it is empty; expected a header line naming the columns, then rows");
    if (rows == 0) p.fail("file", at + "no data rows after the header");
    const std::vector<std::size_t> pick = select(p, names);
    const std::size_t nc = names.size();
    times_.resize(static_cast<Eigen::Index>(rows));
    values_.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(pick.size()));
    for (std::size_t r = 0; r < rows; ++r) {
      times_(static_cast<Eigen::Index>(r)) = flat[r * nc];
      for (std::size_t j = 0; j < pick.size(); ++j)
        values_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = flat[r * nc + pick[j]];
    }
  }

  void readMat(const Params& p) {
    std::string failure;
    const ReadMatColumns reader = matReader(failure);
    if (!reader) ioFail(p, failure);
    MatColumns m;
    if (!reader(file_, columns_, kFromFileMaxRows, m)) {
      const std::string why = "file '" + file_ + "': " + m.error;
      if (m.error.rfind("column '", 0) == 0) p.fail("columns", why);
      p.fail("file", why);
    }
    if (m.names.empty()) p.fail("file", "file '" + file_ + "' has no double variable with one row per time besides 'time'");
    const auto n = static_cast<Eigen::Index>(m.time.size());
    long width = 0;
    for (long w : m.widths) width += w;
    times_ = Eigen::Map<const Eigen::VectorXd>(m.time.data(), n);
    values_.resize(n, width);
    Eigen::Index col = 0;
    for (std::size_t v = 0; v < m.names.size(); ++v)
      for (long j = 0; j < m.widths[v]; ++j, ++col)
        values_.col(col) = Eigen::Map<const Eigen::VectorXd>(m.values[v].data() + j * n, n);
  }

  std::string file_, interpolation_, extrapolation_;
  std::vector<std::string> columns_;
  bool hold_ = false;
  Extrapolate mode_ = Extrapolate::Hold;
  Eigen::VectorXd times_;
  Eigen::MatrixXd values_;  // one row per time, one column per output element
  Eigen::Index cursor_ = 0;  // the row of the latest output
};
SUPERBLOCK_BLOCK(FromFile);

}  // namespace
}  // namespace superblock::stdblocks
