#include "superblock/sdk/params.hpp"

#include <cmath>
#include <initializer_list>

namespace superblock {

const char* toString(ParamKind kind) {
  switch (kind) {
    case ParamKind::Scalar: return "scalar";
    case ParamKind::Integer: return "integer";
    case ParamKind::Boolean: return "boolean";
    case ParamKind::Vector: return "vector";
    case ParamKind::Matrix: return "matrix";
    case ParamKind::String: return "string";
    case ParamKind::Path: return "path";
  }
  return "unknown";
}

Params::Params(std::string block_type, Location block_where,
               std::map<std::string, ParamValue> values)
    : type_(std::move(block_type)), where_(std::move(block_where)), values_(std::move(values)) {}

bool Params::has(const std::string& name) const { return values_.count(name) != 0; }

bool Params::given(const std::string& name) const {
  auto it = values_.find(name);
  return it != values_.end() && it->second.given;
}

const ParamValue& Params::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw Error(ErrorCode::ParamKind, where_,
                "block type " + type_ + " has no parameter '" + name + "'");
  return it->second;
}

namespace {
// The value, if its declared kind is one of `accepted`; a mismatch is a bug in the block type.
const ParamValue& checked(const Params& p, const std::string& name, const char* wanted,
                          std::initializer_list<ParamKind> accepted) {
  const ParamValue& v = p.value(name);
  for (ParamKind k : accepted)
    if (v.kind == k) return v;
  Location where = v.where;
  if (where.block_path.empty()) where.block_path = p.blockLocation().block_path;
  throw Error(ErrorCode::ParamKind, where,
              "parameter '" + name + "' of " + p.blockType() + " is declared " +
                  toString(v.kind) + " but is read as " + wanted);
}
}  // namespace

double Params::scalar(const std::string& name) const {
  return checked(*this, name, "scalar", {ParamKind::Scalar, ParamKind::Integer, ParamKind::Boolean})
      .number(0, 0);
}

long Params::integer(const std::string& name) const {
  return static_cast<long>(
      checked(*this, name, "integer", {ParamKind::Integer, ParamKind::Boolean}).number(0, 0));
}

bool Params::boolean(const std::string& name) const {
  return checked(*this, name, "boolean", {ParamKind::Boolean, ParamKind::Integer}).number(0, 0) !=
         0.0;
}

Eigen::VectorXd Params::vector(const std::string& name) const {
  const ParamValue& v = checked(*this, name, "vector",
                                {ParamKind::Vector, ParamKind::Scalar, ParamKind::Integer});
  return Eigen::Map<const Eigen::VectorXd>(v.number.data(), v.number.size());
}

Eigen::MatrixXd Params::matrix(const std::string& name) const {
  return checked(*this, name, "matrix",
                 {ParamKind::Matrix, ParamKind::Vector, ParamKind::Scalar, ParamKind::Integer})
      .number;
}

const std::string& Params::string(const std::string& name) const {
  return checked(*this, name, "string", {ParamKind::String, ParamKind::Path}).text;
}

void Params::fail(const std::string& name, const std::string& message) const {
  auto it = values_.find(name);
  Location where = it == values_.end() ? where_ : it->second.where;
  if (where.block_path.empty()) where.block_path = where_.block_path;
  throw Error(ErrorCode::ParamValue, where, "parameter '" + name + "': " + message);
}

void Params::failBlock(const std::string& message) const {
  throw Error(ErrorCode::ParamValue, where_, message);
}

}  // namespace superblock
