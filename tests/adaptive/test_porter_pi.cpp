// Porter's PI law (2-46)..(2-48) with INTLIM (4.3.2).
#include <gtest/gtest.h>

#include "adaptive/porter_pi.hpp"
#include "alloc_counter.hpp"
#include "thesis_tables.hpp"

namespace {

using adaptive::PorterPI;
using adaptive::PorterPIConfig;
using Eigen::Matrix2d;
using Eigen::Vector2d;

PorterPIConfig table42() {
  PorterPIConfig c;
  c.sigma = Vector2d(0.3, 0.7);  // Table 4-2
  c.rho = 0.8;
  c.T = 0.01;
  c.intlim = true;
  return c;
}

TEST(PorterPI, GainsFromTheTableA2StepResponseMatrix) {
  // K1 = B1^{-1} Sigma with the 2x2 inverse written out, K2 = rho K1.
  const Matrix2d H = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  const double det = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
  Matrix2d Hinv;
  Hinv << H(1, 1) / det, -H(0, 1) / det, -H(1, 0) / det, H(0, 0) / det;
  const Matrix2d K1 = Hinv * Vector2d(0.3, 0.7).asDiagonal();
  PorterPI pi(table42(), H);
  EXPECT_LT((pi.K1() - K1).cwiseAbs().maxCoeff(), 1e-12 * K1.cwiseAbs().maxCoeff());
  EXPECT_LT((pi.K2() - 0.8 * K1).cwiseAbs().maxCoeff(), 1e-12 * K1.cwiseAbs().maxCoeff());
  // The asymptotic closed loop (4-9): I - H K1 = I - Sigma.
  EXPECT_LT((Matrix2d::Identity() - H * pi.K1() - Matrix2d(Vector2d(0.7, 0.3).asDiagonal())).norm(), 1e-12);
}

TEST(PorterPI, ControlLawAndIntegrator) {
  const Matrix2d H = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  PorterPI pi(table42(), H);
  const Vector2d big(1e9, 1e9), small(-1e9, -1e9);
  Vector2d Z = Vector2d::Zero(), u;
  for (int k = 0; k < 20; ++k) {
    const Vector2d e(std::sin(0.1 * k), 0.5 - 0.05 * k);
    pi.output(e, u);
    const Vector2d expected = pi.K1() * e + pi.K2() * Z;
    EXPECT_LT((u - expected).norm(), 1e-12 * (1.0 + expected.norm()));
    EXPECT_TRUE(pi.update(e, u, big, small));
    Z += 0.01 * e;  // (2-16)
    EXPECT_LT((pi.Z() - Z).norm(), 1e-15);
  }
}

TEST(PorterPI, IntlimStopsTheIntegratorExactlyWhileAtALimit) {
  const Matrix2d H = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  PorterPI pi(table42(), H);
  const Vector2d upper(25.0, 20.0), lower(-25.0, -23.0);
  Vector2d u;
  const Vector2d e(0.01, 0.02);
  pi.output(e, u);
  ASSERT_TRUE(pi.update(e, u, upper, lower));
  const Vector2d Z1 = pi.Z();
  // Commands at (>=) or beyond a limit, on either surface: Z is frozen bit for bit.
  for (const Vector2d& at : {Vector2d(25.0, 0.0), Vector2d(30.0, 0.0), Vector2d(0.0, -23.0), Vector2d(0.0, -40.0)}) {
    EXPECT_FALSE(pi.update(Vector2d(3.0, -4.0), at, upper, lower));
    EXPECT_EQ(pi.Z(), Z1);
  }
  EXPECT_EQ(pi.heldSteps(), 4);
  // Back inside: integration resumes.
  EXPECT_TRUE(pi.update(e, Vector2d(24.999, -22.999), upper, lower));
  EXPECT_EQ(pi.Z(), Z1 + 0.01 * e);
  // Without INTLIM the limit does not matter.
  PorterPIConfig cfg = table42();
  cfg.intlim = false;
  PorterPI free(cfg, H);
  EXPECT_TRUE(free.update(e, Vector2d(30.0, 0.0), upper, lower));
  EXPECT_EQ(free.Z(), 0.01 * e);
}

TEST(PorterPI, SingularStepResponseIsRejectedAndGainsHeld) {
  const Matrix2d H9 = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  const Matrix2d H3 = thesis_tables::b1Matrix(thesis_tables::kMach03B1);
  PorterPI pi(table42(), H9);
  const Matrix2d K1 = pi.K1();
  Matrix2d singular;
  singular << 1e-3, 2e-3, 2e-3, 4e-3;
  Matrix2d ill = H9;
  ill.row(1) = H9.row(0) * (1.0 + 1e-10);  // rcond ~ 1e-10
  Matrix2d nan = H9;
  nan(1, 1) = std::nan("");
  EXPECT_FALSE(pi.setStepResponse(singular));
  EXPECT_FALSE(pi.setStepResponse(ill));
  EXPECT_FALSE(pi.setStepResponse(nan));
  EXPECT_EQ(pi.rejections(), 3);
  EXPECT_EQ(pi.K1(), K1);
  // A good estimate is accepted: the Mach 0.3 gains.
  EXPECT_TRUE(pi.setStepResponse(H3));
  EXPECT_LT((H3 * pi.K1() - Matrix2d(Vector2d(0.3, 0.7).asDiagonal())).norm(), 1e-10);
  EXPECT_GT(pi.lastRcond(), 1e-3);
  // A singular initial H is a configuration error.
  EXPECT_THROW(PorterPI(table42(), singular), std::invalid_argument);
}

TEST(PorterPI, StepLoopDoesNotAllocate) {
  PorterPI pi(table42(), thesis_tables::b1Matrix(thesis_tables::kMach09B1));
  Eigen::MatrixXd H = thesis_tables::b1Matrix(thesis_tables::kMach03B1);
  Eigen::VectorXd e = Eigen::VectorXd::Constant(2, 0.1), u(2), up = Eigen::VectorXd::Constant(2, 20),
                  lo = Eigen::VectorXd::Constant(2, -20);
  testsupport::CountAllocations count;
  for (int k = 0; k < 100; ++k) {
    H(0, 0) += 1e-6;
    pi.setStepResponse(H);
    pi.output(e, u);
    pi.update(e, u, up, lo);
  }
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
