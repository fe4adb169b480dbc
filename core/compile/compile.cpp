// compile(): the driver of the compiler passes, and the checks of the simulation settings.
#include <cmath>
#include <cstdio>

#include "compile/compile_internal.hpp"
#include "superblock/host/engine.hpp"

namespace superblock {

bool splitEndpoint(const std::string& s, std::string& block, std::string& port) {
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
  block = s.substr(0, dot);
  port = s.substr(dot + 1);
  return true;
}

Location at(const Location& where, const std::string& block_path) {
  Location l = where;
  l.block_path = block_path;
  return l;
}

Compiler::Compiler(const DiagramNode& root, const Registry& registry)
    : root_(root), registry_(registry), model_(std::make_unique<Model>()) {}

void Compiler::checkSimulation() {
  SimulationSpec& s = model_->sim_;
  s = root_.simulation.value_or(SimulationSpec{});
  Location where = s.where;
  if (where.file.empty()) where.file = root_.file.string();
  auto fail = [&](ErrorCode code, const std::string& key, const std::string& msg) {
    Location l = where;
    if (!l.pointer.empty()) l.pointer += "/" + key;
    throw Error(code, l, "simulation." + key + ": " + msg);
  };
  if (!(std::isfinite(s.step) && s.step > 0.0))
    fail(ErrorCode::ParamValue, "step", "the base step must be a positive number, got " + num(s.step));
  if (!(std::isfinite(s.t_final) && s.t_final >= 0.0))
    fail(ErrorCode::ParamValue, "t_final", "t_final must be a number >= 0, got " + num(s.t_final));
  if (s.solver != "rk4" && s.solver != "euler" && s.solver != "dopri5")
    fail(ErrorCode::ParamValue, "solver",
         "unknown solver '" + s.solver + "'; expected rk4, euler or dopri5" +
             didYouMean(s.solver, {"rk4", "euler", "dopri5"}));
  if (!(std::isfinite(s.rtol) && s.rtol > 0.0))
    fail(ErrorCode::ParamValue, "rtol", "rtol must be a positive number, got " + num(s.rtol));
  if (!(std::isfinite(s.atol) && s.atol > 0.0))
    fail(ErrorCode::ParamValue, "atol", "atol must be a positive number, got " + num(s.atol));

  const double n = std::round(s.t_final / s.step);
  if (std::abs(s.t_final - n * s.step) > 1e-9 * std::max(s.t_final, s.step))
    fail(ErrorCode::SampleTime, "t_final",
         "t_final " + num(s.t_final) + " is not an integer multiple of the base step " +
             num(s.step));
  if (n > 1e12) fail(ErrorCode::ParamValue, "t_final", "t_final / step is too large (" + num(n) + " steps)");
  model_->final_tick_ = static_cast<std::int64_t>(n);

  if (!(std::isfinite(s.log_interval) && s.log_interval >= 0.0))
    fail(ErrorCode::ParamValue, "log_interval",
         "log_interval must be a number >= 0, got " + num(s.log_interval));
  model_->log_ticks_ = 1;
  if (s.log_interval > 0.0) {
    const double k = std::round(s.log_interval / s.step);
    if (k < 1.0 || std::abs(s.log_interval - k * s.step) > 1e-9 * s.log_interval)
      fail(ErrorCode::SampleTime, "log_interval",
           "log_interval " + num(s.log_interval) +
               " is not an integer multiple of the base step " + num(s.step));
    model_->log_ticks_ = static_cast<std::int64_t>(k);
  }
}

void Compiler::frontPasses() {
  checkSimulation();
  levels_.clear();
  nodes_.clear();
  exec_.clear();
  flatten(root_, -1, "");
  wire();
  inferWidths();
  resolveAliases();
  resolveSampleTimes();
}

std::unique_ptr<Model> Compiler::run() {
  frontPasses();
  sortBlocks();
  allocate();
  planLogs();
  scheduleOnDemand();
  return std::move(model_);
}

std::unique_ptr<Model> compile(const DiagramNode& root, const Registry& registry) {
  Compiler c(root, registry);
  return c.run();
}

}  // namespace superblock
