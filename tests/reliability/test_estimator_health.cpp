// Numerical health of Hagglund's U-D estimator (plugins/adaptive): P = U D U' stays symmetric,
// positive definite (every D_i > 0, U unit upper triangular) and finite, and theta stays finite,
// for long runs of random, constant and zero excitation, equation noise up to 1 deg and abrupt
// parameter changes, over many seeds. 10^7 estimator steps in all (see kStepsPerCase).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "adaptive/hagglund_estimator.hpp"

namespace {

using adaptive::HagglundConfig;
using adaptive::HagglundEstimator;
using Eigen::MatrixXd;
using Eigen::VectorXd;

enum class Excitation { Random, Constant, Zero, RandomWithChanges, Intermittent };

const char* name(Excitation e) {
  switch (e) {
    case Excitation::Random: return "random";
    case Excitation::Constant: return "constant";
    case Excitation::Zero: return "zero";
    case Excitation::RandomWithChanges: return "random+changes";
    case Excitation::Intermittent: return "intermittent";
  }
  return "?";
}

// The thesis' identifier size: m = 2 outputs (gamma, q), n = 4 parameters (the B1 entries).
constexpr int kN = 4, kM = 2;
// 5 excitations x 4 noise levels x 5 seeds x 100 000 steps = 10^7 steps.
constexpr int kStepsPerCase = 100000;
constexpr int kSeeds = 5;
constexpr int kCheckEvery = 997;  // full P checks (they allocate); D and theta every step

struct Health {
  double min_d = INFINITY, max_d = 0.0, max_asym = 0.0;
  std::int64_t steps = 0;
};

// Full check of P = U D U': U unit upper triangular and finite (with every D_i > 0, checked each
// step, this makes P positive definite exactly, whatever its conditioning), and the explicit
// product symmetric and finite. A Cholesky of the explicit product is not a valid test: after
// noise-free abrupt changes P's condition number exceeds 1/eps (D spans ~15 decades), so the
// rounded product can fail LLT although the factors are sound -- the reason for the U-D form.
void checkCovariance(const HagglundEstimator& est, Health& h, const std::string& where) {
  const MatrixXd& U = est.U();
  for (int i = 0; i < kN; ++i) {
    ASSERT_EQ(U(i, i), 1.0) << where;
    for (int j = 0; j < i; ++j) ASSERT_EQ(U(i, j), 0.0) << where;
  }
  ASSERT_TRUE(U.allFinite()) << where;
  const MatrixXd P = est.covariance();
  ASSERT_TRUE(P.allFinite()) << where;
  const double asym = (P - P.transpose()).cwiseAbs().maxCoeff() / P.cwiseAbs().maxCoeff();
  h.max_asym = std::max(h.max_asym, asym);
  ASSERT_LE(asym, 1e-12) << where;
  // The diagonal of P is a sum of D_k U_ik^2 > 0.
  VectorXd diag(kN);
  est.covarianceDiagonal(diag);
  ASSERT_GT(diag.minCoeff(), 0.0) << where;
}

Health run(Excitation exc, double noise_deg, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  HagglundConfig cfg;  // Table 4-3 design values
  HagglundEstimator est(kN, kM, cfg, VectorXd::Zero(kN));
  VectorXd theta_true(kN);
  theta_true << -0.3, 0.8, 1.5, -0.05;  // B1-sized entries (deg per deg, T = 0.01 s)
  MatrixXd Phi(kM, kN);
  VectorXd y(kM), omega = VectorXd::Zero(kM);
  Phi.setZero();
  const MatrixXd constant_phi = (MatrixXd(kM, kN) << 1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.3, 1.0).finished();
  Health h;
  const std::string where = std::string(name(exc)) + ", noise " + std::to_string(noise_deg) + " deg, seed " +
                            std::to_string(seed);
  for (int k = 0; k < kStepsPerCase; ++k) {
    switch (exc) {
      case Excitation::Random:
        for (int i = 0; i < kM * kN; ++i) Phi.data()[i] = N(rng);
        break;
      case Excitation::Constant: Phi = constant_phi; break;
      case Excitation::Zero: Phi.setZero(); break;
      case Excitation::RandomWithChanges:
        for (int i = 0; i < kM * kN; ++i) Phi.data()[i] = N(rng);
        if (k % 5000 == 4999)  // abrupt change of every parameter, up to 10x and sign flips
          for (int i = 0; i < kN; ++i) theta_true(i) = 3.0 * N(rng);
        break;
      case Excitation::Intermittent:  // bursts of excitation between long quiet stretches
        if ((k / 2000) % 2 == 0) for (int i = 0; i < kM * kN; ++i) Phi.data()[i] = 1e-3 * N(rng);
        else Phi = constant_phi * 1e-2;
        break;
    }
    y = Phi * theta_true;
    for (int i = 0; i < kM; ++i) y(i) += noise_deg * N(rng);
    est.step(Phi, y, omega, k >= 50);
    const VectorXd& D = est.D();
    for (int i = 0; i < kN; ++i) {
      if (!(D(i) > 0.0) || !std::isfinite(D(i))) {
        ADD_FAILURE() << where << ": D(" << i << ") = " << D(i) << " at step " << k;
        return h;
      }
      h.min_d = std::min(h.min_d, D(i));
      h.max_d = std::max(h.max_d, D(i));
    }
    if (!est.theta().allFinite()) {
      ADD_FAILURE() << where << ": theta not finite at step " << k;
      return h;
    }
    if (k % kCheckEvery == 0) {
      checkCovariance(est, h, where + " step " + std::to_string(k));
      if (testing::Test::HasFatalFailure()) return h;
    }
    ++h.steps;
  }
  checkCovariance(est, h, where + " end");
  // The health counters agree with what we saw: every update kept D > 0.
  EXPECT_GE(est.health().min_d, 0.0) << where;
  EXPECT_LE(est.health().min_d, h.min_d * (1 + 1e-12)) << where;
  if (exc == Excitation::Zero) {
    EXPECT_EQ(est.health().updates, 0) << where << ": phi = 0 carries no information";
    EXPECT_EQ(est.D(), VectorXd::Constant(kN, cfg.a)) << where << ": P must stay at its initial a I";
  }
  if (exc == Excitation::Random && noise_deg <= 0.01) {
    // Persistent excitation: the estimate converges to the true parameters.
    EXPECT_LT((est.theta() - theta_true).norm(), 0.05) << where;
  }
  return h;
}

class EstimatorHealth : public testing::TestWithParam<Excitation> {};

TEST_P(EstimatorHealth, CovarianceStaysSymmetricPositiveDefiniteAndFinite) {
  std::int64_t steps = 0;
  double worst_ratio = 0.0;
  for (double noise : {0.0, 0.01, 0.1, 1.0}) {
    double ratio = 0.0;  // conditioning of P in the factors: reported, not bounded by design
    for (int s = 0; s < kSeeds; ++s) {
      const Health h = run(GetParam(), noise, 1000 + 17 * s);
      if (HasFailure()) return;
      steps += h.steps;
      ratio = std::max(ratio, h.max_d / h.min_d);
    }
    std::printf("%s, noise %g deg: largest max(D)/min(D) %.3g\n", name(GetParam()), noise, ratio);
    worst_ratio = std::max(worst_ratio, ratio);
  }
  RecordProperty("max_D_ratio", std::to_string(worst_ratio));
  EXPECT_EQ(steps, 4LL * kSeeds * kStepsPerCase);
}

INSTANTIATE_TEST_SUITE_P(Excitations, EstimatorHealth,
                         testing::Values(Excitation::Random, Excitation::Constant, Excitation::Zero,
                                         Excitation::RandomWithChanges, Excitation::Intermittent),
                         [](const testing::TestParamInfo<Excitation>& i) {
                           std::string s = name(i.param);
                           for (char& c : s) if (c == '+') c = '_';
                           return s;
                         });

}  // namespace
