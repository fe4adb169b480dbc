// What the adaptive blocks share: the kernels' configuration errors as located parameter errors,
// the JSON of their matrices for metrics, and the Table A-2 default of H0.
#pragma once

#include <stdexcept>

#include "superblock/sdk.hpp"

namespace adaptive_blocks {

// Kernels report bad configuration as std::invalid_argument("<field>: <reason>"); this turns it
// into superblock::Error at that parameter (or at the block when no parameter has that name).
[[noreturn]] void rethrowAsParamError(const superblock::Params& p, const std::exception& e);

template <class F>
auto withParamErrors(const superblock::Params& p, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    rethrowAsParamError(p, e);
  }
}

// Row-major JSON array of arrays.
nlohmann::json matrixJson(const Eigen::MatrixXd& m);
nlohmann::json vectorJson(const Eigen::VectorXd& v);

// The Mach 0.9 step-response matrix of Table A-2, row-major: the default H0.
inline const char* const kTableA2B1Doc = "Table A-2 (Mach 0.9, 10,000 ft) B1 = H(T), row-major h11 h12 h21 h22";
nlohmann::json tableA2B1();

// An m x m matrix given row-major as m*m values (H0), or a located error naming `what` m counts.
Eigen::MatrixXd squareRowMajor(const superblock::Params& p, const char* name, const Eigen::VectorXd& values, int m,
                               const std::string& what);

}  // namespace adaptive_blocks
