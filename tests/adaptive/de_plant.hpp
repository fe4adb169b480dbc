// Test plants for the estimator: the Table airframes discretised (ZOH, T = 0.01 s) and
// run under a stabilising Porter PI law (Table 4-2 gains from the Mach 0.9 B1; both airframes are
// open-loop unstable, +0.9 1/s), and their difference equations (3-9) for the regression.
#pragma once

#include <algorithm>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "superblock/host/analysis/lti.hpp"
#include "thesis_tables.hpp"

namespace adaptive_test {

using namespace thesis_tables;  // the printed Tables A-2, A-3 (tests/support)

struct DePlant {
  double a[5];            // a_0 = 1, a_1..a_4
  Eigen::Matrix2d B[4];   // B_1..B_4
  superblock::lti::Discrete d;

  static DePlant fromTable(const char* const* derivatives) {
    const Airframe af = airframe(derivatives);
    DePlant p;
    p.d = superblock::lti::c2d(af.A, af.B, 0.01);
    const auto de = superblock::lti::differenceEquation(p.d, af.C);
    p.a[0] = 1.0;
    for (int i = 0; i < 4; ++i) {
      p.a[i + 1] = de.A[i](0, 0);
      p.B[i] = de.B[i];
    }
    return p;
  }
};

// u(k) = n(k) + K1 e(k) + K2 Z(k), e = -y (regulation), Z(k+1) = Z(k) + T e(k), with the airframe
// x(k+1) = Phi x + Psi u, y = C x. Closed-loop eigenvalues are inside or on the unit circle for both
// airframes, so runs of any length stay well scaled.
struct ClosedLoop {
  std::vector<Eigen::Vector2d> u, y;  // clean histories
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  Eigen::Vector2d Z = Eigen::Vector2d::Zero();
  Eigen::Matrix2d K1, K2;
  Eigen::Matrix<double, 2, 4> C;

  ClosedLoop(int samples, const DePlant& design) : u(samples, Eigen::Vector2d::Zero()), y(samples, Eigen::Vector2d::Zero()) {
    Eigen::Matrix2d sigma = Eigen::Vector2d(0.3, 0.7).asDiagonal();
    K1 = design.B[0].inverse() * sigma;
    K2 = 0.8 * K1;
    C << 1, 0, -1, 0, 0, 0, 0, 1;
  }
  // Sample k with plant p and exogenous input n: y(k), then u(k), then the state update.
  void sample(const DePlant& p, int k, const Eigen::Vector2d& n) {
    y[k] = C * x;
    const Eigen::Vector2d e = -y[k];
    u[k] = n + K1 * e + K2 * Z;
    Z += 0.01 * e;
    x = p.d.Phi * x + p.d.Psi * u[k];
  }
  // B1-mode regression at sample k (3-12): rows phi_i = u(k-1)/SF in block i; omega_i the fixed
  // part from the clean histories. y(k) = phi'(SF theta) + omega exactly once the last four
  // samples followed p.
  void b1Regression(const DePlant& p, int k, double sf, Eigen::MatrixXd& Phi, Eigen::VectorXd& omega) const {
    Phi.setZero(2, 4);
    omega.setZero(2);
    for (int i = 0; i < 2; ++i) {
      Phi.row(i).segment(2 * i, 2) = u[k - 1].transpose() / sf;
      double w = 0.0;
      for (int j = 2; j <= 4; ++j) w += p.B[j - 1].row(i).dot(u[k - j]);
      for (int j = 1; j <= 4; ++j) w -= p.a[j] * y[k - j](i);
      omega(i) = w;
    }
  }
};

inline Eigen::VectorXd vecRows(const Eigen::Matrix2d& m, double sf = 1.0) {
  Eigen::VectorXd v(4);
  v << m(0, 0), m(0, 1), m(1, 0), m(1, 1);
  return v * sf;
}

}  // namespace adaptive_test
