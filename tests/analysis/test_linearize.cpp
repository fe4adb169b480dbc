// linearize against analytic cases: a StateSpace block gives back its matrices (whole diagram,
// --block on the leaf and on a superblock), and discretised loops (continuous plant + discrete PI)
// give the closed-loop matrix computed by hand from c2d, including a faster discrete rate.
#include <gtest/gtest.h>

#include <algorithm>

#include "linear_models.hpp"
#include "superblock/host/analysis/lti.hpp"

namespace {

using analysis_test::linearize;
using analysis_test::sbt::Diagram;
using nlohmann::json;
using superblock::Error;
using superblock::ErrorCode;
using superblock::analysis::LinearizeOptions;

// A connection ["from", "to"] (an explicit array: nested pairs would read as a JSON object).
json conn(const char* from, const char* to) { return json::array({from, to}); }

json matrixJson(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    rows.push_back(row);
  }
  return rows;
}

struct Plant {
  Eigen::MatrixXd A, B, C, D;
};

Plant threeStatePlant() {
  Plant p;
  p.A.resize(3, 3);
  p.A << -1.0, 2.0, 0.5, -0.3, -4.0, 1.0, 0.0, 1.5, -0.7;
  p.B.resize(3, 2);
  p.B << 1.0, 0.0, 0.2, -1.0, 0.0, 3.0;
  p.C.resize(2, 3);
  p.C << 1.0, 0.0, -1.0, 0.5, 2.0, 0.0;
  p.D.resize(2, 2);
  p.D << 0.1, 0.0, -0.2, 0.3;
  return p;
}

json stateSpaceDiagram(const Plant& p) {
  return {{"format", "superblock/1"},
          {"name", "state space"},
          {"simulation", {{"t_final", 1.0}, {"step", 0.01}}},
          {"blocks",
           {{{"id", "u"}, {"type", "Inport"}, {"params", {{"width", 2}}}},
            {{"id", "ss"},
             {"type", "StateSpace"},
             {"params", {{"A", matrixJson(p.A)}, {"B", matrixJson(p.B)}, {"C", matrixJson(p.C)},
                         {"D", matrixJson(p.D)}}}},
            {{"id", "y"}, {"type", "Outport"}}}},
          {"connections", json::array({conn("u.y", "ss.u"), conn("ss.y", "y.u")})}};
}

void expectNear(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double tol, const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), tol) << what << ":\n" << got << "\nexpected\n" << want;
}

TEST(Linearize, StateSpaceGivesBackItsMatrices) {
  const Plant p = threeStatePlant();
  auto l = Diagram::fromJson(stateSpaceDiagram(p));
  const auto lm = linearize(l);
  EXPECT_FALSE(lm.discrete);
  expectNear(lm.A, p.A, 1e-9, "A");
  expectNear(lm.B, p.B, 1e-9, "B");
  expectNear(lm.C, p.C, 1e-9, "C");
  expectNear(lm.D, p.D, 1e-9, "D");
  ASSERT_EQ(lm.inputs.size(), 2u);
  EXPECT_EQ(lm.inputs[1], "u[1]");
  // Eigenvalues sorted by modulus, and the same as Eigen's of A.
  const auto ev = superblock::analysis::eigenvaluesByModulus(lm.A);
  ASSERT_EQ(ev.size(), 3u);
  Eigen::VectorXcd ref = p.A.eigenvalues();
  for (const auto& z : ev) {
    double best = 1e9;
    for (Eigen::Index i = 0; i < ref.size(); ++i) best = std::min(best, std::abs(z - ref[i]));
    EXPECT_LT(best, 1e-8);
  }
  EXPECT_LE(std::abs(ev[0]), std::abs(ev[1]));
  EXPECT_LE(std::abs(ev[1]), std::abs(ev[2]));
}

TEST(Linearize, BlockAloneAboutAnOperatingPointAfterSimulating) {
  // --block on the leaf, with --at 0.5 (the state has moved, the model is linear: same matrices).
  const Plant p = threeStatePlant();
  json d = stateSpaceDiagram(p);
  d["blocks"][1]["params"]["x0"] = {1.0, -2.0, 0.5};
  auto l = Diagram::fromJson(d);
  LinearizeOptions o;
  o.block = "ss";
  o.at = 0.5;
  const auto lm = linearize(l, o);
  expectNear(lm.A, p.A, 1e-9, "A");
  expectNear(lm.B, p.B, 1e-9, "B");
  expectNear(lm.C, p.C, 1e-9, "C");
  expectNear(lm.D, p.D, 1e-9, "D");
}

TEST(Linearize, SuperBlockAloneFromItsPortsAndSelectedPorts) {
  // A superblock gain(2) -> state space; the outer loop feeding it back must not matter.
  const Plant p = threeStatePlant();
  json inner = {{"format", "superblock/1"},
                {"name", "inner"},
                {"blocks",
                 {{{"id", "v"}, {"type", "Inport"}, {"params", {{"width", 2}}}},
                  {{"id", "k"}, {"type", "Gain"}, {"params", {{"K", 2.0}}}},
                  {{"id", "ss"},
                   {"type", "StateSpace"},
                   {"params", {{"A", matrixJson(p.A)}, {"B", matrixJson(p.B)}, {"C", matrixJson(p.C)}}}},
                  {{"id", "w"}, {"type", "Outport"}},
                  {{"id", "x2"}, {"type", "Outport"}}}},
                {"connections", json::array({conn("v.y", "k.u"), conn("k.y", "ss.u"), conn("ss.y", "w.u"),
                                              conn("k.y", "x2.u")})}};
  json d = {{"format", "superblock/1"},
            {"name", "outer"},
            {"simulation", {{"t_final", 1.0}, {"step", 0.01}}},
            {"blocks",
             {{{"id", "sub"}, {"type", "SuperBlock"}, {"diagram", inner}},
              {{"id", "fb"}, {"type", "Gain"}, {"params", {{"K", -1.0}}}},
              {{"id", "y"}, {"type", "Outport"}}}},
            {"connections", json::array({conn("sub.w", "fb.u"), conn("fb.y", "sub.v"), conn("sub.w", "y.u")})}};
  auto l = Diagram::fromJson(d);
  LinearizeOptions o;
  o.block = "sub";
  auto lm = linearize(l, o);
  expectNear(lm.A, p.A, 1e-9, "A");
  ASSERT_EQ(lm.B.cols(), 2);
  ASSERT_EQ(lm.C.rows(), 4);  // w (2) and x2 (2)
  expectNear(lm.B, 2.0 * p.B, 1e-9, "B");
  expectNear(lm.C.topRows(2), p.C, 1e-9, "C of w");
  expectNear(lm.D.bottomRows(2), 2.0 * Eigen::MatrixXd::Identity(2, 2), 1e-9, "D of x2");
  o.outputs = {"x2"};
  lm = linearize(l, o);
  ASSERT_EQ(lm.C.rows(), 2);
  EXPECT_EQ(lm.outputs[0], "sub.x2[0]");
  // The whole diagram with the feedback: A - B*2*C (a closed loop, no root ports: B empty).
  auto whole = linearize(l);
  expectNear(whole.A, p.A - 2.0 * p.B * p.C, 1e-8, "closed loop A");
}

json sampledLoop(double zoh_period) {
  // Plant: double-lag 1/((s+1)(s+2)) in state space; law: examples/pi_controller.json at T.
  json blocks = {
      {{"id", "r"}, {"type", "Inport"}, {"params", {{"width", 1}}}},
      {{"id", "plant"},
       {"type", "StateSpace"},
       {"params", {{"A", {{0.0, 1.0}, {-2.0, -3.0}}}, {"B", {{0.0}, {1.0}}}, {"C", {{1.0, 0.0}}}}}},
      {{"id", "e"}, {"type", "Sum"}, {"params", {{"signs", "+-"}}}},
      {{"id", "ctrl"},
       {"type", "SuperBlock"},
       {"diagram", std::string(SUPERBLOCK_SOURCE_DIR) + "/diagrams/examples/pi_controller.json"},
       {"sample_time", 0.01},
       {"params", {{"kp", 2.0}, {"ki", 5.0}, {"T", 0.01}}}},
      {{"id", "y"}, {"type", "Outport"}}};
  json conns = json::array(
      {conn("ctrl.u", "plant.u"), conn("r.y", "e.u1"), conn("e.y", "ctrl.e"), conn("plant.y", "y.u")});
  if (zoh_period > 0) {
    blocks.push_back({{"id", "sampler"}, {"type", "ZeroOrderHold"}, {"sample_time", zoh_period}});
    conns.push_back(conn("plant.y", "sampler.u"));
    conns.push_back(conn("sampler.y", "e.u2"));
  } else {
    conns.push_back(conn("plant.y", "e.u2"));
  }
  return {{"format", "superblock/1"},
          {"name", "sampled loop"},
          {"simulation", {{"t_final", 1.0}, {"step", 0.001}, {"solver", "rk4"}}},
          {"blocks", blocks},
          {"connections", conns}};
}

// The closed-loop map by hand: x+ = Phi x + Psi u, z+ = z + T e, u = kp e + ki z, e = r - C x.
void expectHandComputedLoop(const superblock::analysis::LinearModel& lm) {
  const double T = 0.01, kp = 2.0, ki = 5.0;
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, -2.0, -3.0;
  B << 0.0, 1.0;
  C << 1.0, 0.0;
  const auto d = superblock::lti::c2d(A, B, T);
  Eigen::MatrixXd M(3, 3), Bcl(3, 1), Ccl(1, 3);
  M.topLeftCorner(2, 2) = d.Phi - kp * d.Psi * C;
  M.topRightCorner(2, 1) = ki * d.Psi;
  M.bottomLeftCorner(1, 2) = -T * C;
  M(2, 2) = 1.0;
  Bcl << kp * d.Psi, T;
  Ccl << C, 0.0;
  ASSERT_TRUE(lm.discrete);
  EXPECT_DOUBLE_EQ(lm.period, 0.01);
  ASSERT_EQ(lm.states.size(), 3u);
  EXPECT_EQ(lm.states[2], "ctrl/z.xd");
  // rk4 with h = T/10 on |lambda| <= 2: local error ~ (h lambda)^5 / 120, far below 1e-10.
  expectNear(lm.A, M, 1e-10, "closed-loop A");
  expectNear(lm.B, Bcl, 1e-10, "closed-loop B");
  expectNear(lm.C, Ccl, 1e-10, "C");
  expectNear(lm.D, Eigen::MatrixXd::Zero(1, 1), 1e-10, "D");
}

TEST(Linearize, SampledDataLoopMatchesC2dAndDiscretePi) {
  auto l = Diagram::fromJson(sampledLoop(0.0));
  expectHandComputedLoop(linearize(l));
}

TEST(Linearize, SampledDataFrameIsTheLargestPeriod) {
  // A sampler at T/2 on the measurement: the frame is still T and the map is the same.
  auto l = Diagram::fromJson(sampledLoop(0.005));
  expectHandComputedLoop(linearize(l));
  // And about a later sample hit (the loop is linear, the map does not change).
  LinearizeOptions o;
  o.at = 0.3;
  expectHandComputedLoop(linearize(l, o));
}

TEST(Linearize, PorterPiIntegralIsAStateOfTheThesisLoop) {
  // appendix_d_root_locus.json: the Mach 0.9 airframe under PorterPI (CTRL, 2-46..2-48). By hand,
  // with z = [x; Z]: x+ = (Phi - Psi K1 C) x + Psi K2 Z + Psi K1 r, Z+ = -T C x + Z + T r,
  // K1 = H^-1 Sigma, K2 = rho K1, H = C Psi; the law's Z must appear as the state ctrl.xd.
  superblock::analysis::LinearModel plant;
  const auto p = analysis_test::airframe(0, 0.01, &plant);
  const double T = 0.01, rho = 0.8;
  const Eigen::Matrix2d Sigma = Eigen::Vector2d(0.3, 0.7).asDiagonal();
  const Eigen::MatrixXd K1 = p.H.inverse() * Sigma, K2 = rho * K1;
  const Eigen::MatrixXd& Phi = p.discretised.Phi;
  const Eigen::MatrixXd& Psi = p.discretised.Psi;
  const Eigen::MatrixXd& C = plant.C;
  Eigen::MatrixXd M(6, 6), Bcl(6, 2);
  M << Phi - Psi * K1 * C, Psi * K2, -T * C, Eigen::MatrixXd::Identity(2, 2);
  Bcl << Psi * K1, T * Eigen::MatrixXd::Identity(2, 2);

  auto l = Diagram::fromFile(analysis_test::thesisFile("appendix_d_root_locus.json"));
  const auto lm = linearize(l);
  ASSERT_TRUE(lm.discrete);
  ASSERT_EQ(lm.states.size(), 6u);
  EXPECT_EQ(lm.states[4], "ctrl.xd[0]");
  EXPECT_TRUE(lm.frozen.empty());
  // The frame map is RK4 at h = T/20 against the exact ZOH model: agreement to ~1e-10 of |M|.
  expectNear(lm.A, M, 1e-8, "closed-loop A");
  expectNear(lm.B, Bcl, 1e-8, "closed-loop B");
}

TEST(Linearize, EstimatorMemoryIsHeldFrozenAndNamed) {
  // The adaptive closed loop of Figure 4-10: ADAPT's covariance, theta and fault detector, and
  // P-INDX's running integrals are not engine states. The map is the frozen-parameter one, and
  // the result says which blocks were frozen instead of silently leaving them out.
  auto l = Diagram::fromFile(analysis_test::thesisFile("closed_loop.json"));
  const auto lm = linearize(l);
  ASSERT_TRUE(lm.discrete);
  const auto has = [&](const std::string& prefix) {
    return std::any_of(lm.frozen.begin(), lm.frozen.end(),
                       [&](const std::string& f) { return f.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(has("adapt2/")) << "ADAPT's Hagglund block";
  EXPECT_TRUE(has("pindx/")) << "P-INDX";
  EXPECT_EQ(lm.frozen.size(), 2u);
  // CTRL's integral is a state of the map (INTLIM inactive at t = 0), so the fixed-gain frame has
  // its two integrator roots: nothing is silently missing.
  EXPECT_TRUE(std::find(lm.states.begin(), lm.states.end(), "ctrl/law.xd[0]") != lm.states.end());
}

TEST(Linearize, RatesWithoutACommonFrameAreAnError) {
  try {
    auto l = Diagram::fromJson(sampledLoop(0.003));
    linearize(l);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::SampleTime) << e.what();
  }
}

TEST(Linearize, BadRequestsAreClearErrors) {
  auto l = Diagram::fromJson(sampledLoop(0.0));
  LinearizeOptions o;
  o.block = "plnt";
  try {
    linearize(l, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Usage);
    EXPECT_NE(std::string(e.what()).find("did you mean 'plant'"), std::string::npos) << e.what();
  }
  o.block = "ctrl";  // discrete inside
  try {
    linearize(l, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Usage);
    EXPECT_NE(std::string(e.what()).find("discrete"), std::string::npos) << e.what();
  }
  o.block = "plant";
  o.inputs = {"x"};
  try {
    linearize(l, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no input port 'x'"), std::string::npos) << e.what();
  }
  LinearizeOptions at;
  at.at = 0.005;  // between samples of ctrl
  EXPECT_THROW(linearize(l, at), Error);
}

}  // namespace
