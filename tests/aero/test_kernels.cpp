// The A/C's kernels (plugins/aero/kernels/airframe.hpp) give the bits of the Eigen fixed-size lazy
// products the block computed before them (and which the recorded runs hold): y = C x with C 2x4,
// dx = A x + B u with A 4x4 and B 4x2 row-major, on random operands over many magnitudes, so that
// any other order of the sums shows.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <Eigen/Dense>

#include "kernels/airframe.hpp"

namespace {

template <int N>
Eigen::Matrix<double, N, 1> draw(std::mt19937_64& g) {
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = std::ldexp(mantissa(g), exponent(g));
  return v;
}

bool sameBits(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

TEST(AirframeKernels, OutputIsEigensLazyProductOfCBitForBit) {
  std::mt19937_64 g(1);
  int differ = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::MatrixXd C(2, 4);
    C.reshaped() = draw<8>(g);
    const Eigen::Matrix<double, 4, 1> x = draw<4>(g);
    Eigen::Matrix<double, 2, 1> ref;
    ref.noalias() = C.topLeftCorner<2, 4>().lazyProduct(x);
    double y[2], x_out[4];
    sbaero::airframeOutput42(C.data(), x.data(), y, x_out);
    differ += !sameBits(y, ref.data(), 2) || !sameBits(x_out, x.data(), 4);
  }
  EXPECT_EQ(differ, 0);
}

TEST(AirframeKernels, DerivativesAreEigensLazyProductsOfAAndBBitForBit) {
  std::mt19937_64 g(2);
  int differ = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Matrix<double, 16, 1> a = draw<16>(g);
    const Eigen::Matrix<double, 8, 1> b = draw<8>(g);
    const Eigen::Matrix<double, 4, 1> x = draw<4>(g);
    const Eigen::Matrix<double, 2, 1> u = draw<2>(g);
    const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> A(a.data());
    const Eigen::Map<const Eigen::Matrix<double, 4, 2, Eigen::RowMajor>> B(b.data());
    Eigen::Matrix<double, 4, 1> ref;
    ref.noalias() = A.lazyProduct(x);
    ref.noalias() += B.lazyProduct(u);
    double dx[4];
    sbaero::airframeDerivatives42(a.data(), b.data(), u.data(), x.data(), dx);
    differ += !sameBits(dx, ref.data(), 4);
  }
  EXPECT_EQ(differ, 0);
}

}  // namespace
