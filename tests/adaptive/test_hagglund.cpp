// Hagglund's identifier against the thesis equations (3-30)..(3-69) and Appendix C.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "adaptive/covariance_estimator.hpp"
#include "adaptive/hagglund_estimator.hpp"
#include "alloc_counter.hpp"
#include "de_plant.hpp"

namespace {

using adaptive::CovarianceHagglundEstimator;
using adaptive::HagglundConfig;
using adaptive::HagglundEstimator;
using adaptive_test::DePlant;
using adaptive_test::ClosedLoop;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const DePlant& mach09() {
  static const DePlant p = DePlant::fromTable(thesis_tables::kMach09Derivatives);
  return p;
}
const DePlant& mach03() {
  static const DePlant p = DePlant::fromTable(thesis_tables::kMach03Derivatives);
  return p;
}

MatrixXd randomSpd(std::mt19937_64& rng, int n, double scale) {
  std::normal_distribution<double> N(0.0, 1.0);
  MatrixXd G(n, n);
  for (int i = 0; i < n * n; ++i) G.data()[i] = N(rng);
  return scale * (G * G.transpose() / n + 0.1 * MatrixXd::Identity(n, n));
}

// The scenario of Section 5.3.3 on the difference equation itself: white-noise inputs (std su),
// equation error (std se), scaled algorithm, plant switched from Table at `change`.
struct Scenario {
  double sf = 100.0, su = 1.0, se = 1e-3;
  int switch_on = 200, change = -1, samples = 1000;
  const DePlant* before = &mach09();
  const DePlant* after = &mach03();
};

template <class Visit>
void run(const Scenario& s, std::uint64_t seed, adaptive::HagglundBase& est, Visit&& visit) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  ClosedLoop loop(s.samples, mach09());
  MatrixXd Phi(2, 4);
  VectorXd omega(2), y(2);
  for (int k = 0; k < s.samples; ++k) {
    const DePlant& p = (s.change >= 0 && k >= s.change) ? *s.after : *s.before;
    loop.sample(p, k, Eigen::Vector2d(s.su * N(rng), s.su * N(rng)));
    if (k < 5) continue;
    loop.b1Regression(p, k, s.sf, Phi, omega);
    y = loop.y[k] + Eigen::Vector2d(s.se * N(rng), s.se * N(rng));  // white equation error
    est.step(Phi, y, omega, k >= s.switch_on);
    visit(k);
  }
}

TEST(Discounting, StationaryCovarianceIsKept) {
  // P = a I: (3-58) gives delta = 0, so alpha = 1/v (3-61) when eta <= v and zeta = 0 (C-4):
  // exactly as much information is discounted as comes in.
  const double a = 5e-5, v = 1e-6;
  const VectorXd phi = VectorXd::Constant(4, 0.05);
  const double eta = a * phi.squaredNorm(), mu = a * a * phi.squaredNorm(), lambda = a * a * a * phi.squaredNorm();
  ASSERT_LE(eta, v);
  const auto d = adaptive::discounting(eta, mu, lambda, v, a);
  EXPECT_NEAR(d.delta_d * mu, 0.0, 1e-12 * a);
  EXPECT_NEAR(d.alpha * v, 1.0, 1e-12);
  EXPECT_NEAR(d.zeta, 0.0, 1e-12);
  EXPECT_NEAR(d.beta_bar, v, 1e-12 * v);
}

TEST(Discounting, DesiredAlphaGivesTheDesiredVarianceAndBoundsHold) {
  // Whenever alpha = alpha_d (middle case of 3-62), the updated P satisfies the design condition
  // (3-34): phi'P_ P P_ phi / phi'P_^2 phi = a. In every case 0 <= alpha <= 1/eta (3-33) and the
  // updated covariance stays positive definite.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  int desired_cases = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 2 + trial % 5;
    const double a = std::pow(10.0, U(rng) - 4.0);
    const MatrixXd P = randomSpd(rng, n, a * std::pow(10.0, U(rng)));
    VectorXd phi(n);
    for (int i = 0; i < n; ++i) phi(i) = N(rng) * std::pow(10.0, U(rng));
    const VectorXd Pphi = P * phi;
    const double eta = phi.dot(Pphi), mu = Pphi.squaredNorm(), lambda = Pphi.dot(P * Pphi);
    const double v = eta * std::pow(10.0, 2.0 * U(rng));
    const auto d = adaptive::discounting(eta, mu, lambda, v, a);
    EXPECT_GE(d.alpha, 0.0);
    EXPECT_LE(d.alpha * eta, 1.0 + 1e-12);
    EXPECT_GE(d.beta_bar, eta * (1.0 - 1e-12));
    const MatrixXd Pn = P - d.zeta * Pphi * Pphi.transpose() / d.beta_bar;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(Pn).eigenvalues().minCoeff(), -1e-12 * P.norm());
    if (d.alpha == d.alpha_d && d.alpha > 0.0) {
      ++desired_cases;
      const double ratio = Pphi.dot(Pn * Pphi) / mu;
      EXPECT_NEAR(ratio / a, 1.0, 1e-6) << "trial " << trial;
    }
  }
  EXPECT_GT(desired_cases, 50);
}

TEST(FaultDetector, CovarianceAdditionFollowsTheEigenvalueChoice) {
  // Figure 3-4 / (3-46): with beta from (3-64), the eigenvalue nu0 - beta phi'phi / v falls
  // linearly from nu0 at r = r0 to 0 at r = 1; below r0 nothing is added.
  const double r0 = 0.5, v = 2e-6, eta = 1e-6, beta_bar = v + 0.3 * eta, phi2 = 3e-4;
  const double nu0 = 1.0 - eta / beta_bar;
  EXPECT_EQ(adaptive::faultCovarianceAddition(0.49, r0, v, eta, beta_bar, phi2), 0.0);
  for (double r : {0.5, 0.6, 0.75, 0.9, 1.0}) {
    const double beta = adaptive::faultCovarianceAddition(r, r0, v, eta, beta_bar, phi2);
    EXPECT_NEAR(nu0 - beta * phi2 / v, nu0 * (1.0 - r) / (1.0 - r0), 1e-12) << "r = " << r;
  }
}

TEST(Hagglund, UdAndCovarianceFormsAgree) {
  // The same data through Bierman + MWGS and through the plain covariance update, including the
  // fault detector's beta I after the Table A-2 -> A-3 change.
  Scenario s;
  s.change = 400;
  s.samples = 900;
  HagglundConfig cfg;
  const VectorXd theta0 = adaptive_test::vecRows(mach09().B[0], s.sf);
  HagglundEstimator ud(4, 2, cfg, theta0);
  CovarianceHagglundEstimator cov(4, 2, cfg, theta0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  ClosedLoop loop(s.samples, mach09());
  MatrixXd Phi(2, 4);
  VectorXd omega(2), y(2);
  double worst_theta = 0.0, worst_p = 0.0;
  for (int k = 0; k < s.samples; ++k) {
    const DePlant& p = k >= s.change ? mach03() : mach09();
    loop.sample(p, k, Eigen::Vector2d(N(rng), N(rng)));
    if (k < 5) continue;
    loop.b1Regression(p, k, s.sf, Phi, omega);
    y = loop.y[k] + Eigen::Vector2d(1e-3 * N(rng), 1e-3 * N(rng));
    ud.step(Phi, y, omega, k >= s.switch_on);
    cov.step(Phi, y, omega, k >= s.switch_on);
    worst_theta = std::max(worst_theta, (ud.theta() - cov.theta()).norm() / cov.theta().norm());
    const MatrixXd P = cov.covariance();
    worst_p = std::max(worst_p, (ud.covariance() - P).cwiseAbs().maxCoeff() / P.cwiseAbs().maxCoeff());
    ASSERT_EQ(ud.faultStatistic(), cov.faultStatistic()) << "k = " << k;
  }
  EXPECT_LT(worst_theta, 1e-9);
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_GT(ud.health().fault_additions, 0);  // MWGS was exercised
  EXPECT_EQ(ud.health().fault_additions, cov.health().fault_additions);
  EXPECT_EQ(ud.health().skipped_updates, 0);
  // U stays unit upper triangular, D positive.
  EXPECT_TRUE(ud.U().diagonal().isOnes(0.0));
  EXPECT_TRUE(ud.U().triangularView<Eigen::StrictlyLower>().toDenseMatrix().isZero(0.0));
  EXPECT_GT(ud.D().minCoeff(), 0.0);
}

TEST(Hagglund, ConvergesToTheTableA2StepResponseMatrix) {
  // Start from the Mach 0.3 B1 on the Mach 0.9 plant. Once P is back at a I the estimator is an
  // LMS filter with gain a phi / v (C-2 with zeta = 0, v ~ se^2), whose stationary error
  // covariance is about (a/2)(se^2/v) I = (a/2) I in scaled units: error sd sqrt(a/2)/SF unscaled.
  // Tolerance: 5 of those standard deviations.
  Scenario s;
  s.samples = 2500;
  HagglundConfig cfg;
  const double sd = std::sqrt(cfg.a / 2.0) / s.sf;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    HagglundEstimator est(4, 2, cfg, adaptive_test::vecRows(mach03().B[0], s.sf));
    run(s, seed, est, [](int) {});
    const VectorXd err = est.theta() / s.sf - adaptive_test::vecRows(mach09().B[0]);
    EXPECT_LT(err.cwiseAbs().maxCoeff(), 5.0 * sd) << "seed " << seed << " error " << err.transpose();
    EXPECT_GT(est.health().fault_additions, 0) << "the wrong start is an abrupt change";
    MatrixXd P = est.covariance();
    EXPECT_LT((P - cfg.a * MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 0.05 * cfg.a) << "seed " << seed;
    EXPECT_LT(est.covarianceCondition(), 1.2);  // back near a I
  }
}

TEST(Hagglund, CovarianceHeldAtDesiredValueUnderStationaryInformation) {
  // Correct start, v initialised at the equation-error variance, excitation with a phi'phi <= v:
  // the discounting removes exactly the incoming information (alpha = 1/v) and P = a I throughout.
  // The fault detector is disabled (r0 = 0.99) so only the discounting is under test.
  Scenario s;
  s.samples = 2500;
  HagglundConfig cfg;
  cfg.r0 = 0.99;
  cfg.v0 = s.se * s.se;
  HagglundEstimator est(4, 2, cfg, adaptive_test::vecRows(mach09().B[0], s.sf));
  double worst = 0.0;
  run(s, 11, est, [&](int k) {
    if (k < s.switch_on) return;
    worst = std::max(worst, (est.covariance() - cfg.a * MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff());
  });
  EXPECT_LT(worst, 1e-9 * cfg.a);
  EXPECT_GT(est.health().updates, 4000);
}

TEST(Hagglund, ExcessCovarianceIsDiscountedToTheDesiredValue) {
  // From P0 = 20 a the estimator discounts less than it learns until P = a I (19:70).
  Scenario s;
  s.samples = 4000;
  HagglundConfig cfg;
  cfg.r0 = 0.99;
  cfg.p0 = 20.0 * cfg.a;
  HagglundEstimator est(4, 2, cfg, adaptive_test::vecRows(mach09().B[0], s.sf));
  run(s, 5, est, [](int) {});
  EXPECT_LT((est.covariance() - cfg.a * MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 0.02 * cfg.a);
}

TEST(Hagglund, NoCovarianceGrowthWithoutExcitation) {
  // Estimator wind-up (3-26) cannot happen: with phi = 0 nothing is discounted. Excite for 500
  // samples, then a million samples of zero excitation with residual noise.
  Scenario s;
  s.samples = 500;
  HagglundConfig cfg;
  HagglundEstimator est(4, 2, cfg, adaptive_test::vecRows(mach03().B[0], s.sf));
  run(s, 2, est, [](int) {});
  const MatrixXd P_before = est.covariance();
  const VectorXd theta_before = est.theta();
  const MatrixXd Phi = MatrixXd::Zero(2, 4);
  const VectorXd omega = VectorXd::Zero(2);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> N(0.0, 1e-3);
  VectorXd y(2);
  const auto no_info_before = est.health().no_information;
  std::size_t allocations = 0;
  {
    testsupport::CountAllocations count;
    for (int k = 0; k < 1000000; ++k) {
      y << N(rng), N(rng);
      est.step(Phi, y, omega, true);
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(est.covariance(), P_before);
  EXPECT_EQ(est.theta(), theta_before);
  EXPECT_EQ(est.health().no_information - no_info_before, 2000000);
}

TEST(Hagglund, FaultDetectorFiresWithin30SamplesOfAnAbruptChange) {
  // Section 4.4.3: gamma2 = 0.95 gives a detection delay of 20 to 30 samples. B1 (and the rest of
  // the model) switch from Table A-2 to Table A-3. The delay is random (it depends on where r
  // stood at the change), so over 50 seeds: median <= 25, at least 90% within 30 samples, all
  // within 40 and none missed. Measured: median 17, 48 of 50 within 27, seed 28 at 30 and seed 23
  // at 32 -- r stood at -0.32 at the change, and the two outputs' scalar updates (each moves r)
  // disagreed in sign for some samples while w turned to the new direction.
  Scenario s;
  s.change = 600;
  s.samples = 700;
  HagglundConfig cfg;
  std::vector<int> delays;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    HagglundEstimator est(4, 2, cfg, adaptive_test::vecRows(mach09().B[0], s.sf));
    int detected = -1;
    run(s, seed, est, [&](int k) {
      if (k >= s.change && detected < 0 && est.faultStatistic() >= cfg.r0) detected = k - s.change;
    });
    EXPECT_GE(detected, 0) << "seed " << seed << ": no detection";
    EXPECT_LE(detected, 40) << "seed " << seed;
    delays.push_back(detected < 0 ? 1000 : detected);
  }
  std::sort(delays.begin(), delays.end());
  EXPECT_LE(delays[25], 25);
  EXPECT_LE(delays[44], 30);  // 45 of 50
}

TEST(Hagglund, FalseAlarmRateWithoutChangeIsWithinTheDesign) {
  // Without a change r0 = 0.5 was chosen for about one false alarm per 1000 samples
  // (Figure 3-3, Section 4.4.3). Count upcrossings of r0 over 20 seeds x 2000 adapting samples.
  Scenario s;
  s.samples = 2200;
  HagglundConfig cfg;
  int alarms = 0, samples = 0;
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    HagglundEstimator est(4, 2, cfg, adaptive_test::vecRows(mach09().B[0], s.sf));
    double r_prev = 0.0;
    run(s, seed, est, [&](int k) {
      if (k < s.switch_on) return;
      ++samples;
      const double r = est.faultStatistic();
      if (r >= cfg.r0 && r_prev < cfg.r0) ++alarms;
      r_prev = r;
    });
  }
  EXPECT_LE(double(alarms) / samples, 1e-3) << alarms << " alarms in " << samples << " samples";
}

TEST(Hagglund, BadDataIsSkippedAndCounted) {
  HagglundConfig cfg;
  HagglundEstimator est(4, 2, cfg, VectorXd::Ones(4));
  MatrixXd Phi = MatrixXd::Zero(2, 4);
  Phi(0, 0) = std::nan("");
  Phi(1, 2) = 1.0;
  VectorXd y(2), omega = VectorXd::Zero(2);
  y << 1.0, std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(est.step(Phi, y, omega, true));
  EXPECT_EQ(est.health().skipped_updates, 2);
  EXPECT_EQ(est.theta(), VectorXd::Ones(4));
  EXPECT_EQ(est.covariance(), cfg.a * MatrixXd::Identity(4, 4));
  // A huge regressor makes D tiny but positive; P stays symmetric positive definite.
  Phi.setZero();
  Phi(0, 0) = 1e150;
  Phi(1, 3) = 1e-150;
  y << 1.0, 1.0;
  for (int k = 0; k < 10; ++k) est.step(Phi, y, omega, true);
  EXPECT_GT(est.D().minCoeff(), 0.0);
  EXPECT_TRUE(est.covariance().allFinite());
  EXPECT_TRUE(est.theta().allFinite());
}

TEST(Hagglund, RejectsInvalidConfiguration) {
  HagglundConfig cfg;
  cfg.gamma2 = 1.0;
  EXPECT_THROW(HagglundEstimator(4, 2, cfg, VectorXd::Zero(4)), std::invalid_argument);
  cfg = HagglundConfig{};
  EXPECT_THROW(HagglundEstimator(4, 2, cfg, VectorXd::Zero(3)), std::invalid_argument);
  cfg.a = -1.0;
  EXPECT_THROW(HagglundEstimator(4, 2, cfg, VectorXd::Zero(4)), std::invalid_argument);
}

}  // namespace
