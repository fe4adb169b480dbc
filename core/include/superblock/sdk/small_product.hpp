// y = A x and y += A x for the dynamic-size products inside block kernels (state-space models,
// gains). Below 8x8, Eigen's GEMV kernel costs more in dispatch and in zeroing y than the
// arithmetic itself; its coefficient-wise lazy product does not, and a 1x1 product (first-order
// filters, actuators) is one multiplication. Larger products keep the GEMV. Same rounding: every
// y_i is the same sum in the same order (the recorded signal hashes do not move).
#pragma once

#include <Eigen/Core>

namespace superblock {

inline constexpr Eigen::Index kSmallProduct = 64;  // A.size() up to 8x8

template <class Y, class A, class X>
void multiply(Y&& y, const A& a, const X& x) {
  if (a.size() == 1) y.coeffRef(0) = a.coeff(0, 0) * x.coeff(0);
  else if (a.size() <= kSmallProduct) y.noalias() = a.lazyProduct(x);
  else y.noalias() = a * x;
}

template <class Y, class A, class X>
void multiplyAdd(Y&& y, const A& a, const X& x) {
  if (a.size() == 1) y.coeffRef(0) += a.coeff(0, 0) * x.coeff(0);
  else if (a.size() <= kSmallProduct) y.noalias() += a.lazyProduct(x);
  else y.noalias() += a * x;
}

}  // namespace superblock
