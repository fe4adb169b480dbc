// The ZOH difference-equation models of Tables must be reproduced, to the printed
// digits, from the stability derivatives as printed (NOTES.md layout). This is the evidence that
// the data are used as tabulated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "superblock/error.hpp"
#include "superblock/lti.hpp"
#include "alloc_counter.hpp"
#include "thesis_tables.hpp"

namespace {

using Eigen::MatrixXd;
namespace lti = superblock::lti;

// The printed number as text, so tolerances follow its number of decimals.
struct Printed {
  const char* text;
  double value() const { return std::stod(text); }
  double halfUlp() const {
    const std::string s = text;
    const auto dot = s.find('.');
    const int decimals = dot == std::string::npos ? 0 : int(s.size() - dot - 1);
    return 0.5 * std::pow(10.0, -decimals);
  }
};

// Derivatives in print order: X'th X'u X'a X'q X'de X'df, Z'..., M'...
struct Table {
  const char* const* d;  // the 18 printed derivatives (thesis_tables.hpp)
  Printed a[4];     // A_i = a_i I
  Printed b[4][4];  // B_i row-major b11 b12 b21 b22
};

void model(const double* d, MatrixXd& A, MatrixXd& B, MatrixXd& C) {
  A.resize(4, 4);
  A << 0, 0, 0, 1, d[0], d[1], d[2], d[3], d[6], d[7], d[8], d[9], d[12], d[13], d[14], d[15];
  B.resize(4, 2);
  B << 0, 0, d[4], d[5], d[10], d[11], d[16], d[17];
  C.resize(2, 4);
  C << 1, 0, -1, 0, 0, 0, 0, 1;
}

// [a_1..a_4, B_1 row-major, ..., B_4 row-major] from the 18 derivatives.
Eigen::VectorXd coefficients(const double* d) {
  MatrixXd A, B, C;
  model(d, A, B, C);
  const auto de = lti::differenceEquation(A, B, C, 0.01);
  Eigen::VectorXd v(20);
  for (int i = 0; i < 4; ++i) {
    v(i) = de.A[i](0, 0);
    for (int k = 0; k < 4; ++k) v(4 + 4 * i + k) = de.B[i](k / 2, k % 2);
  }
  return v;
}

// Table A-2, Mach 0.9, 10,000 ft.
const Table kMach09{
    adaptive_test::kMach09Derivatives,
    {{"-3.9697145"}, {"5.90880295"}, {"-3.90846236"}, {".9693739519"}},
    {{{".00206579"}, {".00365134"}, {"-.3178785"}, {"-.0992575"}},
     {{"-.0062434"}, {"-.0109394"}, {".94689976"}, {".29550238"}},
     {{".00622259"}, {".01090232"}, {"-.9401651"}, {"-.2932328"}},
     {{"-.002045"}, {"-.0036142"}, {".31114387"}, {".09698786"}}}};

// Table A-3, Mach 0.3, 10,000 ft.
const Table kMach03{
    adaptive_test::kMach03Derivatives,
    {{"-3.99131"}, {"5.97377273"}, {"-3.9736152"}, {".991152575"}},
    {{{".000768645"}, {".00068963"}, {"-.03246486"}, {".00324069"}},
     {{"-.00230457"}, {"-.0020662"}, {".097218426"}, {"-.0097182"}},
     {{".002301487"}, {".0020636"}, {"-.09704231"}, {".0097143"}},
     {{"-.00076556"}, {"-.0006870"}, {".032288744"}, {"-.0032368"}}}};

void expectReproduces(const Table& t) {
  double d[18];
  for (int j = 0; j < 18; ++j) d[j] = std::stod(t.d[j]);
  const Eigen::VectorXd ours = coefficients(d);
  // The derivatives are themselves printed rounded: propagate +-half a unit of each (first order,
  // worst case, central differences) into every coefficient.
  Eigen::VectorXd propagated = Eigen::VectorXd::Zero(20);
  for (int j = 0; j < 18; ++j) {
    double e[18];
    std::copy(d, d + 18, e);
    e[j] = d[j] + Printed{t.d[j]}.halfUlp();
    const Eigen::VectorXd up = coefficients(e);
    e[j] = d[j] - Printed{t.d[j]}.halfUlp();
    propagated += ((up - coefficients(e)) / 2).cwiseAbs();
  }
  int strict = 0;
  for (int c = 0; c < 20; ++c) {
    const Printed& p = c < 4 ? t.a[c] : t.b[(c - 4) / 4][(c - 4) % 4];
    const double diff = std::abs(ours(c) - p.value());
    strict += diff <= p.halfUlp();
    // Tolerance: the printed rounding, the derivatives' rounding, and the 8th significant digit
    // (the 1987 MATRIX_x output carries about 8; three Mach 0.9 B entries need this term).
    const double tol = p.halfUlp() + propagated(c) + 5e-8 * std::abs(p.value());
    EXPECT_LE(diff, tol) << (c < 4 ? "a" : "B") << (c < 4 ? c + 1 : (c - 4) / 4 + 1)
                         << " entry " << c << ": ours " << ours(c) << " printed " << p.text;
    // And never worse than 1e-7 relative: a wrong layout, unit or discretisation is far outside.
    EXPECT_LE(diff, 1e-7 * std::abs(p.value()) + p.halfUlp());
  }
  std::printf("%d of 20 coefficients agree to the last printed digit\n", strict);

  MatrixXd A, B, C;
  model(d, A, B, C);
  const auto de = lti::differenceEquation(A, B, C, 0.01);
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

TEST(Lti, ReproducesTableA2Mach09) { expectReproduces(kMach09); }
TEST(Lti, ReproducesTableA3Mach03) { expectReproduces(kMach03); }

TEST(Lti, DifferenceEquationMatchesStateSpaceSimulation) {
  // The difference equation and x(k+1) = Phi x + Psi u, y = C x give the same output from rest.
  MatrixXd A, B, C;
  double dv[18];
  for (int j = 0; j < 18; ++j) dv[j] = std::stod(kMach09.d[j]);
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
  for (int j = 0; j < 18; ++j) d9[j] = std::stod(kMach09.d[j]), d3[j] = std::stod(kMach03.d[j]);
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
