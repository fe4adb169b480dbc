// JSON and text renderings of analysis results, shared by the CLI commands linearize and analyze.
// Text: readable tables with 12 significant digits. JSON: matrices as arrays of rows, complex
// numbers as {"re", "im"}.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "superblock/host/analysis/linearize.hpp"
#include "superblock/host/analysis/properties.hpp"

namespace superblock::analysis {

nlohmann::json matrixToJson(const Eigen::MatrixXd& M);
nlohmann::json complexToJson(const std::vector<std::complex<double>>& v);
nlohmann::json toJson(const LinearModel& lm);  // matrices, labels, eigenvalues of A
nlohmann::json toJson(const PlantProperties& p);

std::string formatNumber(double v);  // %.12g
std::string formatMatrix(const std::string& name, const Eigen::MatrixXd& M,
                         const std::vector<std::string>& row_labels = {},
                         const std::vector<std::string>& col_labels = {});
std::string formatRoots(const std::string& title, const std::vector<std::complex<double>>& v);
std::string formatText(const LinearModel& lm);
// "held frozen (...): path path\n\n", or "" when nothing was frozen.
std::string formatFrozen(const std::vector<std::string>& frozen);
std::string formatText(const PlantProperties& p);

}  // namespace superblock::analysis
