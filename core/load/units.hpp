// Units of measure as written in diagrams and block parameter declarations ("s", "rad/s", "deg, deg/s"):
// parsed into a factor to SI and a dimension, and compared, so that a value declared in one unit is not
// silently used where another is declared (docs/format.md, "Units"). Internal to the loader.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "superblock/host/diagram.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::units {

// Exponents of length, mass, time, current, temperature, amount, luminous intensity and angle (rad):
// the SI base dimensions plus angle, so that rad/s and Hz (cycle/s) are told apart from 1/s.
constexpr std::size_t kDimensions = 8;
using Dimension = std::array<int, kDimensions>;

// A value v in this unit is factor * v in SI units (rad for angles).
struct Unit {
  double factor = 1.0;
  Dimension dimension{};
};

// A unit string: one unit, or one per element ("s, s, -, -"), split at commas.
struct Units {
  std::vector<std::string> text;  // each element as written, trimmed
  std::vector<Unit> unit;
};

// Parses `text`; "", "-", "1", "%" and "samples" are dimensionless. A string that is not a unit throws
// Error(code, where, "unit \"TEXT\" of OWNER: ...") naming the unknown part and the known units near it.
Units parse(const std::string& text, const Location& where, const std::string& owner,
            ErrorCode code = ErrorCode::ParamValue);

// "angle/time", "1/time", "length*mass/time^2", "dimensionless".
std::string dimensionText(const Dimension& d);
// A conversion factor in words: "1e-3", "60", "2*pi", "180/pi", "1/(2*pi)", "0.3048".
std::string factorText(double factor);

// How a value in `source` may be used where `target` is declared. A single unit stands for every
// element of a list; two lists are compared element by element.
struct Comparison {
  enum class Result { Same, Convert, Mismatch, Count };
  Result result = Result::Same;
  std::size_t element = 0;  // Convert, Mismatch: the (first) element that differs
  double factor = 1.0;      // Convert: the value in the target unit is factor * the value in the source
};
Comparison compare(const Units& source, const Units& target);

// Throws Error(ParamValue, where, ...) unless a value of `source_name` in `source` may be used as
// `target_name` in `target`: the message names both units, and the conversion factor, or both
// dimensions. Either unit empty (not declared): nothing to check. A `target` that does not parse is
// the declaring plugin's error (ErrorCode::Plugin).
void check(const std::string& source, const std::string& source_name, const std::string& target,
           const std::string& target_name, const Location& where);

// `value` is used as `target_name`, declared in `target`: when it is the bare name of a variable of
// `scope` that declares a unit, check() the two. Numbers, compound expressions ("2*pi*f": units are
// not inferred) and variables without a unit are not checked.
void checkBareName(const nlohmann::ordered_json& value, const Scope& scope, const std::string& target,
                   const std::string& target_name, const Location& where);

}  // namespace superblock::units
