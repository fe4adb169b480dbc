// A miniature of the thesis' closed loop (Figure 4-10) built from the kernels, without actuators
// or sensors: airframe (ZOH, T = 0.01) -> ADAPT (StepResponseIdentifier) -> CTRL (PorterPI),
// the plant switching from Table A-2 to Table A-3 at `change_time`, as in Section 5.3.3.
#pragma once

#include <cmath>
#include <functional>
#include <random>

#include "adaptive/identifier.hpp"
#include "adaptive/porter_pi.hpp"
#include "superblock/host/analysis/lti.hpp"
#include "thesis_tables.hpp"

namespace adaptive_test {

using namespace thesis_tables;  // the printed Tables A-2, A-3 (tests/support)

struct LoopResult {
  double first_fault_time = -1.0;  // first t >= switch-on with r >= r0
  double max_r_after_change = -1.0;
  Eigen::Matrix2d H_final;
  double max_abs_y = 0.0;
};

struct AdaptiveLoop {
  adaptive::IdentifierConfig id;
  double t_final = 12.0, change_time = 6.0, noise = 0.0;
  bool adaptive_gains = true;
  std::uint64_t seed = 1;

  AdaptiveLoop() {
    id.C = airframe(kMach09Derivatives).C;
    id.H0 = b1Matrix(kMach09B1);
  }

  // Reference: flight-path angle and pitch-rate doublets, a stand-in for Figures 4-12/4-13.
  static Eigen::Vector2d reference(double t) {
    const double g = (std::fmod(t, 4.0) < 2.0 ? 1.0 : -1.0) * (t > 0.5 ? 1.0 : 0.0);
    const double q = 2.0 * std::sin(2.0 * M_PI * 0.4 * t) + (std::fmod(t + 1.0, 3.0) < 1.5 ? 1.0 : -1.0);
    return Eigen::Vector2d(g, q);
  }

  LoopResult run(const std::function<void(double, const adaptive::StepResponseIdentifier&)>& visit = {}) {
    const Airframe a9 = airframe(kMach09Derivatives), a3 = airframe(kMach03Derivatives);
    const auto d9 = superblock::lti::c2d(a9.A, a9.B, id.T), d3 = superblock::lti::c2d(a3.A, a3.B, id.T);
    adaptive::StepResponseIdentifier ident(4, id);
    adaptive::PorterPIConfig pc;
    pc.sigma = Eigen::Vector2d(0.3, 0.7);
    pc.rho = 0.8;
    pc.T = id.T;
    adaptive::PorterPI pi(pc, id.H0);
    const int L = 5;
    Eigen::VectorXd u_del = Eigen::VectorXd::Zero(2 * L), y_del = Eigen::VectorXd::Zero(2 * L);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(4), u(2), e(2);
    const Eigen::VectorXd up = Eigen::VectorXd::Constant(2, 1e9), lo = -up;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> N(0.0, 1.0);
    LoopResult res;
    const int steps = static_cast<int>(std::lround(t_final / id.T));
    for (int k = 0; k <= steps; ++k) {
      const double t = k * id.T;
      const bool after = t >= change_time - 1e-9;
      const Airframe& af = after ? a3 : a9;
      const auto& d = after ? d3 : d9;
      Eigen::VectorXd y = af.C * x;
      res.max_abs_y = std::max(res.max_abs_y, y.cwiseAbs().maxCoeff());
      if (noise > 0.0) y += noise * Eigen::VectorXd::NullaryExpr(2, [&] { return N(rng); });
      ident.step(t, u_del, y, y_del, af.A, af.B);
      if (adaptive_gains) pi.setStepResponse(ident.H());
      e = reference(t) - y;
      pi.output(e, u);
      pi.update(e, u, up, lo);
      if (visit) visit(t, ident);
      if (ident.adapting()) {
        const double r = ident.estimator().faultStatistic();
        if (res.first_fault_time < 0.0 && r >= id.hagglund.r0) res.first_fault_time = t;
        if (after) res.max_r_after_change = std::max(res.max_r_after_change, r);
      }
      // Delay lines (DEL U, DEL Y) and the plant.
      for (int j = L - 1; j >= 1; --j) {
        u_del.segment(2 * j, 2) = u_del.segment(2 * (j - 1), 2);
        y_del.segment(2 * j, 2) = y_del.segment(2 * (j - 1), 2);
      }
      u_del.head(2) = u;
      y_del.head(2) = af.C * x;  // delayed measurement (noise-free part is what the sensor saw)
      if (noise > 0.0) y_del.head(2) = y;
      x = d.Phi * x + d.Psi * u;
    }
    res.H_final = ident.H();
    return res;
  }
};

}  // namespace adaptive_test
