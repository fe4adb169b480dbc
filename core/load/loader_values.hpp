// Evaluation of values written in a diagram: numbers, expressions, arrays, parameters of every
// ParamKind, sample times; and their evaluated JSON form for DiagramNode::resolved.
// Internal to the loader.
#pragma once

#include <filesystem>
#include <set>
#include <string>

#include <Eigen/Dense>

#include "load/loader_json.hpp"
#include "superblock/host/diagram.hpp"
#include "superblock/sdk/params.hpp"
#include "superblock/sdk/sample_time.hpp"

namespace superblock::detail {

// `where` with its JSON pointer replaced.
inline Location at(const Location& where, const std::string& pointer) {
  Location l = where;
  l.pointer = pointer;
  return l;
}

// The variables visible in one diagram.
struct Env {
  Scope vars;
  std::set<std::string> flat;  // numeric variables written as a flat array (a row as a Matrix)
};

// A numeric value as written: a scalar, a flat array, or an array of rows.
struct Numeric {
  enum class Shape { Scalar, Flat, Rows };
  Shape shape = Shape::Scalar;
  Eigen::MatrixXd m;  // Flat: n x 1
};

// `where` locates `value`; `what` names it in messages ("parameter 'K' of Gain", "variable 'wn'").
// A string is an expression, or the bare name of a vector/matrix variable.
Numeric evalNumeric(const Json& value, const Env& env, const Location& where,
                    const std::string& what);
// A number or scalar expression.
double evalScalar(const Json& value, const Env& env, const Location& where,
                  const std::string& what);

// `dir` resolves relative Path literals (the directory of the file that wrote them).
ParamValue evalParam(const ParamSpec& spec, const std::string& block_type, const Json& value,
                     const Env& env, const std::filesystem::path& dir, const Location& where,
                     bool given);

// A string that may name a string variable: the text and the directory it is relative to.
struct Text {
  std::string text;
  std::filesystem::path base_dir;
};
Text evalText(const Json& value, const Env& env, const std::filesystem::path& dir,
              const Location& where, const std::string& what);
// `base / text`, normalised, unless text is absolute.
std::string resolvePath(const Text& t);

// number/expression > 0, "continuous", "constant", or [period, offset].
SampleTime evalSampleTime(const Json& value, const Env& env, const Location& where);

Json matrixJson(const Eigen::MatrixXd& m, bool flat);
Json paramJson(const ParamValue& v);
Json variableJson(const Variable& v, bool flat);
Json sampleTimeJson(const SampleTime& st);

// Shortest round-trip-ish text of a number for messages ("0.015", "1e-09").
std::string formatNumber(double x);

// "a 3-vector", "a 2x3 matrix", "a scalar".
std::string shapeText(const Eigen::MatrixXd& m, bool flat);

}  // namespace superblock::detail
