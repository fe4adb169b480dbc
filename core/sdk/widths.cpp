#include "superblock/sdk/widths.hpp"

#include <cstdio>

namespace superblock {

void Widths::setIn(int i, int width) {
  int& w = in_.at(i);
  if (w == width) return;
  if (w >= 0)
    throw Error(ErrorCode::Width, {},
                "input " + std::to_string(i) + " has width " + std::to_string(w) +
                    " but width " + std::to_string(width) + " is required");
  w = width;
  changed_ = true;
}

void Widths::setOut(int j, int width) {
  int& w = out_.at(j);
  if (w == width) return;
  if (w >= 0)
    throw Error(ErrorCode::Width, {},
                "output " + std::to_string(j) + " has width " + std::to_string(w) +
                    " but width " + std::to_string(width) + " is required");
  w = width;
  changed_ = true;
}

void widthError(const Location& where, const std::string& message, int input) {
  Error e(ErrorCode::Width, where, message);
  e.setPort(input);
  throw e;
}

void requireIn(Widths& w, int i, int width, const Location& where, const std::string& port,
               const std::string& reason, bool set) {
  const int have = w.in(i);
  if (have >= 0 && have != width)
    widthError(where, "input '" + port + "' is fed a signal of width " + std::to_string(have) +
                          " but needs width " + std::to_string(width) + ": " + reason, i);
  if (set) w.setIn(i, width);
}

void requireOut(Widths& w, int j, int width, const Location& where, const std::string& port,
                const std::string& reason) {
  const int have = w.out(j);
  if (have >= 0 && have != width)
    widthError(where, "output '" + port + "' is used with width " + std::to_string(have) +
                          " but has width " + std::to_string(width) + ": " + reason);
  w.setOut(j, width);
}

void sameWidth(Widths& w, int in, int out, int n, const Location& where, const std::string& in_port,
               const std::string& out_port, const std::string& reason, bool set_in) {
  if (n >= 0) {
    requireIn(w, in, n, where, in_port, reason, set_in);
    requireOut(w, out, n, where, out_port, reason);
    return;
  }
  const int wi = w.in(in), wo = w.out(out);
  if (wi >= 0 && wo >= 0 && wi != wo)
    widthError(where, "input '" + in_port + "' has width " + std::to_string(wi) + " but output '" +
                          out_port + "' has width " + std::to_string(wo) + "; they must be equal", in);
  if (wi >= 0) w.setOut(out, wi);
  if (wo >= 0) w.setIn(in, wo);
}

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string join(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v(i));
  return s;
}

}  // namespace superblock
