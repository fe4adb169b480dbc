// A vector difference-equation plant (3-9) from lti, for driving the estimator in tests.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Dense>

#include "superblock/lti.hpp"
#include "thesis_tables.hpp"

namespace adaptive_test {

struct DePlant {
  double a[5];               // a_0 = 1, a_1..a_4
  Eigen::Matrix2d B[4];      // B_1..B_4

  static DePlant fromTable(const char* const* derivatives) {
    const Airframe af = airframe(derivatives);
    const auto de = superblock::lti::differenceEquation(af.A, af.B, af.C, 0.01);
    DePlant p;
    p.a[0] = 1.0;
    for (int i = 0; i < 4; ++i) {
      p.a[i + 1] = de.A[i](0, 0);
      p.B[i] = de.B[i];
    }
    return p;
  }
};

// Histories u(k), y(k) with the plant switchable per sample; y(k) = sum B_i u(k-i) - a_i y(k-i) + e.
struct DeSimulation {
  std::vector<Eigen::Vector2d> u, y;
  explicit DeSimulation(int samples) : u(samples, Eigen::Vector2d::Zero()), y(samples, Eigen::Vector2d::Zero()) {}

  Eigen::Vector2d output(const DePlant& p, int k, const Eigen::Vector2d& e) {
    Eigen::Vector2d yk = e;
    for (int i = 1; i <= 4; ++i) yk += p.B[i - 1] * u[k - i] - p.a[i] * y[k - i];
    y[k] = yk;
    return yk;
  }
  // B1-mode regression at sample k (3-12): rows phi_i = u(k-1)/SF in block i; omega_i the fixed part.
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
