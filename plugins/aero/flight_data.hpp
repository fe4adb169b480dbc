// The flight-condition data file (diagrams/thesis/data/afti_f16.json): the primed dimensional
// stability derivatives of Tables exactly as printed, the trim values, and the Table 4-1
// surface limits, per flight condition. Assembles A, B (eq 4-1, NOTES.md layout) and derived
// quantities such as the step-response matrix H(T) (eq 2-45).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "superblock/sdk/error.hpp"

namespace superblock::aero {

struct FlightCondition {
  std::string name;
  Eigen::MatrixXd A;            // 4x4, state (theta, u, alpha, q) in (deg, ft/s, deg, deg/s)
  Eigen::MatrixXd B;            // 4x2, inputs (elevator, flaperon) in deg
  Eigen::VectorXd pos_upper;    // (elevator, flaperon) deg, relative to trim
  Eigen::VectorXd pos_lower;
  Eigen::VectorXd rate_limit;   // deg/s
  Eigen::VectorXd trim_surfaces;  // (delta_e_T, delta_f_T) deg
};

struct FlightData {
  std::string file;
  Eigen::MatrixXd C;  // 2x4, outputs (gamma, q), eq 4-3
  std::vector<FlightCondition> conditions;
};

// Reads and checks the file. Errors are Error(Io) or Error(ParamValue) naming the file and the
// JSON pointer of the offending value; `block` locates the block that asked for it.
FlightData readFlightData(const std::string& file, const std::string& block_path);

// The quantities a diagram may ask for, flattened row-major.
const std::vector<std::string>& flightQuantities();

// One row per condition: the flattened quantity. "H" needs the sample period T (s).
Eigen::MatrixXd quantityTable(const FlightData& data, const std::string& quantity, double T);

}  // namespace superblock::aero
