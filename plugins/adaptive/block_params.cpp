#include "block_params.hpp"

#include <string>

namespace adaptive_blocks {

void rethrowAsParamError(const superblock::Params& p, const std::exception& e) {
  const std::string what = e.what();
  const auto colon = what.find(": ");
  if (colon != std::string::npos) {
    const std::string field = what.substr(0, colon);
    if (p.has(field)) p.fail(field, what.substr(colon + 2));
  }
  p.failBlock(what);
}

nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json vectorJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

nlohmann::json tableA2B1() { return {.00206579, .00365134, -.3178785, -.0992575}; }

Eigen::MatrixXd squareRowMajor(const superblock::Params& p, const char* name, const Eigen::VectorXd& values, int m,
                               const std::string& what) {
  if (values.size() != m * m)
    p.fail(name, "has " + std::to_string(values.size()) + " values; expected " + std::to_string(m * m) + " (" + what + ")");
  return Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(values.data(), m, m);
}

}  // namespace adaptive_blocks
