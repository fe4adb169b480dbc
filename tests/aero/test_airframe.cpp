// The A/C against exact zero-order-hold solutions (lti::c2d): the time-varying state-space block
// fed by the schedulers must integrate dx/dt = A x + B u of eq (4-1) with y = (gamma, q) of
// eq (4-3), also across the Mach 0.9 -> 0.3 step; and ac.json (actuators included) must be the
// airframe behind 44/(s+44) actuators.
#include <gtest/gtest.h>

#include <cmath>

#include "aero_fixture.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/host/analysis/lti.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using nlohmann::json;
namespace lti = superblock::lti;

MatrixXd rowMajor(const aero_test::Run& r, const std::string& name, std::size_t row, int rows, int cols) {
  MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = r.at(name + "[" + std::to_string(i * cols + j) + "]", row);
  return m;
}

const MatrixXd kC = (MatrixXd(2, 4) << 1, 0, -1, 0, 0, 0, 0, 1).finished();

TEST(Airframe, StepResponseMatchesExactZohAcrossTheConditionChange) {
  const json sched_params = {{"file", "data/afti_f16.json"}, {"schedule", json::parse("[[1.0, 1.0, 0, 1]]")}};
  json pa = sched_params, pb = sched_params;
  pa["quantity"] = "A";
  pb["quantity"] = "B";
  const json d = {
      {"format", "superblock/1"},
      {"simulation", {{"t_final", 2.0}, {"step", 0.001}, {"solver", "rk4"}, {"log_interval", 0.01}}},
      {"blocks",
       {{{"id", "u"}, {"type", "Constant"}, {"params", {{"value", json::array({1.0, 0.5})}}}},
        {{"id", "sA"}, {"type", "GainScheduler"}, {"params", pa}},
        {{"id", "sB"}, {"type", "GainScheduler"}, {"params", pb}},
        {{"id", "plant"}, {"type", "TimeVaryingStateSpace"}, {"params", {{"C", json::parse("[[1,0,-1,0],[0,0,0,1]]")}}}},
        {{"id", "t1"}, {"type", "Terminator"}},
        {{"id", "t2"}, {"type", "Terminator"}}}},
      {"connections", aero_test::links({{"u.y", "plant.u"}, {"sA.y", "plant.A"}, {"sB.y", "plant.B"}, {"plant.y", "t1.u"}, {"plant.x", "t2.u"}})},
      {"log", json::parse(R"([{"signal": "plant.y", "name": "y"}, {"signal": "sA.y", "name": "A"},
                              {"signal": "sB.y", "name": "B"}])")}};
  const aero_test::Run r = aero_test::run(d);
  ASSERT_EQ(r.rows(), 201u);
  const std::size_t last = r.rows() - 1;
  const lti::Discrete m09 = lti::c2d(rowMajor(r, "A", 0, 4, 4), rowMajor(r, "B", 0, 4, 2), 0.01);
  const lti::Discrete m03 = lti::c2d(rowMajor(r, "A", last, 4, 4), rowMajor(r, "B", last, 4, 2), 0.01);
  ASSERT_GT((m09.Phi - m03.Phi).norm(), 1e-3);  // the conditions really differ
  const VectorXd u = (VectorXd(2) << 1.0, 0.5).finished();
  VectorXd x = VectorXd::Zero(4);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < r.rows(); ++k) {
    const VectorXd y = kC * x;
    for (int i = 0; i < 2; ++i) {
      const double got = r.at("y[" + std::to_string(i) + "]", k);
      worst = std::max(worst, std::abs(got - y(i)));
      scale = std::max(scale, std::abs(y(i)));
    }
    const lti::Discrete& m = k < 100 ? m09 : m03;  // [0, 1) at Mach 0.9, then Mach 0.3
    x = m.Phi * x + m.Psi * u;
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-8 * scale) << "max |y - y_zoh| = " << worst << " of " << scale;
}

TEST(Airframe, AcDiagramIsTheAirframeBehind44OverSPlus44Actuators) {
  const json d = {
      {"format", "superblock/1"},
      {"simulation", {{"t_final", 2.0}, {"step", 0.001}, {"solver", "rk4"}, {"log_interval", 0.01}}},
      {"blocks",
       {{{"id", "cmd"}, {"type", "Constant"}, {"params", {{"value", json::array({0.5, -0.3})}}}},
        {{"id", "ac"}, {"type", "SuperBlock"}, {"diagram", "ac.json"}}}},
      {"connections", aero_test::links({{"cmd.y", "ac.u"}})},
      {"log", json::parse(R"([{"signal": "ac.y", "name": "y"}, {"signal": "ac.surfaces", "name": "s"},
                              {"signal": "ac.A", "name": "A"}, {"signal": "ac.B", "name": "B"}])")}};
  const aero_test::Run r = aero_test::run(d);
  const MatrixXd A = rowMajor(r, "A", 0, 4, 4), B = rowMajor(r, "B", 0, 4, 2);
  // z = (x, delta): dz/dt = [[A, B], [0, -44 I]] z + [0; 44 I] cmd, exactly discretised.
  MatrixXd Aa = MatrixXd::Zero(6, 6), Ba = MatrixXd::Zero(6, 2);
  Aa.topLeftCorner(4, 4) = A;
  Aa.topRightCorner(4, 2) = B;
  Aa.bottomRightCorner(2, 2) = -44.0 * MatrixXd::Identity(2, 2);
  Ba.bottomRows(2) = 44.0 * MatrixXd::Identity(2, 2);
  const lti::Discrete m = lti::c2d(Aa, Ba, 0.01);
  const VectorXd cmd = (VectorXd(2) << 0.5, -0.3).finished();
  VectorXd z = VectorXd::Zero(6);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < r.rows(); ++k) {
    const VectorXd y = kC * z.head(4);
    for (int i = 0; i < 2; ++i) {
      worst = std::max(worst, std::abs(r.at("y[" + std::to_string(i) + "]", k) - y(i)));
      worst = std::max(worst, std::abs(r.at("s[" + std::to_string(i) + "]", k) - z(4 + i)));
      scale = std::max(scale, std::abs(y(i)));
    }
    z = m.Phi * z + m.Psi * cmd;
  }
  EXPECT_GT(scale, 0.5);
  EXPECT_LT(worst, 1e-7 * scale) << "max deviation " << worst << " of " << scale;
}

TEST(Airframe, WrongMatrixWidthIsAWidthErrorNamingThePort) {
  const json d = {
      {"format", "superblock/1"},
      {"simulation", {{"t_final", 0.1}, {"step", 0.01}}},
      {"blocks",
       {{{"id", "u"}, {"type", "Constant"}, {"params", {{"value", json::array({1.0, 0.5})}}}},
        {{"id", "A"}, {"type", "Constant"}, {"params", {{"value", std::vector<double>(16, 0.0)}}}},
        {{"id", "B"}, {"type", "Constant"}, {"params", {{"value", std::vector<double>(6, 0.0)}}}},
        {{"id", "plant"}, {"type", "TimeVaryingStateSpace"}, {"params", {{"C", json::parse("[[1,0,-1,0],[0,0,0,1]]")}}}},
        {{"id", "t1"}, {"type", "Terminator"}},
        {{"id", "t2"}, {"type", "Terminator"}}}},
      {"connections", aero_test::links({{"u.y", "plant.u"}, {"A.y", "plant.A"}, {"B.y", "plant.B"},
                                        {"plant.y", "t1.u"}, {"plant.x", "t2.u"}})}};
  try {
    aero_test::run(d);
    FAIL() << "expected a width error";
  } catch (const superblock::Error& e) {
    EXPECT_EQ(e.code(), superblock::ErrorCode::Width);
    EXPECT_NE(e.message().find("'B'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("8"), std::string::npos) << e.what();
  }
}

}  // namespace
