// The command maneuver: diagrams/thesis/data/command_maneuver.csv is the output of
// model_aircraft.json (re-run here and compared), ten seconds of gamma and q commands with
// several abrupt pitch-rate reversals, kinematically consistent (gamma_dot = q - alpha_dot).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "thesis_runs.hpp"

namespace {

std::vector<std::vector<double>> readCsv(const std::filesystem::path& p, std::string& header) {
  std::ifstream in(p);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    std::string f;
    while (std::getline(ss, f, ',')) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST(CommandManeuver, ShippedCsvIsTheModelAircraftOutput) {
  const thesis_test::Result r = thesis_test::runDiagram("model_aircraft.json");
  ASSERT_TRUE(r.complete()) << (r.error() ? r.error()->what() : "");
  std::string header;
  const auto rows = readCsv(thesis_test::thesisDir() / "data" / "command_maneuver.csv", header);
  EXPECT_EQ(header, "time,gamma_cmd_deg,q_cmd_deg_s");
  const std::vector<double> gamma = r.column("gamma_cmd_deg"), q = r.column("q_cmd_deg_s");
  ASSERT_EQ(rows.size(), r.time().size());
  EXPECT_DOUBLE_EQ(rows.back()[0], 10.0);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_DOUBLE_EQ(rows[k][0], r.time()[k]);
    EXPECT_NEAR(rows[k][1], gamma[k], 1e-12) << "t = " << rows[k][0];
    EXPECT_NEAR(rows[k][2], q[k], 1e-12) << "t = " << rows[k][0];
  }
}

TEST(CommandManeuver, SeveralAbruptPitchRateReversals) {
  std::string header;
  const auto rows = readCsv(thesis_test::thesisDir() / "data" / "command_maneuver.csv", header);
  // A reversal: q changes sign between two excursions of at least 0.5 deg/s, with the pitch
  // acceleration at the turn above 5 deg/s^2 (abrupt).
  int reversals = 0, sign = 0;
  double peak_qdot = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double q = rows[k][2];
    peak_qdot = std::max(peak_qdot, std::abs(rows[k][2] - rows[k - 1][2]) / 0.01);
    const int s = q > 0.5 ? 1 : q < -0.5 ? -1 : 0;
    if (s != 0 && sign != 0 && s != sign) {
      if (peak_qdot > 5.0) ++reversals;
      peak_qdot = 0.0;
    }
    if (s != 0) sign = s;
  }
  EXPECT_GE(reversals, 5);
  // Kinematic consistency of the model: theta = integral of q stays bounded and gamma follows
  // it with the flight-path lag, so gamma's extremes lie within theta's range.
  double theta = 0.0, theta_max = 0.0, theta_min = 0.0, g_max = 0.0, g_min = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    theta += 0.5 * (rows[k][2] + rows[k - 1][2]) * 0.01;
    theta_max = std::max(theta_max, theta);
    theta_min = std::min(theta_min, theta);
    g_max = std::max(g_max, rows[k][1]);
    g_min = std::min(g_min, rows[k][1]);
  }
  EXPECT_LE(g_max, theta_max + 1e-6);
  EXPECT_GE(g_min, theta_min - 1e-6);
  EXPECT_GT(g_max, 2.0);  // Figure D-1 clips the flight path command at 2 deg
}

}  // namespace
