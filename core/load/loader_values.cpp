#include "load/loader_values.hpp"

#include <cmath>
#include <cstdio>

#include "load/expression.hpp"

namespace superblock::detail {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

double checkedNumber(const Json& value, const Location& where, const std::string& what) {
  const double x = value.get<double>();
  if (!std::isfinite(x))
    throw Error(ErrorCode::ParamValue, where, what + " is not a finite number");
  return x;
}

// An array element or a scalar: a number or a scalar expression.
double elementScalar(const Json& value, const Env& env, const Location& where,
                     const std::string& what) {
  if (value.is_number()) return checkedNumber(value, where, what);
  if (value.is_string()) return evaluateExpression(value.get<std::string>(), env.vars, where);
  throw Error(ErrorCode::ParamKind, where,
              what + ": expected a number or an expression string, got " + jsonTypeName(value));
}

}  // namespace

std::string formatNumber(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

std::string shapeText(const Eigen::MatrixXd& m, bool flat) {
  if (flat || (m.cols() == 1 && m.rows() != 1)) return "a " + std::to_string(m.rows()) + "-vector";
  if (m.size() == 1) return "a scalar";
  return "a " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + " matrix";
}

Numeric evalNumeric(const Json& value, const Env& env, const Location& where,
                    const std::string& what) {
  Numeric out;
  if (value.is_number()) {
    out.m = Eigen::MatrixXd::Constant(1, 1, checkedNumber(value, where, what));
    return out;
  }
  if (value.is_string()) {
    const std::string text = trim(value.get<std::string>());
    // A bare name may stand for a whole vector or matrix variable.
    if (isIdentifier(text)) {
      auto it = env.vars.find(text);
      if (it != env.vars.end() && it->second.is_string)
        throw Error(ErrorCode::ParamKind, where,
                    what + ": '" + text + "' is a string variable; expected a number");
      if (it != env.vars.end() && it->second.number.size() != 1) {
        out.m = it->second.number;
        out.shape = env.flat.count(text) ? Numeric::Shape::Flat : Numeric::Shape::Rows;
        return out;
      }
    }
    out.m = Eigen::MatrixXd::Constant(1, 1, evaluateExpression(value.get<std::string>(), env.vars, where));
    return out;
  }
  if (!value.is_array())
    throw Error(ErrorCode::ParamKind, where,
                what + ": expected a number, an expression string or an array, got " +
                    jsonTypeName(value));

  const std::size_t n = value.size();
  std::size_t arrays = 0;
  for (const auto& el : value) arrays += el.is_array() ? 1 : 0;
  if (arrays == 0) {
    out.shape = Numeric::Shape::Flat;
    out.m.resize(static_cast<Eigen::Index>(n), 1);
    for (std::size_t i = 0; i < n; ++i)
      out.m(static_cast<Eigen::Index>(i), 0) = elementScalar(
          value[i], env, at(where, childPointer(where.pointer, i)), what + " element " + std::to_string(i));
    return out;
  }
  if (arrays != n) {
    std::size_t first_scalar = 0;
    while (value[first_scalar].is_array()) ++first_scalar;
    throw Error(ErrorCode::ParamKind, at(where, childPointer(where.pointer, first_scalar)),
                what + ": mixes numbers and rows; expected either a flat array (a vector) or an "
                       "array of equal-length rows (a matrix)");
  }
  out.shape = Numeric::Shape::Rows;
  const std::size_t cols = value[0].size();
  out.m.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(cols));
  for (std::size_t r = 0; r < n; ++r) {
    const Json& row = value[r];
    const Location row_where = at(where, childPointer(where.pointer, r));
    if (row.size() != cols)
      throw Error(ErrorCode::ParamKind, row_where,
                  what + ": row " + std::to_string(r) + " has " + std::to_string(row.size()) +
                      " elements but row 0 has " + std::to_string(cols) +
                      "; expected rows of equal length");
    for (std::size_t c = 0; c < cols; ++c)
      out.m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          elementScalar(row[c], env, at(row_where, childPointer(row_where.pointer, c)),
                        what + " row " + std::to_string(r) + " element " + std::to_string(c));
  }
  return out;
}

double evalScalar(const Json& value, const Env& env, const Location& where,
                  const std::string& what) {
  const Numeric n = evalNumeric(value, env, where, what);
  if (n.shape != Numeric::Shape::Scalar)
    throw Error(ErrorCode::ParamKind, where,
                what + ": expected a scalar, got " +
                    shapeText(n.m, n.shape == Numeric::Shape::Flat));
  return n.m(0, 0);
}

Text evalText(const Json& value, const Env& env, const std::filesystem::path& dir,
              const Location& where, const std::string& what) {
  if (!value.is_string())
    throw Error(ErrorCode::ParamKind, where, what + ": expected a string, got " + jsonTypeName(value));
  const std::string text = value.get<std::string>();
  if (auto it = env.vars.find(text); it != env.vars.end() && it->second.is_string)
    return {it->second.text, it->second.base_dir};
  return {text, dir};
}

std::string resolvePath(const Text& t) {
  const std::filesystem::path p(t.text);
  if (p.is_absolute() || t.base_dir.empty()) return p.lexically_normal().string();
  return (t.base_dir / p).lexically_normal().string();
}

ParamValue evalParam(const ParamSpec& spec, const std::string& block_type, const Json& value,
                     const Env& env, const std::filesystem::path& dir, const Location& where,
                     bool given) {
  ParamValue out;
  out.kind = spec.kind;
  out.given = given;
  out.where = where;
  const std::string what = "parameter '" + spec.name + "' of " + block_type;
  const auto kindError = [&](const std::string& expected, const std::string& got) {
    throw Error(ErrorCode::ParamKind, where, what + " must be " + expected + ", got " + got);
  };

  switch (spec.kind) {
    case ParamKind::Scalar:
    case ParamKind::Integer:
    case ParamKind::Boolean: {
      double x = 0.0;
      if (value.is_boolean()) {
        if (spec.kind != ParamKind::Boolean) kindError("a number or expression", "a boolean");
        x = value.get<bool>() ? 1.0 : 0.0;
      } else {
        const Numeric n = evalNumeric(value, env, where, what);
        if (n.shape != Numeric::Shape::Scalar)
          kindError(spec.kind == ParamKind::Integer ? "an integer"
                    : std::string("a ") + toString(spec.kind),
                    shapeText(n.m, n.shape == Numeric::Shape::Flat));
        x = n.m(0, 0);
      }
      if (spec.kind == ParamKind::Integer && (x != std::floor(x) || std::abs(x) > 9.0e15)) {
        kindError("an integer", formatNumber(x));
      }
      if (spec.kind == ParamKind::Boolean) x = (x != 0.0) ? 1.0 : 0.0;
      out.number = Eigen::MatrixXd::Constant(1, 1, x);
      return out;
    }
    case ParamKind::Vector: {
      const Numeric n = evalNumeric(value, env, where, what);
      if (n.shape == Numeric::Shape::Rows && n.m.rows() != 1 && n.m.cols() != 1)
        kindError("a vector (a flat array, or a matrix with one row or one column)",
                  shapeText(n.m, false));
      out.number = n.m.reshaped(n.m.size(), 1);
      return out;
    }
    case ParamKind::Matrix: {
      const Numeric n = evalNumeric(value, env, where, what);
      if (n.shape == Numeric::Shape::Flat)  // a flat array is one row
        out.number = n.m.size() == 0 ? Eigen::MatrixXd(0, 0) : Eigen::MatrixXd(n.m.transpose());
      else
        out.number = n.m;
      return out;
    }
    case ParamKind::String: {
      const Text t = evalText(value, env, dir, where, what);
      out.text = t.text;
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), t.text) == spec.choices.end()) {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "'" : ", '") + c + "'";
        throw Error(ErrorCode::ParamValue, where,
                    what + " must be one of " + list + ", got '" + t.text + "'" +
                        didYouMean(t.text, spec.choices));
      }
      return out;
    }
    case ParamKind::Path: {
      const Text t = evalText(value, env, dir, where, what);
      // Empty means "no file" (an optional Path); the block decides whether that is allowed.
      out.text = t.text.empty() ? std::string() : resolvePath(t);
      // /dev/zero or a FIFO would be read forever: only regular files (or a missing one, which
      // the block reports) reach the block.
      if (!out.text.empty())
        if (const std::string why = whyNotDataFile(out.text, kMaxDataFileBytes); !why.empty())
          throw Error(ErrorCode::ParamValue, where, what + " names '" + out.text + "', which " + why +
                                                         "; expected a data file");
      return out;
    }
    case ParamKind::Expressions: {
      // The numeric scalar variables in scope, as fields (Scalar values), for the block to bind.
      for (const auto& [name, var] : env.vars)
        if (!var.is_string && var.number.size() == 1) {
          ParamValue scalar;
          scalar.number = var.number;
          scalar.unit = var.unit;
          scalar.where = var.where;
          out.fields.emplace_back(name, std::move(scalar));
        }
      if (value.is_string()) {
        out.texts.push_back(value.get<std::string>());
        return out;
      }
      if (!value.is_array()) kindError("an expression (a string) or an array of them", jsonTypeName(value));
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_string())
          throw Error(ErrorCode::ParamKind, Location{where.file, where.pointer + "/" + std::to_string(i), where.block_path, -1.0},
                      what + "[" + std::to_string(i) + "] must be an expression (a string), got " + jsonTypeName(value[i]));
        out.texts.push_back(value[i].get<std::string>());
      }
      return out;
    }
    case ParamKind::Vectors: {
      if (!value.is_array()) kindError("an array of vectors", jsonTypeName(value));
      bool flat = true;
      for (const auto& el : value) flat = flat && !el.is_array();
      if (flat && !value.empty()) {  // one vector
        const Numeric n = evalNumeric(value, env, where, what);
        out.vectors.push_back(n.m.reshaped(n.m.size(), 1));
        return out;
      }
      for (std::size_t i = 0; i < value.size(); ++i) {
        const Location el = at(where, childPointer(where.pointer, i));
        const std::string item = spec.name + "[" + std::to_string(i) + "]";
        const Numeric n = evalNumeric(value[i], env, el, what + ", " + item);
        if (n.shape == Numeric::Shape::Rows && n.m.rows() != 1 && n.m.cols() != 1)
          throw Error(ErrorCode::ParamKind, el, what + ": " + item + " must be a vector, got " + shapeText(n.m, false));
        out.vectors.push_back(n.m.reshaped(n.m.size(), 1));
      }
      return out;
    }
    case ParamKind::Object: {
      if (!value.is_object()) kindError("an object of named values", jsonTypeName(value));
      for (const auto& [key, field] : value.items()) {
        Location at = where;
        at.pointer += (nlohmann::json::json_pointer() / key).to_string();
        ParamSpec fs;
        fs.name = spec.name + "." + key;
        if (field.is_boolean()) fs.kind = ParamKind::Boolean;
        else if (field.is_array()) fs.kind = ParamKind::Matrix;
        else if (field.is_object()) {
          if (field.size() != 1 || !field.contains("text") || !field["text"].is_string())
            throw Error(ErrorCode::ParamKind, at, what + ": '" + key + "' must be a number, expression, boolean, array or {\"text\": string}");
          ParamValue text;
          text.kind = ParamKind::String;
          text.text = field["text"].get<std::string>();
          text.given = given;
          text.where = at;
          out.fields.emplace_back(key, std::move(text));
          continue;
        }
        out.fields.emplace_back(key, evalParam(fs, block_type, field, env, dir, at, given));
      }
      return out;
    }
  }
  throw Error(ErrorCode::Internal, where, what + " has an unknown kind");
}

SampleTime evalSampleTime(const Json& value, const Env& env, const Location& where) {
  static const char* expected =
      "expected a period in seconds > 0 (number or expression), \"continuous\", \"constant\" or "
      "[period, offset] with 0 <= offset < period";
  // Out-of-range results of expressions are sample-time errors here.
  const auto scalar = [&](const Json& v, const Location& w) {
    try {
      return evalScalar(v, env, w, "sample_time");
    } catch (const Error& e) {
      if (e.code() == ErrorCode::ParamValue) throw Error(ErrorCode::SampleTime, w, e.message());
      throw;
    }
  };
  if (value.is_string()) {
    const std::string s = value.get<std::string>();
    if (s == "continuous") return SampleTime::continuous();
    if (s == "constant") return SampleTime::constant();
    if (isIdentifier(trim(s)) && !env.vars.count(trim(s))) {
      std::vector<std::string> candidates = {"continuous", "constant"};
      for (const auto& [name, v] : env.vars) candidates.push_back(name);
      throw Error(ErrorCode::SampleTime, where,
                  "sample_time '" + s + "' is neither a keyword nor a variable" +
                      didYouMean(s, candidates) + "; " + expected);
    }
  }
  if (value.is_number() || value.is_string()) {
    const double period = scalar(value, where);
    if (!(period > 0.0))
      throw Error(ErrorCode::SampleTime, where,
                  "sample_time " + formatNumber(period) + " is not > 0; " + expected);
    return SampleTime::discrete(period);
  }
  if (value.is_array() && value.size() == 2) {
    const double period = scalar(value[0], at(where, childPointer(where.pointer, 0)));
    const double offset = scalar(value[1], at(where, childPointer(where.pointer, 1)));
    if (!(period > 0.0))
      throw Error(ErrorCode::SampleTime, at(where, childPointer(where.pointer, 0)),
                  "sample_time period " + formatNumber(period) + " is not > 0; " + expected);
    if (!(offset >= 0.0 && offset < period))
      throw Error(ErrorCode::SampleTime, at(where, childPointer(where.pointer, 1)),
                  "sample_time offset " + formatNumber(offset) + " is not in [0, period); " +
                      expected);
    return SampleTime::discrete(period, offset);
  }
  throw Error(ErrorCode::SampleTime, where, "sample_time is " + jsonTypeName(value) + "; " + expected);
}

Json matrixJson(const Eigen::MatrixXd& m, bool flat) {
  if (flat) {
    Json a = Json::array();
    for (Eigen::Index i = 0; i < m.size(); ++i) a.push_back(m(i));
    return a;
  }
  if (m.rows() == 1 && m.cols() == 1) return m(0, 0);
  Json rows = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json paramJson(const ParamValue& v) {
  switch (v.kind) {
    case ParamKind::Scalar: return v.number(0, 0);
    case ParamKind::Integer: return static_cast<long>(v.number(0, 0));
    case ParamKind::Boolean: return v.number(0, 0) != 0.0;
    case ParamKind::Vector: return matrixJson(v.number, true);
    case ParamKind::Matrix: {
      Json j = matrixJson(v.number, false);
      return j.is_number() ? Json::array({Json::array({j})}) : j;
    }
    case ParamKind::String:
    case ParamKind::Path: return v.text;
    case ParamKind::Expressions: return v.texts;
    case ParamKind::Vectors: {
      Json a = Json::array();
      for (const Eigen::VectorXd& x : v.vectors) a.push_back(matrixJson(x, true));
      return a;
    }
    case ParamKind::Object: {
      Json o = Json::object();
      for (const auto& [key, field] : v.fields) o[key] = field.kind == ParamKind::String ? Json{{"text", field.text}} : paramJson(field);
      return o;
    }
  }
  return nullptr;
}

Json variableJson(const Variable& v, bool flat) {
  Json value = v.is_string ? Json(v.text) : matrixJson(v.number, flat);
  if (v.unit.empty()) return value;
  Json j = Json::object();  // the declaration's own form, so that a resolved diagram loads again
  j["value"] = std::move(value);
  j["unit"] = v.unit;
  return j;
}

Json sampleTimeJson(const SampleTime& st) {
  switch (st.kind) {
    case SampleTime::Kind::Continuous: return "continuous";
    case SampleTime::Kind::Constant: return "constant";
    case SampleTime::Kind::Inherited: return "inherited";
    case SampleTime::Kind::Discrete: break;
  }
  if (st.offset == 0.0) return st.period;
  return Json::array({st.period, st.offset});
}

}  // namespace superblock::detail
