#include "load/units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "load/expression.hpp"

namespace superblock::units {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFoot = 0.3048, kPound = 0.45359237, kStandardGravity = 9.80665, kNauticalMile = 1852.0;

constexpr Dimension dim(int length, int mass, int time, int angle = 0) {
  return {length, mass, time, 0, 0, 0, 0, angle};
}

struct Named {
  std::string_view symbol;
  double factor;
  Dimension dimension;
  bool prefixes;  // takes the SI prefixes below
};

// The units a diagram or block may name (docs/format.md lists them). Exact symbols win over a prefix
// reading: "min" is a minute, "cd" a candela, "kn" a knot.
const std::vector<Named>& table() {
  static const std::vector<Named> t = {
      {"m", 1.0, dim(1, 0, 0), true},
      {"g", 1e-3, dim(0, 1, 0), true},
      {"s", 1.0, dim(0, 0, 1), true},
      {"A", 1.0, {0, 0, 0, 1, 0, 0, 0, 0}, true},
      {"K", 1.0, {0, 0, 0, 0, 1, 0, 0, 0}, true},
      {"mol", 1.0, {0, 0, 0, 0, 0, 1, 0, 0}, true},
      {"cd", 1.0, {0, 0, 0, 0, 0, 0, 1, 0}, true},
      {"rad", 1.0, dim(0, 0, 0, 1), true},
      {"deg", kPi / 180.0, dim(0, 0, 0, 1), false},
      {"rev", 2.0 * kPi, dim(0, 0, 0, 1), false},
      {"cycle", 2.0 * kPi, dim(0, 0, 0, 1), false},
      {"min", 60.0, dim(0, 0, 1), false},
      {"h", 3600.0, dim(0, 0, 1), false},
      {"Hz", 2.0 * kPi, dim(0, 0, -1, 1), true},  // cycle/s
      {"N", 1.0, dim(1, 1, -2), true},
      {"Pa", 1.0, dim(-1, 1, -2), true},
      {"J", 1.0, dim(2, 1, -2), true},
      {"W", 1.0, dim(2, 1, -3), true},
      {"ft", kFoot, dim(1, 0, 0), false},
      {"nmi", kNauticalMile, dim(1, 0, 0), false},
      {"kn", kNauticalMile / 3600.0, dim(1, 0, -1), false},
      {"lb", kPound, dim(0, 1, 0), false},
      {"lbf", kPound * kStandardGravity, dim(1, 1, -2), false},
      {"slug", kPound * kStandardGravity / kFoot, dim(0, 1, 0), false},
      {"g0", kStandardGravity, dim(1, 0, -2), false},
      {"samples", 1.0, {}, false},
      {"%", 0.01, {}, false},
  };
  return t;
}

struct Prefix {
  std::string_view symbol;
  double factor;
};
const std::vector<Prefix>& prefixes() {
  static const std::vector<Prefix> p = {{"n", 1e-9}, {"u", 1e-6}, {"\xC2\xB5", 1e-6}, {"m", 1e-3},
                                        {"c", 1e-2}, {"k", 1e3},  {"M", 1e6},          {"G", 1e9}};
  return p;
}

const char* const kDimensionNames[kDimensions] = {"length", "mass",   "time",  "current", "temperature",
                                                  "amount", "luminous intensity", "angle"};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

Unit times(Unit a, const Unit& b, int sign) {
  a.factor *= sign > 0 ? b.factor : 1.0 / b.factor;
  for (std::size_t i = 0; i < kDimensions; ++i) a.dimension[i] += sign * b.dimension[i];
  return a;
}

std::string knownUnits() {
  std::string named, prefixed, pre;
  for (const auto& n : table()) {
    named += (named.empty() ? "" : ", ") + std::string(n.symbol);
    if (n.prefixes) prefixed += (prefixed.empty() ? "" : ", ") + std::string(n.symbol);
  }
  for (const auto& p : prefixes()) pre += (pre.empty() ? "" : ", ") + std::string(p.symbol);
  return "known units: " + named + ", and - or 1 (dimensionless); SI prefixes " + pre + " on " + prefixed;
}

// Recursive descent over one element: products and quotients (left to right) of symbols, "1" and
// parenthesised groups, each with an optional integer power ("m/s^2", "kg*m^2", "s^-1").
class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  // Sets `error` (the unit returned is then meaningless) when the text is not one unit.
  Unit element(std::string& error) {
    Unit u = product();
    space();
    if (error_.empty() && i_ < s_.size())
      fail(atomChar(i_) ? "expected '*' or '/' before '" + std::string(s_.substr(i_)) + "'"
                        : "unexpected '" + std::string(1, s_[i_]) + "'");
    error = error_;
    return u;
  }

 private:
  void fail(const std::string& message) {
    if (error_.empty()) error_ = message;
    i_ = s_.size();
  }
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool atomChar(std::size_t k) const {
    const auto c = static_cast<unsigned char>(s_[k]);
    return std::isalnum(c) || c >= 0x80;
  }

  Unit product() {
    Unit u = power();
    while (error_.empty()) {
      space();
      if (i_ >= s_.size() || (s_[i_] != '*' && s_[i_] != '/')) break;
      const int sign = s_[i_++] == '*' ? 1 : -1;
      u = times(u, power(), sign);
    }
    return u;
  }

  Unit power() {
    Unit u = primary();
    space();
    if (!error_.empty() || i_ >= s_.size() || s_[i_] != '^') return u;
    ++i_;
    space();
    const bool negative = i_ < s_.size() && s_[i_] == '-';
    if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) ++i_;
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (i_ == start || i_ - start > 2 || (i_ < s_.size() && s_[i_] == '.')) {
      fail("expected an integer power (at most 99) after '^'");
      return u;
    }
    const int n = std::stoi(std::string(s_.substr(start, i_ - start))) * (negative ? -1 : 1);
    Unit out;
    for (int k = 0; k < std::abs(n); ++k) out = times(out, u, n > 0 ? 1 : -1);
    return out;
  }

  Unit primary() {
    const char op = i_ > 0 ? s_[i_ - 1] : '\0';  // the '*', '/' or '(' before this operand, if any
    space();
    const char c = i_ < s_.size() ? s_[i_] : '\0';
    if (c == '(') {
      ++i_;
      Unit u = product();
      space();
      if (i_ >= s_.size() || s_[i_] != ')')
        fail("missing ')'");
      else
        ++i_;
      return u;
    }
    if (c == '%') {
      ++i_;
      return symbol("%");
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) ++i_;
      if (s_.substr(start, i_ - start) != "1") fail("a number other than 1 is not a unit");
      return {};
    }
    if (c != '\0' && atomChar(i_)) {
      const std::size_t start = i_;
      while (i_ < s_.size() && atomChar(i_)) ++i_;
      return symbol(s_.substr(start, i_ - start));
    }
    fail(op != '\0' ? "expected a unit after '" + std::string(1, op) + "'"
                    : "unexpected '" + std::string(1, c) + "'");
    return {};
  }

  Unit symbol(std::string_view name) {
    for (const auto& n : table())
      if (n.symbol == name) return {n.factor, n.dimension};
    for (const auto& p : prefixes()) {
      if (name.size() <= p.symbol.size() || name.substr(0, p.symbol.size()) != p.symbol) continue;
      for (const auto& n : table())
        if (n.prefixes && n.symbol == name.substr(p.symbol.size())) return {p.factor * n.factor, n.dimension};
    }
    std::vector<std::string> candidates;
    for (const auto& n : table()) candidates.emplace_back(n.symbol);
    for (const auto& n : table())
      if (n.prefixes)
        for (const auto& p : prefixes()) candidates.push_back(std::string(p.symbol) + std::string(n.symbol));
    const std::string near = didYouMean(std::string(name), candidates);
    fail("unknown unit '" + std::string(name) + "'" + (near.empty() ? " (" + knownUnits() + ")" : near));
    return {};
  }

  std::string_view s_;
  std::size_t i_ = 0;
  std::string error_;
};

bool sameUnit(const Unit& a, const Unit& b) {
  return a.dimension == b.dimension && std::abs(a.factor - b.factor) <= 1e-12 * std::max(a.factor, b.factor);
}

// p/q with q <= 3600 within 1e-10 of x, relatively; q = 0 when there is none.
std::pair<long long, long long> rational(double x) {
  for (long long q = 1; q <= 3600; ++q) {
    const double p = std::round(x * static_cast<double>(q));
    if (p >= 1.0 && p < 1e9 && std::abs(p / static_cast<double>(q) - x) <= 1e-10 * x)
      return {static_cast<long long>(p), q};
  }
  return {0, 0};
}

std::string number(double x, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace

Units parse(const std::string& text, const Location& where, const std::string& owner, ErrorCode code) {
  Units out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string element = trim(std::string_view(text).substr(start, comma == std::string::npos ? std::string::npos
                                                                                                   : comma - start));
    std::string error;
    Unit u;
    if (element.empty()) {
      if (comma != std::string::npos || start > 0) error = "an empty element in a list of units";
    } else if (element != "-") {
      u = Parser(element).element(error);
    }
    if (!error.empty()) throw Error(code, where, "unit \"" + text + "\" of " + owner + ": " + error);
    out.text.push_back(element);
    out.unit.push_back(u);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string dimensionText(const Dimension& d) {
  std::string num, den;
  std::size_t den_terms = 0;
  for (std::size_t i = 0; i < kDimensions; ++i) {
    if (d[i] == 0) continue;
    std::string& side = d[i] > 0 ? num : den;
    side += (side.empty() ? "" : "*") + std::string(kDimensionNames[i]) +
            (std::abs(d[i]) == 1 ? "" : "^" + std::to_string(std::abs(d[i])));
    if (d[i] < 0) ++den_terms;
  }
  if (num.empty() && den.empty()) return "dimensionless";
  if (den.empty()) return num;
  return (num.empty() ? "1" : num) + "/" + (den_terms > 1 ? "(" + den + ")" : den);
}

std::string factorText(double factor) {
  const double decade = std::round(std::log10(factor));
  if (std::abs(factor / std::pow(10.0, decade) - 1.0) <= 1e-12 && std::abs(decade) >= 3)
    return "1e" + number(decade, 3);
  // A short decimal reads best ("0.3048", "60", "0.01"); then a ratio, possibly with pi ("1/360", "2*pi").
  if (std::abs(std::stod(number(factor, 6)) - factor) <= 1e-12 * factor) return number(factor, 6);
  for (int k : {0, 1, -1, 2, -2}) {
    const auto [p, q] = rational(factor / std::pow(kPi, k));
    if (q == 0) continue;
    const std::string pi = std::abs(k) == 2 ? "pi^2" : "pi";
    std::string num = p == 1 ? "" : std::to_string(p), den = q == 1 ? "" : std::to_string(q);
    if (k > 0) num += (num.empty() ? "" : "*") + pi;
    if (k < 0) den += (den.empty() ? "" : "*") + pi;
    if (num.empty()) num = "1";
    if (den.empty()) return num;
    return num + "/" + (den.find('*') != std::string::npos ? "(" + den + ")" : den);
  }
  return number(factor, 12);
}

Comparison compare(const Units& source, const Units& target) {
  const std::size_t ns = source.unit.size(), nt = target.unit.size();
  Comparison out;
  if (ns != nt && ns != 1 && nt != 1) {
    out.result = Comparison::Result::Count;
    return out;
  }
  for (std::size_t i = 0; i < std::max(ns, nt); ++i) {
    const Unit& s = source.unit[ns == 1 ? 0 : i];
    const Unit& t = target.unit[nt == 1 ? 0 : i];
    if (s.dimension != t.dimension) return {Comparison::Result::Mismatch, i, 1.0};
    if (out.result == Comparison::Result::Same && !sameUnit(s, t))
      out = {Comparison::Result::Convert, i, s.factor / t.factor};
  }
  return out;
}

void check(const std::string& source, const std::string& source_name, const std::string& target,
           const std::string& target_name, const Location& where) {
  if (trim(source).empty() || trim(target).empty()) return;
  const Units s = parse(source, where, source_name);
  const Units t = parse(target, where, target_name + " (as its block type declares it)", ErrorCode::Plugin);
  const Comparison c = compare(s, t);
  const bool lists = s.unit.size() > 1 || t.unit.size() > 1;
  const std::string head = source_name + " is in " + trim(source) + " but " + target_name + " is in " + trim(target);
  const auto text = [&](const Units& u) { return u.text[u.unit.size() == 1 ? 0 : c.element]; };
  const auto dims = [&](const Units& u) { return dimensionText(u.unit[u.unit.size() == 1 ? 0 : c.element].dimension); };
  std::string message;
  switch (c.result) {
    case Comparison::Result::Same: return;
    case Comparison::Result::Count:
      message = source_name + " is in " + trim(source) + " (" + std::to_string(s.unit.size()) + " units) but " +
                target_name + " is in " + trim(target) + " (" + std::to_string(t.unit.size()) +
                " units): give one unit for all elements, or one per element";
      break;
    case Comparison::Result::Convert:
      message = head + ": " +
                (lists ? "element " + std::to_string(c.element) + " is in " + text(s) + " where " + text(t) +
                             " is expected: multiply it by "
                       : std::string("multiply by ")) +
                factorText(c.factor) + ", or declare " + source_name + " in " + trim(target);
      break;
    case Comparison::Result::Mismatch:
      message = lists ? head + ": element " + std::to_string(c.element) + " is in " + text(s) + " (" + dims(s) +
                            ") where " + text(t) + " (" + dims(t) + ") is expected"
                      : source_name + " is in " + trim(source) + " (" + dims(s) + ") but " + target_name +
                            " is in " + trim(target) + " (" + dims(t) + "): the dimensions differ";
      break;
  }
  throw Error(ErrorCode::ParamValue, where, message);
}

void checkBareName(const nlohmann::ordered_json& value, const Scope& scope, const std::string& target,
                   const std::string& target_name, const Location& where) {
  if (target.empty() || !value.is_string()) return;
  const std::string name = trim(value.get_ref<const std::string&>());
  if (!detail::isIdentifier(name)) return;
  const auto it = scope.find(name);
  if (it != scope.end()) check(it->second.unit, name, target, target_name, where);
}

}  // namespace superblock::units
