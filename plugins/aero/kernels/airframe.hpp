// Step laws of the aero blocks' airframe, the A/C (TimeVaryingStateSpace), shared by their
// interpreted methods and accelerated plans (standard headers only: this text is compiled into
// the plans).
#pragma once

namespace sbaero {

// The thesis size (4 states, 2 inputs, 2 outputs), summed in the order Eigen 3.4's fixed-size
// lazy products reduce them (SSE2, no FMA), which the block's results have always been.

// y = C x with C 2x4 column-major, vectorised over the rows: y_i = ((C_i0 x0 + C_i1 x1) + C_i2 x2)
// + C_i3 x3; and the state itself on x_out.
inline void airframeOutput42(const double* c, const double* x, double* y, double* x_out) {
  for (int i = 0; i < 2; ++i) y[i] = ((c[i] * x[0] + c[i + 2] * x[1]) + c[i + 4] * x[2]) + c[i + 6] * x[3];
  for (int k = 0; k < 4; ++k) x_out[k] = x[k];
}

// dx = A x + B u with A (4x4) and B (4x2) row-major, each row pairwise over two lanes:
// dx_i = ((A_i0 x0 + A_i2 x2) + (A_i1 x1 + A_i3 x3)) + (B_i0 u0 + B_i1 u1).
inline void airframeDerivatives42(const double* a, const double* b, const double* u, const double* x, double* dx) {
  for (int i = 0; i < 4; ++i) {
    const double* ai = a + 4 * i;
    const double* bi = b + 2 * i;
    dx[i] = ((ai[0] * x[0] + ai[2] * x[2]) + (ai[1] * x[1] + ai[3] * x[3])) + (bi[0] * u[0] + bi[1] * u[1]);
  }
}

}  // namespace sbaero
