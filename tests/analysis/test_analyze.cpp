// analyze on the A/C airframe (ac.json) at Mach 0.9 and Mach 0.3: the difference-equation models of
// Tables to the printed digits, and the design checks of section 4.3.1 as the thesis
// states them (completely controllable and observable; rank deficiency of one in (4-8), from the
// transmission zero at the origin, which is z = 1 after discretisation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "linear_models.hpp"
#include "thesis_tables.hpp"

namespace {

using analysis_test::airframe;

using thesis_tables::printed;
using thesis_tables::Printed;
using Table = thesis_tables::DifferenceTable;
using thesis_tables::kDifferenceTables;

void PrintTo(const Table& t, std::ostream* os) { *os << t.name; }

class AppendixATables : public ::testing::TestWithParam<Table> {};

TEST_P(AppendixATables, DifferenceEquationToThePrintedDigits) {
  const Table& t = GetParam();
  const auto p = airframe(t.condition, 0.01);
  ASSERT_EQ(p.difference.A.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Printed a = printed(t.a[i]);
    const Eigen::MatrixXd& Ai = p.difference.A[i];
    EXPECT_NEAR(Ai(0, 0), a.value, a.tol) << t.name << " A" << i + 1;
    EXPECT_NEAR(Ai(1, 1), a.value, a.tol) << t.name << " A" << i + 1;
    EXPECT_EQ(Ai(0, 1), 0.0);
    EXPECT_EQ(Ai(1, 0), 0.0);
    for (int k = 0; k < 4; ++k) {
      const Printed b = printed(t.b[i][k]);
      EXPECT_NEAR(p.difference.B[i](k / 2, k % 2), b.value, b.tol)
          << t.name << " B" << i + 1 << "(" << k / 2 + 1 << "," << k % 2 + 1 << ")";
    }
  }
  // B1 is H(T) = C Psi (2-45), Appendix B.
  EXPECT_LT((p.difference.B[0] - p.H).cwiseAbs().maxCoeff(), 1e-15);
}

TEST_P(AppendixATables, DesignChecksOfSection431) {
  const Table& t = GetParam();
  const auto p = airframe(t.condition, 0.01);
  EXPECT_EQ(p.n, 4);
  EXPECT_EQ(p.controllability_rank, 4) << t.name << ": completely controllable (4-5)";
  EXPECT_EQ(p.observability_rank, 4) << t.name << ": completely observable (4-6)";
  EXPECT_EQ(p.augmented_rank, p.n + p.m - 1) << t.name << ": rank deficiency of one in (4-8)";
  // The deficiency is the transmission zero at the origin (q = d theta/dt, eq 4-7): a finite zero
  // at s = 0, and z = exp(0 T) = 1 for the ZOH model.
  ASSERT_TRUE(p.square);
  double at_origin = 1e9, at_one = 1e9;
  for (const auto& z : p.zeros) at_origin = std::min(at_origin, std::abs(z));
  for (const auto& z : p.discrete_zeros) at_one = std::min(at_one, std::abs(z - 1.0));
  EXPECT_LT(at_origin, 1e-9) << t.name;
  EXPECT_LT(at_one, 1e-9) << t.name;
  // A square 4-state plant with C B of full rank (a "regular" plant) has n - m = 2 finite zeros.
  EXPECT_EQ(p.zeros.size(), 2u) << t.name;
  // Independent construction: with D = 0 and C B invertible, the eigenvalues of
  // A - B (C B)^{-1} C A are the n - m zeros plus m extra eigenvalues at 0. The zero that is not
  // at the origin must be among them.
  superblock::analysis::LinearModel lm;
  airframe(t.condition, 0.01, &lm);
  const Eigen::MatrixXd CB = lm.C * lm.B;
  const Eigen::MatrixXd F = lm.A - lm.B * CB.inverse() * lm.C * lm.A;
  const Eigen::VectorXcd ev = F.eigenvalues();
  const std::complex<double> other = std::abs(p.zeros[0]) < std::abs(p.zeros[1]) ? p.zeros[1] : p.zeros[0];
  double best = 1e9;
  for (Eigen::Index i = 0; i < ev.size(); ++i) best = std::min(best, std::abs(ev[i] - other));
  EXPECT_LT(best, 1e-8 * std::max(1.0, std::abs(other))) << t.name << " zero " << other;
}

INSTANTIATE_TEST_SUITE_P(Thesis, AppendixATables, ::testing::ValuesIn(kDifferenceTables),
                         [](const auto& info) { return info.param.condition == 0 ? "Mach09" : "Mach03"; });

TEST(Analyze, Mach09IsOpenLoopUnstableWithARealRootNearPoint9) {
  const auto p = airframe(0, 0.01);
  int unstable = 0;
  for (const auto& z : p.eigenvalues)
    if (z.real() > 0) {
      ++unstable;
      EXPECT_NEAR(z.real(), 0.90, 0.01);
      EXPECT_EQ(z.imag(), 0.0);
    }
  EXPECT_EQ(unstable, 1);
  // Discrete eigenvalues are exp(lambda T).
  ASSERT_EQ(p.discrete_eigenvalues.size(), p.eigenvalues.size());
  for (std::size_t i = 0; i < p.eigenvalues.size(); ++i) {
    double best = 1e9;
    for (const auto& zd : p.discrete_eigenvalues)
      best = std::min(best, std::abs(zd - std::exp(p.eigenvalues[i] * 0.01)));
    EXPECT_LT(best, 1e-12);
  }
}

TEST(Analyze, CliPrintsJsonWithTheSameResults) {
  const std::string out = std::string(SUPERBLOCK_BINARY_DIR) + "/analyze_cli_test.json";
  const std::string cmd = std::string(SUPERBLOCK_CLI) + " analyze " +
                          analysis_test::thesisFile("ac.json") +
                          " --block airframe --inputs u --outputs y --period 0.01 --json --plugin-path " +
                          SUPERBLOCK_PLUGIN_DIR + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("controllability_rank").get<int>(), 4);
  EXPECT_EQ(j.at("augmented_rank").get<int>(), 5);
  const Printed a1 = printed("-3.9697145");
  EXPECT_NEAR(j.at("difference_A").at(0).at(0).at(0).get<double>(), a1.value, a1.tol);
  const Printed b1 = printed("-.3178785");
  EXPECT_NEAR(j.at("H").at(1).at(0).get<double>(), b1.value, b1.tol);
  EXPECT_EQ(j.at("model").at("A").size(), 4u);
}

}  // namespace

namespace {

using superblock::analysis::analyzePlant;

TEST(Analyze, AnalyticZerosAndRanks) {
  // G(s) = 1/(s+1) + 1/(s+3) = 2 (s + 2) / ((s+1)(s+3)): one zero at -2.
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2), D = Eigen::MatrixXd::Zero(1, 1);
  A << -1, 0, 0, -3;
  B << 1, 1;
  C << 1, 1;
  auto p = analyzePlant(A, B, C, D, 0.1);
  ASSERT_EQ(p.zeros.size(), 1u);
  EXPECT_NEAR(p.zeros[0].real(), -2.0, 1e-12);
  EXPECT_NEAR(p.zeros[0].imag(), 0.0, 1e-12);
  EXPECT_EQ(p.controllability_rank, 2);
  EXPECT_EQ(p.observability_rank, 2);
  EXPECT_EQ(p.augmented_rank, 3);  // no zero at the origin: full rank n + m
  // The ZOH model's zero, by hand: Phi = diag(e^-T, e^-3T), Psi = (1 - e^-T, (1 - e^-3T) / 3);
  // C (zI - Phi)^-1 Psi = 0  <=>  psi1 (z - p2) + psi2 (z - p1) = 0.
  const double T = 0.1, p1 = std::exp(-T), p2 = std::exp(-3 * T);
  const double s1 = 1 - p1, s2 = (1 - p2) / 3;
  ASSERT_EQ(p.discrete_zeros.size(), 1u);
  EXPECT_NEAR(p.discrete_zeros[0].real(), (s1 * p2 + s2 * p1) / (s1 + s2), 1e-12);
  // Uncontrollable and unobservable versions lose a rank each.
  B << 1, 0;
  p = analyzePlant(A, B, C, D, 0.1);
  EXPECT_EQ(p.controllability_rank, 1);
  B << 1, 1;
  C << 1, 0;
  p = analyzePlant(A, B, C, D, 0.1);
  EXPECT_EQ(p.observability_rank, 1);
  // A non-square plant has no zeros computed, and says so.
  Eigen::MatrixXd C2(2, 2);
  C2.setIdentity();
  p = analyzePlant(A, B, C2, Eigen::MatrixXd::Zero(2, 1), 0.1);
  EXPECT_FALSE(p.square);
  EXPECT_TRUE(p.zeros.empty());
  EXPECT_THROW(superblock::analysis::transmissionZeros(A, B, C2, Eigen::MatrixXd::Zero(2, 1)),
               superblock::Error);
}

}  // namespace
