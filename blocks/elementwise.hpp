// Width inference shared by Sum and Product: every input has the output's width or width 1
// (a scalar, broadcast to every element).
#pragma once

#include "superblock/sdk.hpp"

namespace superblock::stdblocks {

inline void broadcastWidths(Widths& w, const Location& where) {
  int n = -1, first = -1;
  bool all_known = true;
  for (int k = 0; k < w.numInputs(); ++k) {
    const int wk = w.in(k);
    if (wk < 0) {
      all_known = false;
    } else if (wk != 1) {
      if (n >= 0 && wk != n)
        widthError(where, "input 'u" + std::to_string(k + 1) + "' has width " + std::to_string(wk) +
                              " but 'u" + std::to_string(first + 1) + "' has width " + std::to_string(n) +
                              "; inputs must have one width, or width 1 (broadcast)");
      n = wk;
      first = k;
    }
  }
  const int wo = w.out(0);
  if (n >= 0) {
    requireOut(w, 0, n, where, "y", "input 'u" + std::to_string(first + 1) + "' has width " + std::to_string(n));
  } else if (all_known) {
    requireOut(w, 0, 1, where, "y", "every input has width 1");
  } else if (wo == 1) {
    // A scalar output leaves no room for wider inputs.
    for (int k = 0; k < w.numInputs(); ++k)
      if (w.in(k) < 0) w.setIn(k, 1);
  }
}

}  // namespace superblock::stdblocks
