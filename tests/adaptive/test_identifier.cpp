// The ADAPT algorithm (StepResponseIdentifier) alone and in a miniature adaptive loop.
#include <gtest/gtest.h>

#include <cmath>

#include "adaptive/identifier.hpp"
#include "adaptive_loop.hpp"
#include "alloc_counter.hpp"

namespace {

using adaptive::EstimationMode;
using adaptive::FixedPart;
using adaptive::IdentifierConfig;
using adaptive::StepResponseIdentifier;
using adaptive_test::AdaptiveLoop;
using Eigen::MatrixXd;
using Eigen::VectorXd;

void expectNearTable(const Eigen::Matrix2d& H, const double* printed, double rel) {
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(H(k / 2, k % 2), printed[k], rel * std::abs(printed[k])) << "element " << k;
}

TEST(Identifier, AdaptiveLoopTracksTheMach03StepResponseMatrix) {
  // Section 5.3.3 without sensors or actuators: Mach 0.9 -> 0.3 at 6 s, adaptation on at 2 s,
  // unscaled and scaled (SF = 100). H is held at H0 until switch-on, the fault detector fires
  // after the change (and not before), and H converges to Table A-3's B1.
  for (double sf : {1.0, 100.0}) {
    SCOPED_TRACE("SF = " + std::to_string(sf));
    AdaptiveLoop loop;
    loop.id.scale_factor = sf;
    bool held = true;
    const auto res = loop.run([&](double t, const StepResponseIdentifier& id) {
      if (t < 2.0 - 1e-9) held = held && id.H() == loop.id.H0 && !id.adapting();
    });
    EXPECT_TRUE(held);
    EXPECT_GE(res.first_fault_time, 6.0);
    EXPECT_LE(res.first_fault_time, 7.5);
    expectNearTable(res.H_final, thesis_tables::kMach03B1, 1e-3);
    EXPECT_LT(res.max_abs_y, 50.0);  // deg, deg/s: the loop stayed stable
  }
}

TEST(Identifier, FixedPartCurrentOrNominal) {
  // "current" follows the plant's A, B; "nominal" latches the fixed part at switch-on.
  const auto a3 = thesis_tables::airframe(thesis_tables::kMach03Derivatives);
  const auto a9 = thesis_tables::airframe(thesis_tables::kMach09Derivatives);
  const double a1_03 = superblock::lti::differenceEquation(a3.A, a3.B, a3.C, 0.01).A[0](0, 0);
  const double a1_09 = superblock::lti::differenceEquation(a9.A, a9.B, a9.C, 0.01).A[0](0, 0);
  for (FixedPart fp : {FixedPart::Current, FixedPart::Nominal}) {
    AdaptiveLoop loop;
    loop.t_final = 7.0;
    loop.adaptive_gains = false;
    loop.id.fixed_part = fp;
    double a1_end = 0.0;
    loop.run([&](double, const StepResponseIdentifier& id) { a1_end = id.fixedDenominator()(1); });
    EXPECT_EQ(a1_end, fp == FixedPart::Current ? a1_03 : a1_09);
  }
  EXPECT_NEAR(a1_03, -3.99131, 5e-6);  // Table A-3
}

TEST(Identifier, RegressionUsesConditionedDelayedSamples) {
  // Target Delta_f y(k), B1-mode regressor Delta_f u(k-1)/SF in the block of output i, and
  // omega_i = sum_{j>=2} B_j(i,:) Delta_f u(k-j) - sum_j a_j Delta_f y_i(k-j), eqs (3-12), (4-13..15).
  IdentifierConfig cfg;
  const auto af = thesis_tables::airframe(thesis_tables::kMach09Derivatives);
  cfg.C = af.C;
  cfg.H0 = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  cfg.scale_factor = 100.0;
  StepResponseIdentifier id(4, cfg);
  const auto de = superblock::lti::differenceEquation(af.A, af.B, af.C, 0.01);
  const int L = 5, K = 40;
  std::vector<Eigen::Vector2d> u(K), y(K), du(K, Eigen::Vector2d::Zero()), dy(K, Eigen::Vector2d::Zero());
  for (int k = 0; k < K; ++k) {
    u[k] = Eigen::Vector2d(std::sin(0.2 * k), std::cos(0.13 * k) - 1.0);
    y[k] = Eigen::Vector2d(0.01 * k * k, std::sin(0.5 * k));
  }
  auto at = [](const std::vector<Eigen::Vector2d>& s, int k) -> Eigen::Vector2d {
    if (k < 0) return Eigen::Vector2d::Zero();
    return s[k];
  };
  VectorXd u_del(2 * L), y_del(2 * L);
  for (int k = 0; k < K; ++k) {
    du[k] = 0.8 * at(du, k - 1) + 0.2 * (at(u, k) - at(u, k - 1));
    dy[k] = 0.8 * at(dy, k - 1) + 0.2 * (at(y, k) - at(y, k - 1));
    for (int j = 1; j <= L; ++j) {
      u_del.segment<2>(2 * (j - 1)) = at(u, k - j);
      y_del.segment<2>(2 * (j - 1)) = at(y, k - j);
    }
    id.step(k * 0.01, u_del, y[k], y_del, af.A, af.B);
    const Eigen::Vector2d duk1 = at(du, k - 1);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(id.target()(i), dy[k](i), 1e-13);
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(id.regressor()(i, c), c / 2 == i ? duk1(c % 2) / 100.0 : 0.0, 1e-15);
      double w = 0.0;
      for (int j = 2; j <= 4; ++j) w += de.B[j - 1].row(i).dot(at(du, k - j));
      for (int j = 1; j <= 4; ++j) w -= de.A[j - 1](0, 0) * at(dy, k - j)(i);
      EXPECT_NEAR(id.fixedPart()(i), w, 1e-12 * (1.0 + std::abs(w)));
    }
  }
}

TEST(Identifier, FullModeParameterVectorAndHealth) {
  // theta = SF [B_1 rows, ..., B_N rows, a_1..a_N] (C-1), initialised from the plant's
  // difference equation with B_1 = H0; estimating it in the loop must stay numerically healthy
  // (the thesis' loop went unstable in this mode, 5.3.5, but the estimator must not break).
  const auto af = thesis_tables::airframe(thesis_tables::kMach09Derivatives);
  const auto de = superblock::lti::differenceEquation(af.A, af.B, af.C, 0.01);
  for (int N : {4, 3, 2}) {
    AdaptiveLoop loop;
    loop.id.mode = EstimationMode::Full;
    loop.id.order = N;
    loop.id.scale_factor = 100.0;
    loop.adaptive_gains = false;
    loop.t_final = 8.0;
    bool checked = false;
    double min_d = 1.0;
    loop.run([&](double t, const StepResponseIdentifier& id) {
      ASSERT_EQ(id.parameters(), N * 4 + N);
      if (!checked) {
        const VectorXd& th = id.estimator().theta();
        for (int j = 1; j <= N; ++j) {
          for (int k = 0; k < 4; ++k) {
            const double b = j == 1 ? thesis_tables::kMach09B1[k] : de.B[j - 1](k / 2, k % 2);
            EXPECT_NEAR(th((j - 1) * 4 + k) / 100.0, b, 1e-15 + 1e-12 * std::abs(b));
          }
          EXPECT_NEAR(th(4 * N + j - 1) / 100.0, de.A[j - 1](0, 0), 1e-12);
        }
        checked = true;
      }
      if (t > 2.0) {
        ASSERT_TRUE(id.estimator().theta().allFinite());
        ASSERT_TRUE(id.H().allFinite());
        min_d = std::min(min_d, id.estimator().D().minCoeff());
      }
    });
    EXPECT_GT(min_d, 0.0);
  }
}

TEST(Identifier, StepDoesNotAllocateEvenWhenThePlantChanges) {
  for (EstimationMode mode : {EstimationMode::B1, EstimationMode::Full}) {
  IdentifierConfig cfg;
  cfg.mode = mode;
  const auto a9 = thesis_tables::airframe(thesis_tables::kMach09Derivatives);
  const auto a3 = thesis_tables::airframe(thesis_tables::kMach03Derivatives);
  cfg.C = a9.C;
  cfg.H0 = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  cfg.switch_on = 0.05;
  StepResponseIdentifier id(4, cfg);
  VectorXd u_del = VectorXd::Random(10), y_del = VectorXd::Random(10), y = VectorXd::Random(2);
  testsupport::CountAllocations count;
  for (int k = 0; k < 200; ++k) {  // from the first sample, which also sets the initial theta
    u_del(0) = std::sin(0.1 * k);
    y(1) = std::cos(0.2 * k);
    const auto& af = k < 100 ? a9 : a3;
    id.step(k * 0.01, u_del, y, y_del, af.A, af.B);
  }
  EXPECT_EQ(count.count(), 0u);
  EXPECT_EQ(id.fixedDenominator()(4), superblock::lti::differenceEquation(a3.A, a3.B, a3.C, 0.01).A[3](0, 0));
  }
}

TEST(Identifier, RejectsInconsistentConfiguration) {
  IdentifierConfig cfg;
  cfg.C = thesis_tables::airframe(thesis_tables::kMach09Derivatives).C;
  cfg.H0 = thesis_tables::b1Matrix(thesis_tables::kMach09B1);
  auto message = [&](const IdentifierConfig& c) -> std::string {
    try {
      StepResponseIdentifier id(4, c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  IdentifierConfig c = cfg;
  c.order = 3;  // B1 mode needs the full order
  EXPECT_NE(message(c).find("order"), std::string::npos);
  c = cfg;
  c.C = MatrixXd::Zero(2, 3);
  EXPECT_NE(message(c).find("C:"), std::string::npos);
  c = cfg;
  c.H0 = MatrixXd::Zero(2, 3);
  EXPECT_NE(message(c).find("H0"), std::string::npos);
  c = cfg;
  c.scale_factor = 0.0;
  EXPECT_NE(message(c).find("scale_factor"), std::string::npos);
  c = cfg;
  c.hagglund.tau = -1;
  EXPECT_NE(message(c).find("tau"), std::string::npos);
  EXPECT_EQ(message(cfg), "");
}

}  // namespace
