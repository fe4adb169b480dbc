#include "expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <numbers>
#include <vector>

#include <muParser.h>

namespace superblock::detail {

namespace {

// Storage for names muparser does not know: the factory hands out a slot and records the name, so
// that an unknown name becomes our own UnknownVariable error instead of a bare parse error.
struct UnknownNames {
  std::vector<std::string> names;
  std::deque<double> slots;
};

double* recordUnknown(const char* name, void* user) {
  auto* u = static_cast<UnknownNames*>(user);
  u->names.emplace_back(name);
  u->slots.push_back(0.0);
  return &u->slots.back();
}

void defineConstants(mu::Parser& p, const Scope& scope) {
  if (!scope.count("pi")) p.DefineConst("pi", std::numbers::pi);
  if (!scope.count("e")) p.DefineConst("e", std::numbers::e);
}

std::string shapeOf(const Variable& v) {
  if (v.is_string) return "a string variable";
  if (v.number.cols() == 1) return "a " + std::to_string(v.number.rows()) + "-vector";
  return "a " + std::to_string(v.number.rows()) + "x" + std::to_string(v.number.cols()) + " matrix";
}

std::string parserMessage(const mu::ParserError& e) {
  std::string msg = e.GetMsg();
  if (e.GetPos() >= 0 && msg.find("position") == std::string::npos)
    msg += " at position " + std::to_string(e.GetPos());
  return msg;
}

}  // namespace

double evaluateExpression(const std::string& text, const Scope& scope, const Location& where) {
  mu::Parser parser;
  std::vector<double> values;
  values.reserve(scope.size());  // DefineVar keeps pointers: no reallocation below
  for (const auto& [name, var] : scope) {
    if (var.is_string || var.number.size() != 1) continue;
    values.push_back(var.number(0, 0));
    parser.DefineVar(name, &values.back());
  }
  defineConstants(parser, scope);
  UnknownNames unknown;
  parser.SetVarFactory(recordUnknown, &unknown);

  double result = 0.0;
  std::optional<mu::ParserError> parse_error;
  try {
    parser.SetExpr(text);
    result = parser.Eval();
  } catch (const mu::ParserError& e) {
    parse_error = e;
  }

  const std::string quoted = "'" + text + "'";
  if (!unknown.names.empty()) {
    const std::string& name = unknown.names.front();
    if (auto it = scope.find(name); it != scope.end())
      throw Error(ErrorCode::Expression, where,
                  "expression " + quoted + " uses '" + name + "', which is " + shapeOf(it->second) +
                      "; only scalar variables can appear in an expression (a vector or matrix "
                      "variable may be given alone as a whole parameter value)");
    // muparser reads a literal that overflows a double ("1e400") as a name.
    char* end = nullptr;
    std::strtod(name.c_str(), &end);
    if (!name.empty() && (std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '.') &&
        end == name.c_str() + name.size())
      throw Error(ErrorCode::ParamValue, where,
                  "number " + name + " in expression " + quoted +
                      " is out of the range of a double (|x| < 1.8e308); expected a finite number");
    std::vector<std::string> candidates;
    for (const auto& [n, v] : scope) candidates.push_back(n);
    for (const auto& [n, c] : parser.GetConst())
      if (n.rfind('_', 0) != 0) candidates.push_back(n);  // not muparser's _pi, _e
    for (const auto& [n, f] : parser.GetFunDef()) candidates.push_back(n);
    throw Error(ErrorCode::UnknownVariable, where,
                "unknown variable '" + name + "' in expression " + quoted +
                    didYouMean(name, candidates));
  }
  if (parse_error)
    throw Error(ErrorCode::Expression, where,
                "cannot parse expression " + quoted + ": " + parserMessage(*parse_error));
  if (parser.GetNumResults() != 1)
    throw Error(ErrorCode::Expression, where,
                "expression " + quoted + " gives " + std::to_string(parser.GetNumResults()) +
                    " comma-separated values; expected one");
  if (!std::isfinite(result))
    throw Error(ErrorCode::ParamValue, where,
                "expression " + quoted + " evaluates to " + std::to_string(result) +
                    "; expected a finite number");
  return result;
}

std::set<std::string> expressionNames(const std::string& text) {
  mu::Parser parser;  // no constants: a variable named pi or e must count as a dependency
  UnknownNames unknown;
  parser.SetVarFactory(recordUnknown, &unknown);
  try {
    parser.SetExpr(text);
    (void)parser.GetUsedVar();
  } catch (const mu::ParserError&) {
    // Reported when the expression is evaluated.
  }
  return {unknown.names.begin(), unknown.names.end()};
}

bool isIdentifier(const std::string& s, bool allow_dash) {
  if (s.empty()) return false;
  auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !(c >= '0' && c <= '9') && !(allow_dash && c == '-')) return false;
  return true;
}

bool isExpressionName(const std::string& name) {
  // muparser throws (a mu::ParserError, not a std::exception) on longer names in DefineVar.
  if (!isIdentifier(name) || name.size() > static_cast<std::size_t>(mu::MaxLenIdentifier)) return false;
  static const mu::Parser reference;
  return reference.GetFunDef().count(name) == 0;
}

}  // namespace superblock::detail
