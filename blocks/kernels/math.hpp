// Step laws of the std math blocks, shared by their interpreted methods and accelerated plans
// (standard headers only: this text is compiled into the plans).
#pragma once

namespace sbstd {

// Gain with a scalar K: y = K u, elementwise.
inline void gain(double k, const double* u, double* y, long n) {
  for (long i = 0; i < n; ++i) y[i] = k * u[i];
}

// Sum: y_i = sum_k sign_k u_k[i], from 0.0 in input order (one rounding, one -0 for every path);
// an input of width 1 is added to every element.
inline void sum(const double* sign, const double* const* u, const long* width, long m, double* y, long n) {
  for (long i = 0; i < n; ++i) {
    double a = 0.0;
    for (long k = 0; k < m; ++k) a += sign[k] * u[k][width[k] == 1 ? 0 : i];
    y[i] = a;
  }
}

}  // namespace sbstd
