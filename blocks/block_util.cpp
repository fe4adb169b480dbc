#include "block_util.hpp"

#include <cstdio>

namespace superblock::stdblocks {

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

int commonLength(const Params& p, std::initializer_list<const char*> names) {
  int n = -1;
  const char* first = nullptr;
  for (const char* name : names) {
    const int len = static_cast<int>(p.vector(name).size());
    if (len == 0) p.fail(name, std::string(name) + " is empty; give a scalar or one value per element");
    if (len == 1) continue;
    if (n < 0) {
      n = len;
      first = name;
    } else if (len != n) {
      p.fail(name, std::string(name) + " has " + std::to_string(len) + " elements but " + first +
                       " has " + std::to_string(n) + "; give a scalar or one value per element");
    }
  }
  return n;
}

Eigen::VectorXd broadcast(const Eigen::VectorXd& v, int n) {
  if (v.size() == n) return v;
  return Eigen::VectorXd::Constant(n, v(0));
}

void widthError(const Location& where, const std::string& message) {
  throw Error(ErrorCode::Width, where, message);
}

void requireIn(Widths& w, int i, int width, const Location& where, const std::string& port,
               const std::string& reason, bool set) {
  const int have = w.in(i);
  if (have >= 0 && have != width)
    widthError(where, "input '" + port + "' is fed a signal of width " + std::to_string(have) +
                          " but needs width " + std::to_string(width) + ": " + reason);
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
                          out_port + "' has width " + std::to_string(wo) +
                          "; they must be equal");
  if (wi >= 0) w.setOut(out, wi);
  if (wo >= 0) w.setIn(in, wo);
}

ParamSpec param(std::string name, ParamKind kind, nlohmann::json default_value, std::string unit,
                std::string doc, std::vector<std::string> choices) {
  ParamSpec s;
  s.name = std::move(name);
  s.kind = kind;
  s.default_value = std::move(default_value);
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  s.choices = std::move(choices);
  return s;
}

}  // namespace superblock::stdblocks
