// The flagship scenario (diagrams/thesis/scenarios/adaptive_parameter_change.json) written by hand:
// the same numeric kernels (adaptive::StepResponseIdentifier, PorterPI, PerformanceIndex) and the
// same plant arithmetic (airframe, actuators with rate limit and R/CANC, 40 Hz anti-aliasing
// filters) integrated with the same odeint rk4 at the same step, with no framework in between.
// It is the baseline of the engine-overhead benchmark, and tests/perf checks that it logs the same
// signals as the engine, column by column, so the benchmark compares equal work.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace superblock_bench {

class FlagshipFused {
 public:
  // Reads the same data files the diagram uses (data/afti_f16.json, data/command_maneuver.csv)
  // from the folder diagrams/thesis. Throws std::runtime_error on unreadable data.
  explicit FlagshipFused(const std::filesystem::path& thesis_dir);

  // One 10 s run from t = 0; every state is reset, so run() can be repeated.
  void run();

  // Logged every 10 ticks like the diagram: "time" then the engine's column names.
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& samples() const { return samples_; }  // row-major
  std::size_t rows() const { return samples_.size() / columns_.size(); }

 private:
  // Flight condition data as the gain schedulers output it (row-major A, B; limits).
  struct Condition {
    Eigen::VectorXd A, B, upper, lower;
  };
  std::vector<double> cmd_t_;
  Eigen::MatrixXd cmd_v_;  // rows: table rows, columns: gamma_cmd, q_cmd
  Condition nominal_, changed_;  // scheduler outputs before and after the change
  std::vector<std::string> columns_;
  std::vector<double> samples_;
};

}  // namespace superblock_bench
