#include "thesis_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace thesis_test {
namespace fs = std::filesystem;

const std::vector<double>& Run::col(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::runtime_error("no column '" + name + "' in " + dir);
  return data[static_cast<std::size_t>(it - columns.begin())];
}

bool Run::has(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

const nlohmann::json& Run::metrics(const std::string& path) const {
  const auto& m = run.at("metrics");
  if (!m.contains(path)) throw std::runtime_error("no metrics for '" + path + "' in " + dir);
  return m.at(path);
}

std::vector<double> Run::window(const std::string& name, double t0, double t1) const {
  const auto& t = col("time");
  const auto& v = col(name);
  std::vector<double> out;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-9 && t[k] <= t1 + 1e-9) out.push_back(v[k]);
  return out;
}

double Run::maxAbs(const std::string& name, double t0, double t1) const {
  double m = 0.0;
  for (double x : window(name, t0, t1)) m = std::max(m, std::abs(x));
  return m;
}

double Run::max(const std::string& name, double t0, double t1) const {
  double m = -1e300;
  for (double x : window(name, t0, t1)) m = std::max(m, x);
  return m;
}

double Run::mean(const std::string& name, double t0, double t1) const {
  const auto w = window(name, t0, t1);
  double s = 0;
  for (double x : w) s += x;
  return s / static_cast<double>(w.size());
}

double Run::rms(const std::string& name, double t0, double t1) const {
  const auto w = window(name, t0, t1);
  double s = 0;
  for (double x : w) s += x * x;
  return std::sqrt(s / static_cast<double>(w.size()));
}

double Run::valueAt(const std::string& name, double tq) const {
  const auto& t = col("time");
  std::size_t best = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::abs(t[k] - tq) < std::abs(t[best] - tq)) best = k;
  return col(name)[best];
}

namespace {

// The run directories of this process, removed at exit.
const fs::path& scratch() {
  static const fs::path dir = fs::temp_directory_path() / ("superblock_thesis_" + std::to_string(::getpid()));
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup;
  return dir;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

Run execute(const fs::path& diagram, const std::string& name,
            const std::map<std::string, std::string>& set) {
  Run r;
  std::string tag = name;
  for (const auto& [k, v] : set) tag += "__" + k + "_" + v;
  for (char& c : tag)
    if (c == '/' || c == ' ') c = '_';
  r.dir = (scratch() / tag).string();
  fs::create_directories(r.dir);
  std::string cmd = std::string("\"") + SUPERBLOCK_CLI + "\" run \"" + diagram.string() + "\" --out \"" + r.dir + "\" --quiet";
  for (const auto& [k, v] : set) cmd += " --set " + k + "=" + v;
  cmd += " > \"" + r.dir + "/stdout.txt\" 2>&1";
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream rj(fs::path(r.dir) / "run.json");
  if (!rj) {
    std::ifstream log(fs::path(r.dir) / "stdout.txt");
    std::stringstream ss;
    ss << log.rdbuf();
    throw std::runtime_error("scenario " + name + " wrote no run.json (exit " + std::to_string(r.exit_code) + "): " + ss.str());
  }
  r.run = nlohmann::json::parse(rj);
  std::ifstream csv(fs::path(r.dir) / "signals.csv");
  std::string line;
  std::getline(csv, line);
  r.columns = splitCsv(line);
  r.data.assign(r.columns.size(), {});
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    const auto f = splitCsv(line);
    for (std::size_t c = 0; c < r.columns.size() && c < f.size(); ++c) r.data[c].push_back(std::strtod(f[c].c_str(), nullptr));
  }
  return r;
}

}  // namespace

const Run& scenario(const std::string& name, const std::map<std::string, std::string>& set) {
  static std::map<std::string, Run> cache;
  std::string key = name;
  for (const auto& [k, v] : set) key += " " + k + "=" + v;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, execute(thesisDir() / "scenarios" / (name + ".json"), name, set)).first;
  return it->second;
}

Run runDiagram(const std::string& relative, const std::map<std::string, std::string>& set) {
  const fs::path p = thesisDir() / relative;
  return execute(p, p.stem().string(), set);
}

fs::path thesisDir() { return fs::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis"; }

double Index::worstExcess(double t0) const {
  double w = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-9) w = std::max(w, err[k] - lim[k]);
  return w;
}

double Index::firstViolation(double t0) const {
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-9 && err[k] > lim[k]) return t[k];
  return std::numeric_limits<double>::infinity();
}

Index performanceIndex(const Run& r, int i) {
  const auto& t = r.col("time");
  const auto& m = r.col("command[" + std::to_string(i) + "]");
  const auto& h = r.col("response[" + std::to_string(i) + "]");
  Index x;
  double e = 0.0, l = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k > 0 && t[k] > 0.01 - 1e-9) {  // trapezoids on the logged grid
      const double dt = t[k] - t[k - 1];
      e += 0.5 * (std::abs(m[k] - h[k]) + std::abs(m[k - 1] - h[k - 1])) * dt;
      l += 0.05 * (std::abs(m[k]) + std::abs(m[k - 1])) * dt;
    }
    x.t.push_back(t[k]);
    x.err.push_back(t[k] > 0 ? e / t[k] : 0.0);
    x.lim.push_back(t[k] > 0 ? l / t[k] : 0.0);
  }
  return x;
}

}  // namespace thesis_test
