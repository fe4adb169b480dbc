// Step laws of the aero actuator blocks (RateCanceller, ActuatorMonitor), shared by their
// interpreted methods and accelerated plans (standard headers only: this text is compiled into
// the plans).
#pragma once

#include <algorithm>
#include <cmath>

namespace sbaero {

// R/CANC: -rate where the position is at a limit and the rate pushes outward, else 0.
inline void rateCancel(const double* rate, const double* pos, const double* up, const double* lo, double* cancel, long n) {
  for (long i = 0; i < n; ++i) {
    const bool stop = (pos[i] >= up[i] && rate[i] > 0.0) || (pos[i] <= lo[i] && rate[i] < 0.0);
    cancel[i] = stop ? -rate[i] : 0.0;
  }
}

// Counts the major steps at which some element is being cancelled.
inline void countCancelling(const double* cancel, long n, long& steps) {
  for (long i = 0; i < n; ++i)
    if (cancel[i] != 0.0) {
      ++steps;
      return;
    }
}

// The monitor's step: the time since the last major step (0 at the first), by left rectangles:
// the state seen at t_k counts for [t_k, t_k+1).
inline void monitorClock(double t, double& t_prev, bool& started, double& dt) {
  dt = started ? t - t_prev : 0.0;
  t_prev = t;
  started = true;
}

// The monitor's statistics of one surface element: the time at a position limit and at the
// rate limit (as seen at the last step), the peaks, and whether it is at a limit now.
inline void monitorElement(double pos, double rate, double up, double lo, double pos_tol, double rate_limit,
                           double rate_tol, double dt, double& time_pos, double& time_rate, double& max_abs_pos,
                           double& max_abs_rate, double& max_pos, double& min_pos, int& at_pos, int& at_rate) {
  time_pos += at_pos * dt;
  time_rate += at_rate * dt;
  max_abs_pos = std::max(max_abs_pos, std::abs(pos));
  max_abs_rate = std::max(max_abs_rate, std::abs(rate));
  max_pos = std::max(max_pos, pos);
  min_pos = std::min(min_pos, pos);
  at_pos = pos >= up - pos_tol || pos <= lo + pos_tol;
  at_rate = std::abs(rate) >= rate_limit * (1.0 - rate_tol);
}

}  // namespace sbaero
