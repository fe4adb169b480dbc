// The widths parameter of Mux and Demux: positive integers, or -1 for one inferred entry.
#pragma once

#include <cmath>
#include <vector>

#include "superblock/host/limits.hpp"
#include "superblock/sdk.hpp"

namespace superblock::stdblocks {

// The widths as integers; `p` locates the errors at the parameter.
inline std::vector<int> portWidths(const Eigen::VectorXd& v, const Params& p) {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = v(i);
    if (!(x == std::round(x)) || !(x >= 1 || x == -1))
      p.fail("widths", "widths[" + std::to_string(i) + "] is " + num(x) +
                           "; each width is a positive integer, or -1 to infer it");
    if (x > static_cast<double>(limits::kMaxWidth))
      p.fail("widths", "widths[" + std::to_string(i) + "] is " + num(x) + ", above the limit of " +
                           std::to_string(limits::kMaxWidth) + " elements of one signal");
    out.push_back(static_cast<int>(x));
  }
  if (out.empty()) p.fail("widths", "widths is empty; give one width per port");
  return out;
}

}  // namespace superblock::stdblocks
