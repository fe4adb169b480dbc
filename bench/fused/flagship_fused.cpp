#include "flagship_fused.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <nlohmann/json.hpp>

#include "adaptive/identifier.hpp"
#include "adaptive/performance_index.hpp"
#include "adaptive/porter_pi.hpp"

namespace superblock_bench {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vec = Eigen::VectorXd;
using CMap = Eigen::Map<const Eigen::VectorXd>;

// The scenario's numbers, as closed_loop.json, ac.json, actuator.json, sensors.json, ctrl.json,
// adapt2.json and pindx.json give them for adaptive_parameter_change.
constexpr double kH = 0.001;          // simulation.step
constexpr std::int64_t kN = 10000;    // t_final / h
constexpr std::int64_t kEvery = 10;   // T / h = log_interval / h
constexpr double kT = 0.01;
constexpr double kChange = 6.0;       // change_time
constexpr double kBandwidth = 44.0;
constexpr double kRateLimit[2] = {90.0, 78.0};
// 2*_pi*antialias_hz as sensors.json writes it: muparser's _pi is 3.141592653589 when built with
// GCC (muParserTemplateMagic.h), not the double nearest pi (the core's own "pi" is).
const double kAntialias = 2 * 3.141592653589 * 40.0;

// States of the hand-written model: airframe (4), elevator and flaperon positions, two filters.
enum : int { kAir = 0, kPos = 4, kAA = 6, kStates = 8 };

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Everything the step loop touches, allocated before t = 0.
struct Loop {
  // held inputs of the continuous part during a step
  const double* A = nullptr;  // row-major 4x4
  const double* B = nullptr;  // row-major 4x2
  const double* upper = nullptr;
  const double* lower = nullptr;
  double u[2] = {0, 0};  // surface commands (CTRL output, held)
  Eigen::MatrixXd C;
  double aaA = 0.0, aaB = 0.0, aaC = 0.0;  // the anti-aliasing filters' scalar A, B, C

  // major-step outputs
  double y[2] = {0, 0}, ymeas[2] = {0, 0}, rate[2] = {0, 0};

  // The continuous part: the actuators (rate = clamp(44 (cmd - delta)), R/CANC, integrator), the
  // airframe dx = A x + B delta, y = C x, and the anti-aliasing filters of y.
  void outputs(const double* x, double* dx) {
    for (int s = 0; s < 2; ++s) {
      const double pos = x[kPos + s];
      const double err = u[s] - pos;
      const double r = std::clamp(kBandwidth * err, -kRateLimit[s], kRateLimit[s]);
      const bool stop = (pos >= upper[s] && r > 0.0) || (pos <= lower[s] && r < 0.0);
      rate[s] = r + (stop ? -r : 0.0);
      if (dx) dx[kPos + s] = rate[s];
    }
    // The products as the engine's kernels compute them (fixed-size airframe, scalar filters):
    // the same arithmetic, so the signals agree bit for bit (tests/perf).
    const Eigen::Map<const Eigen::Vector4d> xa(x + kAir);
    Eigen::Map<Eigen::Vector2d>(y).noalias() = C.topLeftCorner<2, 4>().lazyProduct(xa);
    for (int i = 0; i < 2; ++i) ymeas[i] = aaC * x[kAA + i];
    if (!dx) return;
    Eigen::Map<Eigen::Vector4d> d(dx + kAir);
    d.noalias() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(A).lazyProduct(xa);
    d.noalias() += Eigen::Map<const Eigen::Matrix<double, 4, 2, Eigen::RowMajor>>(B).lazyProduct(
        Eigen::Map<const Eigen::Vector2d>(x + kPos));
    for (int i = 0; i < 2; ++i) dx[kAA + i] = aaA * x[kAA + i] + aaB * y[i];
  }
};

}  // namespace

FlagshipFused::FlagshipFused(const std::filesystem::path& dir) {
  const nlohmann::json data = nlohmann::json::parse(slurp(dir / "data" / "afti_f16.json"));
  const char* states[] = {"theta", "u", "alpha", "q"};
  const char* inputs[] = {"de", "df"};
  const char* rows[] = {"X'", "Z'", "M'"};
  Condition c[2];
  for (int k = 0; k < 2; ++k) {
    const nlohmann::json& cond = data.at("conditions").at(k);
    const nlohmann::json& d = cond.at("derivatives");
    RowMajor A = RowMajor::Zero(4, 4), B = RowMajor::Zero(4, 2);
    A(0, 3) = 1.0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) A(i + 1, j) = d.at(std::string(rows[i]) + states[j]).get<double>();
      for (int j = 0; j < 2; ++j) B(i + 1, j) = d.at(std::string(rows[i]) + inputs[j]).get<double>();
    }
    c[k].A = Eigen::Map<const Vec>(A.data(), 16);
    c[k].B = Eigen::Map<const Vec>(B.data(), 8);
    c[k].upper.resize(2);
    c[k].lower.resize(2);
    for (int s = 0; s < 2; ++s) {
      const nlohmann::json& l = cond.at("limits").at(s == 0 ? "elevator" : "flaperon");
      c[k].upper(s) = l.at("upper").get<double>();
      c[k].lower(s) = l.at("lower").get<double>();
    }
  }
  // The scheduler's output: from + lambda (to - from), lambda 0 before the change, 1 after.
  auto blend = [](const Vec& from, const Vec& to, double lambda) -> Vec {
    return (from.array() + lambda * (to - from).array()).matrix();
  };
  nominal_ = {blend(c[0].A, c[0].A, 0.0), blend(c[0].B, c[0].B, 0.0),
              blend(c[0].upper, c[0].upper, 0.0), blend(c[0].lower, c[0].lower, 0.0)};
  changed_ = {blend(c[0].A, c[1].A, 1.0), blend(c[0].B, c[1].B, 1.0),
              blend(c[0].upper, c[1].upper, 1.0), blend(c[0].lower, c[1].lower, 1.0)};

  std::istringstream csv(slurp(dir / "data" / "command_maneuver.csv"));
  std::string line;
  std::getline(csv, line);  // header
  std::vector<double> g, q;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    char* end = nullptr;
    cmd_t_.push_back(std::strtod(p, &end));
    g.push_back(std::strtod(end + 1, &end));
    q.push_back(std::strtod(end + 1, &end));
  }
  cmd_v_.resize(static_cast<Eigen::Index>(g.size()), 2);
  for (std::size_t i = 0; i < g.size(); ++i) cmd_v_.row(static_cast<Eigen::Index>(i)) << g[i], q[i];

  auto vec = [&](const std::string& name, int n) {
    for (int i = 0; i < n; ++i) columns_.push_back(name + "[" + std::to_string(i) + "]");
  };
  columns_.push_back("time");
  vec("command", 2);
  vec("response", 2);
  vec("measured", 2);
  vec("state", 4);
  vec("surfaces", 2);
  vec("surface_rates", 2);
  vec("surface_commands", 2);
  columns_.push_back("condition");
  vec("H_used", 4);
  vec("H_estimate", 4);
  vec("theta", 4);
  columns_.push_back("fault_r");
  vec("P_diag", 4);
  vec("pindx_error", 2);
  vec("pindx_limit", 2);
}

void FlagshipFused::run() {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;

  // ---- before t = 0: the kernels, configured as the diagram configures them ----
  const Eigen::Matrix2d H0 = (Eigen::Matrix2d() << .00206579, .00365134, -.3178785, -.0992575).finished();
  adaptive::IdentifierConfig icfg;
  icfg.mode = adaptive::EstimationMode::B1;
  icfg.order = 4;
  icfg.fixed_part = adaptive::FixedPart::Current;
  icfg.scale_factor = 1.0;
  icfg.switch_on = 2.0;
  icfg.T = kT;
  icfg.hagglund.a = 5e-5;
  icfg.hagglund.gamma1 = 0.85;
  icfg.hagglund.gamma2 = 0.95;
  icfg.hagglund.r0 = 0.5;
  icfg.hagglund.gamma3 = 0.95;
  icfg.hagglund.tau = 20;
  icfg.hagglund.r1 = 0.2;
  icfg.hagglund.v0 = 1e-10;
  icfg.conditioning.epsilon = 0.2;
  icfg.conditioning.omega = 2.25;
  icfg.conditioning.xi = 25.0;
  icfg.conditioning.lambda = 1e-6;
  icfg.C = (Eigen::MatrixXd(2, 4) << 1, 0, -1, 0, 0, 0, 0, 1).finished();
  icfg.H0 = H0;
  adaptive::StepResponseIdentifier id(4, icfg);

  adaptive::PorterPIConfig pcfg;
  pcfg.sigma = Eigen::Vector2d(0.3, 0.7);
  pcfg.rho = 0.8;
  pcfg.T = kT;
  pcfg.intlim = true;
  pcfg.min_rcond = 1e-8;
  adaptive::PorterPI pi(pcfg, H0);
  adaptive::PerformanceIndex pindx(2, 0.01, 0.1);

  Loop L;
  L.C = icfg.C;
  // The filters' realisation as StateSpace builds it from num/den (sensors.json).
  L.aaA = -(kAntialias / 1.0);
  L.aaB = 1.0;
  L.aaC = kAntialias / 1.0 - 0.0 * (kAntialias / 1.0);

  State x(kStates, 0.0), xs(kStates, 0.0);
  odeint::runge_kutta4<State> rk4;
  rk4.adjust_size(xs);
  Vec u_del = Vec::Zero(10), y_del = Vec::Zero(10);  // DEL U, DEL Y: [v(k-1); ...; v(k-5)]
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 2);
  Eigen::MatrixXd Hm = Eigen::MatrixXd::Zero(2, 2);
  Vec pdiag = Vec::Zero(4), e = Vec::Zero(2), r = Vec::Zero(2), u = Vec::Zero(2);
  double H[4], theta[4], fault_r = 0.0;

  const std::size_t ncol = columns_.size();
  samples_.assign(static_cast<std::size_t>(kN / kEvery + 1) * ncol, 0.0);
  const Eigen::Index last = static_cast<Eigen::Index>(cmd_t_.size()) - 1;
  Eigen::Index cursor = 0;
  auto rhs = [&L](const State& xv, State& dxdt, double) { L.outputs(xv.data(), dxdt.data()); };

  // ---- the step loop ----
  for (std::int64_t n = 0;; ++n) {
    const double t = static_cast<double>(n) * kH;
    const bool changed = static_cast<double>(n) * kH + 1e-6 * kH >= kChange;
    const Condition& cond = changed ? changed_ : nominal_;
    L.A = cond.A.data();
    L.B = cond.B.data();
    L.upper = cond.upper.data();
    L.lower = cond.lower.data();
    L.outputs(x.data(), nullptr);
    const bool hit = n % kEvery == 0;
    if (hit) {
      // command table, linear interpolation
      if (t <= cmd_t_[0]) r = cmd_v_.row(0).transpose();
      else if (t >= cmd_t_[last]) r = cmd_v_.row(last).transpose();
      else {
        while (cursor + 1 < last && t >= cmd_t_[cursor + 1]) ++cursor;
        while (cursor > 0 && t < cmd_t_[cursor]) --cursor;
        const double f = (t - cmd_t_[cursor]) / (cmd_t_[cursor + 1] - cmd_t_[cursor]);
        for (int j = 0; j < 2; ++j) r(j) = cmd_v_(cursor, j) + f * (cmd_v_(cursor + 1, j) - cmd_v_(cursor, j));
      }
      // ADAPT2
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) A(i, j) = L.A[i * 4 + j];
        for (int j = 0; j < 2; ++j) B(i, j) = L.B[i * 2 + j];
      }
      id.step(t, u_del, CMap(L.ymeas, 2), y_del, A, B);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          H[i * 2 + j] = id.H()(i, j);
          theta[i * 2 + j] = id.rawB1()(i, j);
        }
      fault_r = id.estimator().faultStatistic();
      id.covarianceDiagonal(pdiag);
      // CTRL
      for (int i = 0; i < 2; ++i) e(i) = r(i) - L.ymeas[i];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) Hm(i, j) = H[i * 2 + j];
      pi.setStepResponse(Hm);
      pi.output(e, u);
      L.u[0] = u(0);
      L.u[1] = u(1);
      L.outputs(x.data(), nullptr);  // the actuator rates with the new command, as logged
      // P INDX
      pindx.step(t, r, CMap(L.y, 2));

      double* row = samples_.data() + static_cast<std::size_t>(n / kEvery) * ncol;
      double* p = row;
      *p++ = t;
      for (int i = 0; i < 2; ++i) *p++ = r(i);
      for (int i = 0; i < 2; ++i) *p++ = L.y[i];
      for (int i = 0; i < 2; ++i) *p++ = L.ymeas[i];
      for (int i = 0; i < 4; ++i) *p++ = x[kAir + i];
      for (int i = 0; i < 2; ++i) *p++ = x[kPos + i];
      for (int i = 0; i < 2; ++i) *p++ = L.rate[i];
      for (int i = 0; i < 2; ++i) *p++ = L.u[i];
      *p++ = changed ? 0.0 + 1.0 * 1.0 : 0.0;
      for (int i = 0; i < 4; ++i) *p++ = H[i];
      for (int i = 0; i < 4; ++i) *p++ = H[i];
      for (int i = 0; i < 4; ++i) *p++ = theta[i];
      *p++ = fault_r;
      for (int i = 0; i < 4; ++i) *p++ = pdiag(i);
      for (int i = 0; i < 2; ++i) *p++ = pindx.error()(i);
      for (int i = 0; i < 2; ++i) *p++ = pindx.limit()(i);
    }
    if (n == kN) break;
    if (hit) {
      pi.update(e, u, CMap(L.upper, 2), CMap(L.lower, 2));
      for (int k = 4; k > 0; --k) {
        u_del.segment<2>(2 * k) = u_del.segment<2>(2 * (k - 1));
        y_del.segment<2>(2 * k) = y_del.segment<2>(2 * (k - 1));
      }
      u_del.head<2>() = u;
      y_del.head<2>() = CMap(L.ymeas, 2);
    }
    std::copy(x.begin(), x.end(), xs.begin());
    rk4.do_step(rhs, xs, t, kH);
    std::copy(xs.begin(), xs.end(), x.begin());
  }
}

}  // namespace superblock_bench
