// Step laws of the std source blocks, shared by their interpreted methods and accelerated plans
// (standard headers only: this text is compiled into the plans).
#pragma once

namespace sbstd {

// Table: times T (rows of them, strictly increasing), values V (rows x width, column-major). At or
// before the first time, or with one row, the first row; at or after the last time the last row;
// else the segment [T[i], T[i + 1]) holding t, found from the cursor (time moves mostly forward),
// held (linear == 0) or interpolated.
inline void table(double t, const double* T, const double* V, long rows, long width, long linear, long& cursor, double* y) {
  const long last = rows - 1;
  if (t <= T[0] || last == 0) {
    for (long j = 0; j < width; ++j) y[j] = V[j * rows];
    return;
  }
  if (t >= T[last]) {
    for (long j = 0; j < width; ++j) y[j] = V[last + j * rows];
    return;
  }
  while (cursor + 1 < last && t >= T[cursor + 1]) ++cursor;
  while (cursor > 0 && t < T[cursor]) --cursor;
  const long i = cursor;
  if (!linear) {
    for (long j = 0; j < width; ++j) y[j] = V[i + j * rows];
    return;
  }
  const double f = (t - T[i]) / (T[i + 1] - T[i]);
  for (long j = 0; j < width; ++j) y[j] = V[i + j * rows] + f * (V[i + 1 + j * rows] - V[i + j * rows]);
}

}  // namespace sbstd
