// Appendix D root locus: the closed-loop discrete roots of diagrams/thesis/appendix_d_root_locus.json
// (Mach 0.9 airframe, Porter PI law, T = 0.01 s) follow the asymptotic theory of section 2.3:
//   R1, R2 -> 1 - sigma_i            (D-1), from (2-41) with K1 = H^-1 Sigma,
//   R3, R4 -> 1 - T rho              (D-2), from (2-39) with K2 = rho K1,
//   R5     -> the plant's discrete transmission zero just inside the unit circle (2-40),
//   R6     =  1, the integrator pole cancelled by the zero at the origin (functional
//             uncontrollability, 4.3.1).
// Tolerances come from the theory, not from the results:
//  * fast roots: in coordinates (y = C x, w = N x with N Psi = 0, Z) the closed-loop matrix is
//    M0 + E with M0 = [[I - Sigma, 0, rho Sigma], [0, I, 0], [0, 0, I]] (the f -> infinity limit)
//    and E = O(T); Bauer-Fike bounds the distance of the eigenvalues of M0 + E from those of M0
//    by kappa(V0) ||E||_2, V0 the eigenvectors of M0.
//  * slow roots are 1 + T mu with mu -> mu_inf as T -> 0 (mu_inf = -rho, or the continuous zero);
//    the expansion is in powers of T A (Phi = I + T A + ...), so the relative error of
//    (1 - lambda) is at most of order T ||A||_2: |lambda - lambda_inf| <= |1 - lambda_inf| T ||A||_2.
//  * convergence as the gain K1 = H(T)^-1 Sigma ~ Sigma / (T C B) grows (T -> 0): the fast error is
//    O(T) and the slow error O(T^2), so halving T must at least shrink them by 0.6 and 0.3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>

#include "linear_models.hpp"

namespace {

using analysis_test::airframe;
using analysis_test::thesisFile;
using C = std::complex<double>;

struct Setting {
  double sigma1, sigma2, rho;
};

// The twelve settings of Tables D-1..D-3 (four per sweep over the design range of 4.3.4).
const Setting kSettings[] = {
    {0.1, 0.7, 0.8}, {0.2, 0.7, 0.8}, {0.3, 0.7, 0.8}, {0.5, 0.7, 0.8},  // D-1: sigma1
    {0.3, 0.4, 0.8}, {0.3, 0.5, 0.8}, {0.3, 0.7, 0.8}, {0.3, 0.8, 0.8},  // D-2: sigma2
    {0.3, 0.7, 0.6}, {0.3, 0.7, 0.8}, {0.3, 0.7, 1.0}, {0.3, 0.7, 1.2},  // D-3: rho
};

std::string str(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

superblock::analysis::LinearModel closedLoop(const Setting& s, double T) {
  auto l = analysis_test::sbt::Diagram::fromFile(
      thesisFile("appendix_d_root_locus.json"),
      {.load = {.set = {{"sigma1", str(s.sigma1)}, {"sigma2", str(s.sigma2)}, {"rho", str(s.rho)}, {"T", str(T)}}}});
  return analysis_test::linearize(l);
}

// Removes and returns the root nearest to `target`.
C takeNearest(std::vector<C>& roots, C target) {
  auto it = std::min_element(roots.begin(), roots.end(), [&](C a, C b) {
    return std::abs(a - target) < std::abs(b - target);
  });
  const C r = *it;
  roots.erase(it);
  return r;
}

// The plant's discrete transmission zero other than z = 1.
C plantZero(const superblock::analysis::PlantProperties& p) {
  std::vector<C> z = p.discrete_zeros;
  takeNearest(z, 1.0);
  EXPECT_EQ(z.size(), 1u);
  return z.at(0);
}

// Bauer-Fike radius of the fast-sampling limit M0 for the closed-loop map M (state [x; Z]).
double bauerFike(const Eigen::MatrixXd& M, const superblock::analysis::PlantProperties& p,
                 const Eigen::MatrixXd& Cy, const Setting& s) {
  const int n = p.n, m = p.m;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(p.discretised.Psi.transpose(), Eigen::ComputeFullV);
  const Eigen::MatrixXd N = svd.matrixV().rightCols(n - m).transpose();  // N Psi = 0, orthonormal rows
  Eigen::MatrixXd Tr = Eigen::MatrixXd::Identity(n + m, n + m);
  Tr.topLeftCorner(m, n) = Cy;
  Tr.block(m, 0, n - m, n) = N;
  const Eigen::MatrixXd Mp = Tr * M * Tr.inverse();
  Eigen::MatrixXd M0 = Eigen::MatrixXd::Identity(n + m, n + m);
  const Eigen::Vector2d sig(s.sigma1, s.sigma2);
  M0.topLeftCorner(m, m) -= sig.asDiagonal();
  M0.topRightCorner(m, m) = s.rho * Eigen::MatrixXd(sig.asDiagonal());
  Eigen::EigenSolver<Eigen::MatrixXd> es(M0);
  const Eigen::MatrixXcd V = es.eigenvectors();
  Eigen::JacobiSVD<Eigen::MatrixXcd> sv(V);
  const double kappa = sv.singularValues()(0) / sv.singularValues()(sv.singularValues().size() - 1);
  return kappa * Eigen::JacobiSVD<Eigen::MatrixXd>(Mp - M0).singularValues()(0);
}

struct Distances {
  double fast[2], slow[2];
};

Distances checkRoots(const Setting& s, double T) {
  SCOPED_TRACE("sigma1 = " + str(s.sigma1) + ", sigma2 = " + str(s.sigma2) + ", rho = " + str(s.rho) +
               ", T = " + str(T));
  superblock::analysis::LinearModel plant;
  const auto p = airframe(0, T, &plant);
  const double normA = Eigen::JacobiSVD<Eigen::MatrixXd>(plant.A).singularValues()(0);
  const auto lm = closedLoop(s, T);
  Distances d{};
  EXPECT_TRUE(lm.discrete);
  EXPECT_NEAR(lm.period, T, 1e-15);
  EXPECT_EQ(lm.A.rows(), 6);
  std::vector<C> roots = superblock::analysis::eigenvaluesByModulus(lm.A);
  if (roots.size() != 6) return d;
  for (const C& r : roots) EXPECT_LE(std::abs(r), 1.0 + 1e-9) << "at or within the unit circle";

  // R6: on the zero at the origin (z = 1), to the accuracy of the frame map.
  const C r6 = takeNearest(roots, 1.0);
  EXPECT_LT(std::abs(r6 - 1.0), 1e-8) << r6;
  // R5: near the plant's other discrete zero, computed independently by analyze.
  const C z0 = plantZero(p);
  EXPECT_LT(std::abs(z0), 1.0) << "the zero is just inside the unit circle";
  EXPECT_GT(std::abs(z0), 0.999);
  const C r5 = takeNearest(roots, z0);
  EXPECT_LE(std::abs(r5 - z0), std::abs(1.0 - z0) * T * normA) << r5 << " vs zero " << z0;
  // R1, R2 (D-1).
  const double bf = bauerFike(lm.A, p, plant.C, s);
  const double sig[2] = {s.sigma1, s.sigma2};
  for (int i = 0; i < 2; ++i) {
    const C r = takeNearest(roots, 1.0 - sig[i]);
    d.fast[i] = std::abs(r - (1.0 - sig[i]));
    EXPECT_LE(d.fast[i], bf) << "R" << i + 1 << " = " << r << " vs 1 - sigma = " << 1.0 - sig[i];
  }
  // R3, R4 (D-2).
  const double slow = 1.0 - T * s.rho;
  for (int i = 0; i < 2; ++i) {
    const C r = takeNearest(roots, slow);
    d.slow[i] = std::abs(r - slow);
    EXPECT_LE(d.slow[i], T * s.rho * T * normA) << "R" << i + 3 << " = " << r << " vs 1 - T rho = " << slow;
  }
  return d;
}

TEST(RootLocus, TwelveSettingsFollowD1AndD2) {
  for (const Setting& s : kSettings) checkRoots(s, 0.01);
}

TEST(RootLocus, RootsApproachTheAsymptotesAsTheGainGrows) {
  // K1 = H(T)^-1 Sigma grows like 1/T: halve T twice at the design point of Table 4-2.
  const Setting design{0.3, 0.7, 0.8};
  Distances prev = checkRoots(design, 0.01);
  for (double T : {0.005, 0.0025}) {
    const Distances d = checkRoots(design, T);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT(d.fast[i], 0.6 * prev.fast[i]) << "fast root " << i + 1 << " at T = " << T;
      EXPECT_LT(d.slow[i], 0.3 * prev.slow[i]) << "slow root " << i + 3 << " at T = " << T;
    }
    prev = d;
  }
}

TEST(RootLocus, SweepCommandPrintsOneRootTablePerPoint) {
  const std::string out = std::string(SUPERBLOCK_BINARY_DIR) + "/root_locus_cli_test.json";
  const std::string cmd = std::string(SUPERBLOCK_CLI) + " linearize " +
                          thesisFile("appendix_d_root_locus.json") +
                          " --sweep sigma1=0.1,0.5 --sweep rho=0.6,1.2 --json --plugin-path " +
                          SUPERBLOCK_PLUGIN_DIR + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& pts = j.at("sweep");
  ASSERT_EQ(pts.size(), 4u);
  // First sweep varies slowest; each point's roots equal a direct linearization.
  EXPECT_EQ(pts[1].at("point").at("sigma1"), "0.1");
  EXPECT_EQ(pts[1].at("point").at("rho"), "1.2");
  const auto lm = closedLoop({0.1, 0.7, 1.2}, 0.01);
  const auto direct = superblock::analysis::eigenvaluesByModulus(lm.A);
  const auto& roots = pts[1].at("eigenvalues");
  ASSERT_EQ(roots.size(), direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_NEAR(roots[i].at("re").get<double>(), direct[i].real(), 1e-12);
    EXPECT_NEAR(roots[i].at("im").get<double>(), direct[i].imag(), 1e-12);
  }
}

}  // namespace
