// The test kit's registries, signals, results and helpers (superblock/testing.hpp).
#include "superblock/testing.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "superblock/host/plugin_loader.hpp"

namespace superblock::testing {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void usage(const std::string& message) { throw Error(ErrorCode::Usage, {}, message); }

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The folder of the libsuperblock this process runs with (the build tree's lib/ or the install's).
fs::path coreLibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&loadPlugins), &info) == 0 || !info.dli_fname)
    throw Error(ErrorCode::Plugin, {}, "cannot tell which libsuperblock this process runs with (dladdr failed)");
  return fs::absolute(info.dli_fname).parent_path();
}

}  // namespace

// ---------------------------------------------------------------- block types

std::vector<fs::path> defaultPluginFolders() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("SUPERBLOCK_PLUGIN_PATH")) {
    std::stringstream ss(env);
    for (std::string item; std::getline(ss, item, ':');)
      if (!item.empty()) out.emplace_back(item);
  }
  out.push_back((coreLibraryDir() / SUPERBLOCK_TESTING_PLUGIN_RELDIR).lexically_normal());
  return out;
}

std::unique_ptr<Registry> makeRegistry(const std::vector<fs::path>& plugins) {
  auto registry = std::make_unique<Registry>();
  const bool defaults = plugins.empty();
  std::vector<fs::path> seen;  // a folder named twice is loaded once
  for (const fs::path& p : defaults ? defaultPluginFolders() : plugins) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      const fs::path canonical = fs::canonical(p, ec);
      if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
      seen.push_back(canonical);
      loadPlugins(*registry, {p});
    } else if (fs::is_regular_file(p, ec)) {
      loadPlugin(*registry, p);
    } else if (!defaults) {
      Location where;
      where.file = p.string();
      throw Error(ErrorCode::Plugin, where, "no plugin folder or plugin file '" + p.string() + "'");
    }
  }
  return registry;
}

const Registry& registry(const std::vector<fs::path>& plugins) {
  static std::mutex mutex;
  static auto* made = new std::map<std::vector<fs::path>, std::unique_ptr<Registry>>();  // kept until exit
  std::vector<fs::path> key;
  for (const fs::path& p : plugins) key.push_back(fs::weakly_canonical(fs::absolute(p)));
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = made->find(key);
  if (it == made->end()) it = made->emplace(key, makeRegistry(plugins)).first;
  return *it->second;
}

// ---------------------------------------------------------------- input signals

Signal::Signal(int width, std::function<void(double, double*)> fn, bool held)
    : width_(width), fn_(std::move(fn)), held_(held) {
  if (width_ < 1) usage("a Signal has width 1 or more, not " + std::to_string(width_));
  if (!fn_) usage("a Signal needs a function");
}

Signal constant(double value) { return constant(std::vector<double>{value}); }

Signal constant(std::vector<double> values) {
  const int n = static_cast<int>(values.size());
  return Signal(n, [v = std::move(values)](double, double* y) { std::copy(v.begin(), v.end(), y); }, true);
}

Signal step(double time, double before, double after) {
  return step(time, std::vector<double>{before}, std::vector<double>{after});
}

Signal step(double time, std::vector<double> before, std::vector<double> after) {
  if (before.size() != after.size())
    usage("step(): before has " + std::to_string(before.size()) + " elements but after has " + std::to_string(after.size()));
  const int n = static_cast<int>(before.size());
  return Signal(n, [time, b = std::move(before), a = std::move(after)](double t, double* y) {
    const std::vector<double>& v = t >= time ? a : b;
    std::copy(v.begin(), v.end(), y);
  }, true);
}

Signal table(std::vector<std::pair<double, double>> points) {
  if (points.empty()) usage("table(): no points");
  for (std::size_t k = 1; k < points.size(); ++k)
    if (points[k].first < points[k - 1].first)
      usage("table(): the times decrease at point " + std::to_string(k) + " (" + num(points[k - 1].first) + " then " +
            num(points[k].first) + ")");
  return Signal(1, [p = std::move(points)](double t, double* y) {
    // The first point after t; interpolate from the one before it (the last of equal times).
    const auto next = std::upper_bound(p.begin(), p.end(), t, [](double v, const auto& q) { return v < q.first; });
    if (next == p.begin()) *y = p.front().second;
    else if (next == p.end()) *y = p.back().second;
    else {
      const auto& [t0, v0] = *(next - 1);
      const auto& [t1, v1] = *next;
      *y = v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  });
}

Signal function(std::function<double(double)> f) {
  if (!f) usage("function(): no function");
  return Signal(1, [f = std::move(f)](double t, double* y) { *y = f(t); });
}

Signal concat(std::vector<Signal> parts) {
  if (parts.empty()) usage("concat(): no signals");
  int n = 0;
  bool held = true;
  for (const Signal& s : parts) n += s.width(), held = held && s.held();
  return Signal(n, [p = std::move(parts)](double t, double* y) {
    for (const Signal& s : p) {
      s(t, y);
      y += s.width();
    }
  }, held);
}

// ---------------------------------------------------------------- results

namespace {
bool sameTime(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }
}  // namespace

double Series::at(double t) const {
  for (std::size_t k = 0; k < time.size(); ++k)
    if (sameTime(time[k], t)) return values[k];
  usage("no row of '" + name + "' was logged at t=" + num(t) +
        (time.empty() ? " (none was)" : " (rows from t=" + num(time.front()) + " to t=" + num(time.back()) + ")"));
}

double Series::nearest(double t) const {
  if (time.empty()) usage("no row of '" + name + "' was logged");
  std::size_t best = 0;
  for (std::size_t k = 0; k < time.size(); ++k)
    if (std::abs(time[k] - t) < std::abs(time[best] - t)) best = k;
  return values[best];
}

Series Series::window(double t0, double t1) const {
  Series w{name, {}, {}};
  for (std::size_t k = 0; k < time.size(); ++k)
    if (time[k] >= t0 - 1e-9 && time[k] <= t1 + 1e-9) w.time.push_back(time[k]), w.values.push_back(values[k]);
  return w;
}

namespace {
const std::vector<double>& nonEmpty(const Series& s) {
  if (s.values.empty()) usage("no rows of '" + s.name + "' to take a statistic of");
  return s.values;
}
}  // namespace

double Series::min() const { return *std::min_element(nonEmpty(*this).begin(), values.end()); }
double Series::max() const { return *std::max_element(nonEmpty(*this).begin(), values.end()); }
double Series::maxAbs() const {
  double m = 0.0;
  for (double v : nonEmpty(*this)) m = std::max(m, std::abs(v));
  return m;
}
double Series::mean() const {
  double s = 0.0;
  for (double v : nonEmpty(*this)) s += v;
  return s / static_cast<double>(values.size());
}
double Series::rms() const {
  double s = 0.0;
  for (double v : nonEmpty(*this)) s += v * v;
  return std::sqrt(s / static_cast<double>(values.size()));
}

Result::Result(RunResult run, std::string block) : run_(std::move(run)), block_(std::move(block)) {
  if (has("time")) time_ = column("time");
}

int Result::find(const std::string& name) const {
  const auto it = std::find(run_.columns.begin(), run_.columns.end(), name);
  return it == run_.columns.end() ? -1 : static_cast<int>(it - run_.columns.begin());
}

bool Result::has(const std::string& column) const { return find(column) >= 0; }

std::vector<double> Result::column(const std::string& name) const {
  const int c = find(name);
  if (c < 0)
    throw Error(ErrorCode::UnknownPort, {},
                "no column '" + name + "' in the run" + didYouMean(name, run_.columns) + " (columns: " + list(run_.columns) + ")");
  std::vector<double> out(rows());
  const std::size_t w = run_.columns.size();
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = run_.samples[r * w + static_cast<std::size_t>(c)];
  return out;
}

Series Result::series(const std::string& name, int element) const {
  const std::string wide = name + "[" + std::to_string(element) + "]";
  if (element == 0 && has(name)) return {name, time_, column(name)};
  if (has(wide)) return {wide, time_, column(wide)};
  if (element != 0 && has(name))
    throw Error(ErrorCode::UnknownPort, {}, "'" + name + "' has width 1: no element " + std::to_string(element));
  return {wide, time_, column(name)};  // names the columns there are
}

double Result::at(const std::string& name, double t, int element) const { return series(name, element).at(t); }

const nlohmann::json& Result::metrics(const std::string& path) const {
  if (!run_.metrics.contains(path)) {
    std::vector<std::string> paths;
    for (const auto& [p, m] : run_.metrics.items()) paths.push_back(p);
    throw Error(ErrorCode::UnknownPort, {},
                "block '" + path + "' has no metrics in the run" + didYouMean(path, paths) +
                    (paths.empty() ? " (no block has)" : " (blocks with metrics: " + list(paths) + ")"));
  }
  return run_.metrics.at(path);
}

const nlohmann::json& Result::metrics() const {
  static const nlohmann::json none;
  return !block_.empty() && run_.metrics.contains(block_) ? run_.metrics.at(block_) : none;
}

std::string difference(const Result& a, const Result& b) {
  const RunResult &x = a.raw(), &y = b.raw();
  if (x.columns != y.columns) return "the columns differ: " + list(x.columns) + " vs " + list(y.columns);
  if (x.samples.size() != y.samples.size())
    return "the first run logged " + std::to_string(x.rows()) + " rows, the second " + std::to_string(y.rows());
  for (std::size_t i = 0; i < x.samples.size(); ++i)
    if (std::memcmp(&x.samples[i], &y.samples[i], sizeof(double)) != 0) {
      const std::size_t w = x.columns.size();
      std::ostringstream s;
      s.precision(17);
      s << "column '" << x.columns[i % w] << "' differs first at row " << i / w << " (t=" << x.samples[i - i % w]
        << "): " << x.samples[i] << " vs " << y.samples[i];
      return s.str();
    }
  if (x.complete != y.complete) return std::string("the first run ") + (x.complete ? "completed" : "stopped") + ", the second did not";
  const std::string ex = x.error ? x.error->what() : "", ey = y.error ? y.error->what() : "";
  if (ex != ey) return "the errors differ: '" + ex + "' vs '" + ey + "'";
  if (x.metrics != y.metrics) return "the metrics differ: " + x.metrics.dump() + " vs " + y.metrics.dump();
  return "";
}

// ---------------------------------------------------------------- helpers

Error errorOf(const std::function<void()>& fn, std::optional<ErrorCode> code) {
  const std::string expected = std::string("superblock::Error") + (code ? std::string("(") + toString(*code) + ")" : "");
  try {
    fn();
  } catch (const Error& e) {
    if (code && e.code() != *code)
      throw std::logic_error("expected " + expected + ", got superblock::Error(" + toString(e.code()) + "): " + e.what());
    return e;
  }
  throw std::logic_error("expected " + expected + ", nothing was thrown");
}

TempDir::TempDir(const std::string& prefix) {
  // mkdtemp: a new folder of mode 0700 that did not exist, so no one else's folder or link is used.
  std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw Error(ErrorCode::Io, {pattern}, std::string("cannot create a temporary folder: ") + std::strerror(errno));
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& relative, const std::string& text) const {
  const fs::path p = path_ / relative;
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw Error(ErrorCode::Io, {p.string(), "", "", -1.0}, "cannot write " + p.string());
  return p;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCode::Io, {file.string(), "", "", -1.0}, "cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace superblock::testing
