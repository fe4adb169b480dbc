// The top diagram's "simulation" section.
#include <algorithm>
#include <cmath>

#include "load/load_internal.hpp"

namespace superblock::detail {

SimulationSpec loadSimulation(const Json& doc, const Source& src, const Env& env, const LoadOptions& options) {
  SimulationSpec spec;
  spec.where = src.at("/simulation");
  Location log_where = spec.where;
  if (doc.contains("simulation")) {
    const Json& s = doc["simulation"];
    if (!s.is_object())
      throw Error(ErrorCode::ParamKind, spec.where, "\"simulation\" must be an object, got " + jsonTypeName(s));
    static const std::vector<std::string> solvers = {"rk4", "euler", "dopri5"};
    checkKeys(s, {"t_final", "solver", "step", "rtol", "atol", "seed", "log_interval"}, spec.where, "\"simulation\"");
    for (const auto& [key, value] : s.items()) {
      const Location w = src.at("/simulation/" + key);
      const std::string what = "simulation." + key;
      if (key == "solver") {
        const std::string solver = evalText(value, env, src.dir, w, what).text;
        if (std::find(solvers.begin(), solvers.end(), solver) == solvers.end())
          throw Error(ErrorCode::ParamValue, w,
                      "unknown solver '" + solver + "'" + didYouMean(solver, solvers) +
                          "; expected rk4, euler or dopri5");
        spec.solver = solver;
        continue;
      }
      const double x = evalScalar(value, env, w, what);
      const auto positive = [&](ErrorCode code) {
        if (!(x > 0.0)) throw Error(code, w, what + " must be > 0, got " + formatNumber(x));
        return x;
      };
      if (key == "t_final") spec.t_final = positive(ErrorCode::ParamValue);
      if (key == "step") spec.step = positive(ErrorCode::SampleTime);
      if (key == "rtol") spec.rtol = positive(ErrorCode::ParamValue);
      if (key == "atol") spec.atol = positive(ErrorCode::ParamValue);
      if (key == "seed") {
        if (x < 0.0 || x != std::floor(x) || x > 9.0e15)
          throw Error(ErrorCode::ParamValue, w, "simulation.seed must be an integer >= 0, got " + value.dump());
        spec.seed = static_cast<std::uint64_t>(x);
      }
      if (key == "log_interval") {
        if (x < 0.0)
          throw Error(ErrorCode::SampleTime, w,
                      "simulation.log_interval must be 0 (every step) or a positive multiple of simulation.step, got " +
                          formatNumber(x));
        spec.log_interval = x;
        log_where = w;
      }
    }
  }
  if (options.t_final) {
    if (!(*options.t_final > 0.0) || !std::isfinite(*options.t_final))
      throw Error(ErrorCode::Usage, spec.where,
                  "--t-final must be a finite time > 0, got " + formatNumber(*options.t_final));
    spec.t_final = *options.t_final;
  }
  if (options.seed) spec.seed = *options.seed;
  if (spec.log_interval > 0.0) {
    const double k = spec.log_interval / spec.step;
    if (std::round(k) < 1.0 || std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k))
      throw Error(ErrorCode::SampleTime, log_where,
                  "simulation.log_interval " + formatNumber(spec.log_interval) +
                      " is not a positive integer multiple of simulation.step " + formatNumber(spec.step));
  }
  return spec;
}

Json simulationJson(const SimulationSpec& s) {
  Json j = Json::object();
  j["t_final"] = s.t_final;
  j["solver"] = s.solver;
  j["step"] = s.step;
  j["rtol"] = s.rtol;
  j["atol"] = s.atol;
  j["seed"] = s.seed;
  j["log_interval"] = s.log_interval;
  return j;
}

}  // namespace superblock::detail
