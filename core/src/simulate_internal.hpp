// The continuous-state integrators of simulate(). Internal to the core.
#pragma once

#include <cstdint>
#include <memory>

#include "superblock/model.hpp"

namespace superblock {

// Advances the model's continuous states X from a major step t to t + h. Everything it needs is
// allocated by the constructor, before t = 0.
class Integrator {
 public:
  virtual ~Integrator() = default;
  // Integrates over [t, t + h]; stage evaluations call the Continuous blocks' output() (minor)
  // and derivatives(). Throws whatever a block throws; Error(Numerical) if dopri5 cannot proceed.
  virtual void advance(double t, double h, std::int64_t tick) = 0;
  // Time of the last stage evaluated (to date a failure).
  double stageTime() const { return stage_t_; }
  // True when the integrator itself gave up (not a block).
  bool failed() const { return failed_; }

 protected:
  double stage_t_ = 0.0;
  bool failed_ = false;
};

// rk4 (runge_kutta4), euler, or dopri5 (controlled runge_kutta_dopri5 with the model's rtol and
// atol, landing exactly on every major step). The solver name was checked by compile().
std::unique_ptr<Integrator> makeIntegrator(Model& model);

}  // namespace superblock
