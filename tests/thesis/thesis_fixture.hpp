// Runs the thesis scenarios through the CLI (SUPERBLOCK_CLI run ... --out DIR) and reads back
// signals.csv and run.json, with the quantities the Chapter V / Appendix D claims are about:
// the model-following index of eq (4-10) and the actuator monitor metrics.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace thesis_test {

struct Run {
  int exit_code = -1;
  std::string dir;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> data;  // per column
  nlohmann::json run;                     // run.json

  bool complete() const { return run.value("status", "") == "complete"; }
  const std::vector<double>& col(const std::string& name) const;
  bool has(const std::string& name) const;
  double tEnd() const { return col("time").back(); }
  // run.json metrics of a block path, e.g. "ac/elevator/monitor".
  const nlohmann::json& metrics(const std::string& path) const;
  // The samples of a column with t in [t0, t1] (1e-9 s slack), and statistics over them.
  std::vector<double> window(const std::string& name, double t0, double t1) const;
  double maxAbs(const std::string& name, double t0 = -1e9, double t1 = 1e9) const;  // largest |v|
  double max(const std::string& name, double t0, double t1) const;
  double mean(const std::string& name, double t0, double t1) const;
  double rms(const std::string& name, double t0, double t1) const;
  double valueAt(const std::string& name, double t) const;  // nearest logged sample
};

// diagrams/thesis/scenarios/<name>.json, optionally with --set overrides; cached per process.
const Run& scenario(const std::string& name, const std::map<std::string, std::string>& set = {});

// Any diagram under diagrams/thesis/ (not cached).
Run runDiagram(const std::string& relative, const std::map<std::string, std::string>& set = {});
std::filesystem::path thesisDir();

// Eq (4-10) for output i (0 = gamma, 1 = q) computed from the logged command and TRUE response:
// err(t) = (1/t) int_.01^t |y_m - y_h| dt, lim(t) = (1/t) int_.01^t |0.1 y_m| dt.
struct Index {
  std::vector<double> t, err, lim;
  double finalErr() const { return err.back(); }
  double finalLim() const { return lim.back(); }
  // max over t >= t0 of err - lim: <= 0 means the criterion holds from t0 on.
  double worstExcess(double t0) const;
  double firstViolation(double t0) const;  // first t >= t0 with err > lim, or +inf
};
Index performanceIndex(const Run& r, int i);

// The criterion is judged from t = 2 s on, when the command has built up its 10 % band (it
// starts at 0.5 s) and the adaptation is switched on; before that the band is near zero and any
// small error -- sensor noise in particular -- "violates" a criterion nobody would apply there.
inline constexpr double kCriterionFrom = 2.0;

}  // namespace thesis_test
