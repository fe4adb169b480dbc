#include "aero_util.hpp"

#include <cstdio>

namespace superblock::aero {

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

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void requireIn(Widths& w, int i, int width, const Location& where, const std::string& port,
               const std::string& reason) {
  const int have = w.in(i);
  if (have >= 0 && have != width)
    throw Error(ErrorCode::Width, where,
                "input '" + port + "' is fed a signal of width " + std::to_string(have) +
                    " but needs width " + std::to_string(width) + ": " + reason);
  w.setIn(i, width);
}

nlohmann::json perElement(const Eigen::VectorXd& v) {
  if (v.size() == 1) return v(0);
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

}  // namespace superblock::aero
