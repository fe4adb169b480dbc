// The ZOH difference-equation models of Tables must be reproduced, to the printed
// digits (thesis_tables::printed), from the stability derivatives as printed (NOTES.md layout). This is the evidence that
// the data are used as tabulated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "superblock/sdk/error.hpp"
#include "superblock/host/analysis/lti.hpp"
#include "alloc_counter.hpp"
#include "thesis_tables.hpp"

namespace {

using Eigen::MatrixXd;
namespace lti = superblock::lti;

using thesis_tables::DifferenceTable;
using thesis_tables::kDifferenceTables;

void model(const double* d, MatrixXd& A, MatrixXd& B, MatrixXd& C) {
  const thesis_tables::Airframe a = thesis_tables::airframe(d);
  A = a.A;
  B = a.B;
  C = a.C;
}

void derivatives(const DifferenceTable& t, double* d) {
  for (int j = 0; j < 18; ++j) d[j] = std::stod(t.derivatives[j]);
}

void expectReproduces(const DifferenceTable& t) {
  double d[18];
  derivatives(t, d);
  MatrixXd A, B, C;
  model(d, A, B, C);
  const auto de = lti::differenceEquation(A, B, C, 0.01);
  for (int i = 0; i < 4; ++i) {
    const thesis_tables::Printed a = thesis_tables::printed(t.a[i]);
    EXPECT_NEAR(de.A[i](0, 0), a.value, a.tol) << t.name << " a" << i + 1 << " printed " << t.a[i];
    for (int k = 0; k < 4; ++k) {
      const thesis_tables::Printed b = thesis_tables::printed(t.b[i][k]);
      EXPECT_NEAR(de.B[i](k / 2, k % 2), b.value, b.tol)
          << t.name << " B" << i + 1 << " entry " << k << " printed " << t.b[i][k];
    }
  }
  for (int i = 0; i < 4; ++i) {  // A_i = a_i I exactly
    EXPECT_EQ(de.A[i](0, 0), de.A[i](1, 1));
    EXPECT_EQ(de.A[i](0, 1), 0.0);
    EXPECT_EQ(de.A[i](1, 0), 0.0);
  }
  // Appendix B: B_1 is the exact step-response matrix H(T) = C Psi ...
  const MatrixXd H = lti::stepResponseMatrix(A, B, C, 0.01);
  EXPECT_LT((H - de.B[0]).norm(), 1e-14 * H.norm());
  // ... and T C B (B-5) is only its approximation: it differs in the third significant digit.
  const MatrixXd approx = 0.01 * C * B;
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double rel = std::abs(approx(k / 2, k % 2) - H(k / 2, k % 2)) / std::abs(H(k / 2, k % 2));
    worst = std::max(worst, rel);
  }
  EXPECT_GT(worst, 1e-3);
  EXPECT_LT(worst, 1e-1);
}

TEST(Lti, ReproducesTableA2Mach09) { expectReproduces(kDifferenceTables[0]); }
TEST(Lti, ReproducesTableA3Mach03) { expectReproduces(kDifferenceTables[1]); }

TEST(Lti, DifferenceEquationMatchesStateSpaceSimulation) {
  // The difference equation and x(k+1) = Phi x + Psi u, y = C x give the same output from rest.
  MatrixXd A, B, C;
  double dv[18];
  derivatives(kDifferenceTables[0], dv);
  model(dv, A, B, C);
  const auto d = lti::c2d(A, B, 0.01);
  const auto de = lti::differenceEquation(d, C);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  std::vector<Eigen::Vector2d> u(200), y(200, Eigen::Vector2d::Zero());
  for (int k = 0; k < 200; ++k) u[k] = Eigen::Vector2d(std::sin(0.1 * k), std::cos(0.37 * k));
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d ys = C * x;
    Eigen::Vector2d yd = Eigen::Vector2d::Zero();
    for (int i = 1; i <= 4 && k - i >= 0; ++i) yd += de.B[i - 1] * u[k - i] - de.A[i - 1] * y[k - i];
    y[k] = yd;
    // Four poles near z = 1 make the difference equation lose a few digits to round-off.
    EXPECT_NEAR((ys - yd).norm(), 0.0, 1e-7 * (1.0 + ys.norm())) << "k = " << k;
    x = d.Phi * x + d.Psi * u[k];
  }
}

TEST(Lti, ZohOfScalarIntegrator) {
  // dx/dt = -2x + u: Phi = e^{-2T}, Psi = (1 - e^{-2T}) / 2.
  MatrixXd A(1, 1), B(1, 1);
  A << -2;
  B << 1;
  const auto d = lti::c2d(A, B, 0.1);
  EXPECT_NEAR(d.Phi(0, 0), std::exp(-0.2), 1e-15);
  EXPECT_NEAR(d.Psi(0, 0), (1 - std::exp(-0.2)) / 2, 1e-15);
}

TEST(Lti, RejectsBadShapesAndPeriod) {
  MatrixXd A = MatrixXd::Zero(2, 3), B = MatrixXd::Zero(2, 1), C = MatrixXd::Zero(1, 2);
  EXPECT_THROW(lti::c2d(A, B, 0.01), superblock::Error);
  EXPECT_THROW(lti::c2d(MatrixXd::Zero(2, 2), B, 0.0), superblock::Error);
  EXPECT_THROW(lti::c2d(MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 1), 0.01), superblock::Error);
  EXPECT_THROW(lti::stepResponseMatrix(MatrixXd::Zero(2, 2), B, MatrixXd::Zero(1, 3), 0.01),
               superblock::Error);
}

}  // namespace

namespace {

TEST(Lti, AllocationCounterSeesAllocations) {
  testsupport::CountAllocations count;
  Eigen::MatrixXd M = Eigen::MatrixXd::Random(7, 7);
  EXPECT_GE(count.count(), 1u);
  EXPECT_TRUE(M.allFinite());
}

TEST(Lti, WorkspaceMatchesAndDoesNotAllocate) {
  MatrixXd A, B, C;
  double d9[18], d3[18];
  derivatives(kDifferenceTables[0], d9);
  derivatives(kDifferenceTables[1], d3);
  lti::DifferenceEquationWorkspace ws(4, 2, 2);
  for (const double* d : {d9, d3}) {
    model(d, A, B, C);
    const auto de = lti::differenceEquation(A, B, C, 0.01);
    std::size_t allocations = 0;
    {
      testsupport::CountAllocations count;
      ASSERT_TRUE(ws.compute(A, B, C, 0.01));
      allocations = count.count();
    }
    EXPECT_EQ(allocations, 0u);
    for (int i = 1; i <= 4; ++i) {
      EXPECT_EQ(ws.a(i), de.A[i - 1](0, 0));
      EXPECT_LT((MatrixXd(ws.B(i)) - de.B[i - 1]).cwiseAbs().maxCoeff(), 1e-16);
    }
  }
  // A non-finite plant is refused and the previous result kept.
  MatrixXd bad = A;
  bad(1, 1) = std::nan("");
  const double a1 = ws.a(1);
  EXPECT_FALSE(ws.compute(bad, B, C, 0.01));
  EXPECT_EQ(ws.a(1), a1);
  EXPECT_THROW(lti::DifferenceEquationWorkspace(11, 2, 2), superblock::Error);
}

}  // namespace
