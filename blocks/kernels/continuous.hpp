// Step laws of the std continuous blocks, shared by their interpreted methods and accelerated
// plans (standard headers only: this text is compiled into the plans).
#pragma once

#include <algorithm>

namespace sbstd {

// Integrator output: the state, clamped to the limits.
inline void integratorLimited(const double* x, const double* lo, const double* hi, double* y, long n) {
  for (long i = 0; i < n; ++i) y[i] = std::min(std::max(x[i], lo[i]), hi[i]);
}
inline void copy(const double* x, double* y, long n) {
  for (long i = 0; i < n; ++i) y[i] = x[i];
}

// Integrator derivative: u, except 0 while the state sits at a limit and u pushes outward (so it
// leaves the limit as soon as u reverses).
inline void integratorDerivatives(const double* x, const double* u, const double* lo, const double* hi, double* dx, long n) {
  for (long i = 0; i < n; ++i) {
    const bool stuck = (x[i] >= hi[i] && u[i] > 0.0) || (x[i] <= lo[i] && u[i] < 0.0);
    dx[i] = stuck ? 0.0 : u[i];
  }
}

// Integrator update: the state clamped into the limits; counts the major steps at which some
// element sits at a limit.
inline void integratorClamp(double* x, const double* lo, const double* hi, long n, long& limited_steps) {
  bool at_limit = false;
  for (long i = 0; i < n; ++i) {
    x[i] = std::clamp(x[i], lo[i], hi[i]);
    at_limit = at_limit || x[i] == lo[i] || x[i] == hi[i];
  }
  limited_steps += at_limit;
}

}  // namespace sbstd
