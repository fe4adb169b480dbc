#include "load/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <numbers>
#include <vector>

#include <muParser.h>

namespace superblock::detail {

namespace {

// Names are resolved as muparser meets them (its variable factory), so an expression costs only
// the names it uses, and an unknown name becomes our own UnknownVariable error instead of a bare
// parse error. `unknown` collects the names that are not scalars of the scope.
struct Names {
  const Scope* scope = nullptr;  // null: collect every name (expressionNames)
  std::vector<std::string> unknown;
  std::deque<double> slots;      // muparser keeps the factory's pointers: a deque never moves them
};

double* resolveName(const char* name, void* user) {
  auto* n = static_cast<Names*>(user);
  double value = 0.0;
  bool known = false;
  if (n->scope) {
    if (auto it = n->scope->find(name); it != n->scope->end()) {
      known = !it->second.is_string && it->second.number.size() == 1;
      if (known) value = it->second.number(0, 0);
    } else if (std::strcmp(name, "pi") == 0 || std::strcmp(name, "e") == 0) {
      known = true;  // a variable of the scope may shadow them
      value = name[0] == 'p' ? std::numbers::pi : std::numbers::e;
    }
  }
  if (!known) n->unknown.emplace_back(name);
  n->slots.push_back(value);
  return &n->slots.back();
}

// One parser per thread, reused: constructing a mu::Parser (its function and operator tables) cost
// more than parsing and evaluating a typical parameter expression.
mu::Parser& threadParser(Names& names) {
  thread_local mu::Parser parser;
  parser.ClearVar();
  parser.SetVarFactory(resolveName, &names);
  return parser;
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
  Names names;
  names.scope = &scope;
  mu::Parser& parser = threadParser(names);
  double result = 0.0;
  std::optional<mu::ParserError> parse_error;
  try {
    parser.SetExpr(text);
    result = parser.Eval();
  } catch (const mu::ParserError& e) {
    parse_error = e;
  }

  const std::string quoted = "'" + text + "'";
  if (!names.unknown.empty()) {
    const std::string name = names.unknown.front();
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
    for (const char* c : {"pi", "e"})
      if (!scope.count(c)) candidates.emplace_back(c);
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
  Names names;  // no scope: every name, pi and e included, counts as a dependency
  mu::Parser& parser = threadParser(names);
  try {
    parser.SetExpr(text);
    (void)parser.GetUsedVar();
  } catch (const mu::ParserError&) {
    // Reported when the expression is evaluated.
  }
  return {names.unknown.begin(), names.unknown.end()};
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
