// The control law never inverts an ill-conditioned H: Porter's PI kernel accepts a new step-response
// matrix only when its reciprocal 2-norm condition number sigma_min/sigma_max (JacobiSVD) is at
// least min_rcond (default 1e-8), and otherwise holds its last gains bit for bit. Property test over
// many seeds with matrices of known singular values H = Q1 diag(s) Q2'.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "adaptive/porter_pi.hpp"

namespace {

using adaptive::PorterPI;
using adaptive::PorterPIConfig;
using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd randomOrthogonal(std::mt19937_64& rng, int m) {
  std::normal_distribution<double> N(0.0, 1.0);
  MatrixXd G(m, m);
  for (int i = 0; i < m * m; ++i) G.data()[i] = N(rng);
  return Eigen::HouseholderQR<MatrixXd>(G).householderQ();
}

// H with singular values s_max = scale and s_min = scale * rcond (the others in between).
MatrixXd withRcond(std::mt19937_64& rng, int m, double rcond, double scale) {
  VectorXd s(m);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < m; ++i) s(i) = scale * std::pow(rcond, i == 0 ? 0.0 : (i == m - 1 ? 1.0 : U(rng)));
  return randomOrthogonal(rng, m) * s.asDiagonal() * randomOrthogonal(rng, m).transpose();
}

PorterPIConfig config(int m) {
  PorterPIConfig cfg;
  cfg.sigma = VectorXd::LinSpaced(m, 0.3, 0.7);
  return cfg;
}

TEST(ConditionBound, IllConditionedStepResponsesAreRefusedAndGainsHeld) {
  int accepted = 0, refused = 0;
  for (int m : {1, 2, 3, 5, 8}) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      std::mt19937_64 rng(seed * 7919 + m);
      std::uniform_real_distribution<double> logr(-14.0, 0.0), logs(-4.0, 4.0);
      const PorterPIConfig cfg = config(m);
      PorterPI pi(cfg, withRcond(rng, m, 0.5, 1.0));
      for (int k = 0; k < 50; ++k) {
        // Stay a factor 10 away from the bound, so rounding in the SVD cannot decide the outcome.
        double lr = logr(rng);
        if (std::abs(lr - std::log10(cfg.min_rcond)) < 1.0) lr -= 2.0;
        const double rcond = m == 1 ? 1.0 : std::pow(10.0, lr);
        const double scale = std::pow(10.0, logs(rng));
        const MatrixXd H = withRcond(rng, m, rcond, scale);
        const MatrixXd K1_before = pi.K1(), K2_before = pi.K2();
        const auto rejections = pi.rejections();
        const bool ok = pi.setStepResponse(H);
        ASSERT_EQ(ok, rcond >= cfg.min_rcond) << "m " << m << " seed " << seed << " rcond " << rcond;
        ASSERT_TRUE(pi.K1().allFinite());
        if (ok) {
          ++accepted;
          // K1 = H^{-1} Sigma, to the accuracy the condition number allows.
          const MatrixXd residual = H * pi.K1() - MatrixXd(cfg.sigma.asDiagonal());
          EXPECT_LT(residual.norm(), 1e-15 * m / rcond + 1e-12) << "rcond " << rcond;
          EXPECT_NEAR(pi.lastRcond(), rcond, 1e-6 * rcond + 1e-3 * rcond);
          EXPECT_EQ(pi.K2(), cfg.rho * pi.K1());
          // The bound's consequence: ||K1|| <= ||Sigma|| / sigma_min(H) <= ||Sigma|| / (min_rcond ||H||).
          EXPECT_LE(pi.K1().norm(), 1.0001 * std::sqrt(m) * cfg.sigma.maxCoeff() / (rcond * scale));
        } else {
          ++refused;
          EXPECT_EQ(pi.K1(), K1_before);
          EXPECT_EQ(pi.K2(), K2_before);
          EXPECT_EQ(pi.rejections(), rejections + 1);
        }
      }
    }
  }
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(refused, 1000);
}

TEST(ConditionBound, NonFiniteAndWrongShapeAreRefused) {
  std::mt19937_64 rng(5);
  PorterPI pi(config(2), withRcond(rng, 2, 0.3, 1.0));
  const MatrixXd K1 = pi.K1();
  for (double bad : {NAN, INFINITY, -INFINITY}) {
    MatrixXd H = withRcond(rng, 2, 0.3, 1.0);
    H(1, 0) = bad;
    EXPECT_FALSE(pi.setStepResponse(H));
    EXPECT_EQ(pi.K1(), K1);
  }
  EXPECT_FALSE(pi.setStepResponse(MatrixXd::Identity(3, 3)));
  EXPECT_FALSE(pi.setStepResponse(MatrixXd::Zero(2, 2)));
  EXPECT_EQ(pi.K1(), K1);
  EXPECT_EQ(pi.rejections(), 5);
}

TEST(ConditionBound, TheBoundIsConfigurable) {
  std::mt19937_64 rng(11);
  const MatrixXd H = withRcond(rng, 2, 1e-5, 1.0);
  PorterPIConfig strict = config(2);
  strict.min_rcond = 1e-3;
  PorterPI a(strict, withRcond(rng, 2, 0.5, 1.0));
  EXPECT_FALSE(a.setStepResponse(H));
  PorterPI b(config(2), withRcond(rng, 2, 0.5, 1.0));
  EXPECT_TRUE(b.setStepResponse(H));
  strict.min_rcond = 1.0;
  EXPECT_THROW(strict.validate(), std::invalid_argument);
}

}  // namespace
