// The thesis scenarios run with the test kit (the build's plugins, in-process: the same samples as
// `superblock run` writes), and the quantity the Chapter V / Appendix D claims are about: the
// model-following index of eq (4-10).
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "superblock/testing.hpp"

namespace thesis_test {

using superblock::testing::Result;

inline std::filesystem::path thesisDir() { return std::filesystem::path(SUPERBLOCK_SOURCE_DIR) / "diagrams" / "thesis"; }

// Any diagram under diagrams/thesis/, with --set overrides.
inline Result runDiagram(const std::string& relative, const std::map<std::string, std::string>& set = {}) {
  return superblock::testing::runFile(thesisDir() / relative, {.load = {.set = set}});
}

// diagrams/thesis/scenarios/<name>.json, optionally with --set overrides; run once per process.
inline const Result& scenario(const std::string& name, const std::map<std::string, std::string>& set = {}) {
  static std::map<std::string, Result> cache;
  std::string key = name;
  for (const auto& [k, v] : set) key += " " + k + "=" + v;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, runDiagram("scenarios/" + name + ".json", set)).first;
  return it->second;
}

// Eq (4-10) for output i (0 = gamma, 1 = q) computed from the logged command and TRUE response:
// err(t) = (1/t) int_.01^t |y_m - y_h| dt, lim(t) = (1/t) int_.01^t |0.1 y_m| dt.
struct Index {
  std::vector<double> t, err, lim;
  double finalErr() const { return err.back(); }
  double finalLim() const { return lim.back(); }
  // max over t >= t0 of err - lim: <= 0 means the criterion holds from t0 on.
  double worstExcess(double t0) const {
    double w = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t0 - 1e-9) w = std::max(w, err[k] - lim[k]);
    return w;
  }
  // The first t >= t0 with err > lim, or +inf.
  double firstViolation(double t0) const {
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t0 - 1e-9 && err[k] > lim[k]) return t[k];
    return std::numeric_limits<double>::infinity();
  }
};

inline Index performanceIndex(const Result& r, int i) {
  const std::vector<double>& t = r.time();
  const std::vector<double> m = r.column("command[" + std::to_string(i) + "]");
  const std::vector<double> h = r.column("response[" + std::to_string(i) + "]");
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

// The criterion is judged from t = 2 s on, when the command has built up its 10 % band (it
// starts at 0.5 s) and the adaptation is switched on; before that the band is near zero and any
// small error -- sensor noise in particular -- "violates" a criterion nobody would apply there.
inline constexpr double kCriterionFrom = 2.0;

}  // namespace thesis_test
