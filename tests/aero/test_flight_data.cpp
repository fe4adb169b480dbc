// The flight data file and the GainScheduler that reads it: A and B assembled from the
// derivatives in diagrams/thesis/data/afti_f16.json must reproduce, after a ZOH discretisation at
// T = 0.01 s, the difference-equation models printed in Tables A-2 and A-3 (A1..A4, B1..B4) to
// the printed digits; quantity H must be B1 (Appendix B). Limits and trim as in Table 4-1/A-2/A-3.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "aero_fixture.hpp"
#include "thesis_tables.hpp"
#include "superblock/sdk/error.hpp"
#include "superblock/host/analysis/lti.hpp"

namespace {

using Eigen::MatrixXd;
using nlohmann::json;
namespace lti = superblock::lti;

using thesis_tables::kDifferenceTables;
using thesis_tables::printed;

json schedulerDiagram(const std::string& quantity, int condition) {
  return {{"format", "superblock/1"},
          {"simulation", {{"t_final", 0.01}, {"step", 0.01}}},
          {"blocks",
           {{{"id", "s"},
             {"type", "GainScheduler"},
             {"params", {{"file", "data/afti_f16.json"}, {"quantity", quantity}, {"initial", condition}}}},
            {{"id", "sink"}, {"type", "Terminator"}}}},
          {"connections", aero_test::links({{"s.y", "sink.u"}})},
          {"log", json::parse(R"([{"signal": "s.y", "name": "v"}])")}};
}

Eigen::VectorXd scheduled(const std::string& quantity, int condition, int width) {
  const aero_test::Run r = aero_test::run(schedulerDiagram(quantity, condition));
  Eigen::VectorXd v(width);
  for (int i = 0; i < width; ++i) v(i) = r.at("v[" + std::to_string(i) + "]", 0);
  return v;
}

MatrixXd rowMajor(const Eigen::VectorXd& v, int rows, int cols) {
  MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = v(i * cols + j);
  return m;
}

const MatrixXd& C() {
  static const MatrixXd c = (MatrixXd(2, 4) << 1, 0, -1, 0, 0, 0, 0, 1).finished();
  return c;
}

class Tables : public ::testing::TestWithParam<int> {};

TEST_P(Tables, DifferenceEquationMatchesPrintedCoefficients) {
  const int k = GetParam();
  const MatrixXd A = rowMajor(scheduled("A", k, 16), 4, 4);
  const MatrixXd B = rowMajor(scheduled("B", k, 8), 4, 2);
  // Layout of eq 4-1: theta_dot = q, no control in the kinematic row.
  EXPECT_EQ(A.row(0), (Eigen::RowVector4d() << 0, 0, 0, 1).finished());
  EXPECT_EQ(B.row(0).norm(), 0.0);
  const lti::DifferenceEquation de = lti::differenceEquation(A, B, C(), 0.01);
  const thesis_tables::DifferenceTable& p = kDifferenceTables[k];
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(de.A[i](0, 0), printed(p.a[i]).value, printed(p.a[i]).tol) << "A" << i + 1;
    EXPECT_NEAR(de.A[i](1, 1), printed(p.a[i]).value, printed(p.a[i]).tol) << "A" << i + 1;
    EXPECT_EQ(de.A[i](0, 1), 0.0);
    for (int e = 0; e < 4; ++e)
      EXPECT_NEAR(de.B[i](e / 2, e % 2), printed(p.b[i][e]).value, printed(p.b[i][e]).tol)
          << "B" << i + 1 << " element " << e;
  }
}

TEST_P(Tables, QuantityHIsB1) {
  const int k = GetParam();
  const Eigen::VectorXd H = scheduled("H", k, 4);
  for (int e = 0; e < 4; ++e)
    EXPECT_NEAR(H(e), printed(kDifferenceTables[k].b[0][e]).value, printed(kDifferenceTables[k].b[0][e]).tol)
        << "h" << e;
}

INSTANTIATE_TEST_SUITE_P(MachNineAndThree, Tables, ::testing::Values(0, 1));

TEST(FlightData, LimitsAndTrimAsTabulated) {
  // Table 4-1 (relative to trim) and the trims of Tables A-2, A-3.
  EXPECT_EQ(scheduled("pos_upper", 0, 2), Eigen::Vector2d(27.37, 22.0));
  EXPECT_EQ(scheduled("pos_lower", 0, 2), Eigen::Vector2d(-22.63, -21.0));
  EXPECT_EQ(scheduled("pos_upper", 1, 2), Eigen::Vector2d(27.06, 7.54));
  EXPECT_EQ(scheduled("pos_lower", 1, 2), Eigen::Vector2d(-22.94, -35.46));
  EXPECT_EQ(scheduled("rate_limit", 0, 2), Eigen::Vector2d(90, 78));
  EXPECT_EQ(scheduled("rate_limit", 1, 2), Eigen::Vector2d(90, 78));
  const Eigen::VectorXd t9 = scheduled("trim_surfaces", 0, 2), t3 = scheduled("trim_surfaces", 1, 2);
  EXPECT_EQ(t9, Eigen::Vector2d(-2.36, -2.00));
  EXPECT_EQ(t3, Eigen::Vector2d(-2.05, 12.46));
  // The limits are the absolute limits (+-25 elevator, +20/-23 flaperon) less the trim, to the
  // printed 0.01 deg.
  EXPECT_NEAR(scheduled("pos_upper", 1, 2)(1), 20.0 - t3(1), 0.011);
  EXPECT_NEAR(scheduled("pos_lower", 1, 2)(1), -23.0 - t3(1), 0.011);
  EXPECT_NEAR(scheduled("pos_upper", 0, 2)(0), 25.0 - t9(0), 0.011);
}

TEST(FlightData, TheDiagramRateLimitsAreTable41) {
  std::ifstream in(aero_test::thesisDir() / "ac.json");
  const json ac = json::parse(in);
  const Eigen::VectorXd rl = scheduled("rate_limit", 0, 2);
  EXPECT_EQ(ac["variables"]["elevator_rate_limit"]["value"].get<double>(), rl(0));
  EXPECT_EQ(ac["variables"]["flaperon_rate_limit"]["value"].get<double>(), rl(1));
}

TEST(FlightData, MachNineIsOpenLoopUnstable) {
  // NOTES.md: a real eigenvalue near +0.90 1/s at Mach 0.9.
  const MatrixXd A = rowMajor(scheduled("A", 0, 16), 4, 4);
  const Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(A).eigenvalues();
  double max_real = -1e9;
  for (int i = 0; i < 4; ++i) max_real = std::max(max_real, ev(i).real());
  EXPECT_NEAR(max_real, 0.90, 0.02);
}

// ---- bad input gets a clear error naming the file and where ----

superblock::Error loadError(const json& doc) {
  try {
    aero_test::run(doc);
  } catch (const superblock::Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected superblock::Error";
  return superblock::Error(superblock::ErrorCode::Internal, {}, "none");
}

TEST(FlightDataErrors, MissingFileIsIoErrorNamingIt) {
  json d = schedulerDiagram("A", 0);
  d["blocks"][0]["params"]["file"] = "data/no_such_file.json";
  const superblock::Error e = loadError(d);
  EXPECT_EQ(e.code(), superblock::ErrorCode::Io);
  EXPECT_NE(std::string(e.what()).find("no_such_file.json"), std::string::npos) << e.what();
  EXPECT_EQ(e.where().block_path, "s");
}

TEST(FlightDataErrors, MissingDerivativeNamesKeyAndPointer) {
  std::ifstream in(aero_test::thesisDir() / "data" / "afti_f16.json");
  json data = json::parse(in);
  data["conditions"][1]["derivatives"].erase("M'de");
  const auto tmp = std::filesystem::temp_directory_path() / "aero_test_bad_data.json";
  std::ofstream(tmp) << data.dump(1);
  json d = schedulerDiagram("B", 0);
  d["blocks"][0]["params"]["file"] = tmp.string();
  const superblock::Error e = loadError(d);
  EXPECT_EQ(e.code(), superblock::ErrorCode::MissingKey);
  EXPECT_EQ(e.where().file, tmp.string());
  EXPECT_EQ(e.where().pointer, "/conditions/1/derivatives");
  EXPECT_NE(e.message().find("M'de"), std::string::npos) << e.what();
  std::filesystem::remove(tmp);
}

TEST(FlightDataErrors, SyntaxAndFormatErrorsNameTheFile) {
  const auto tmp = std::filesystem::temp_directory_path() / "aero_test_bad_syntax.json";
  json d = schedulerDiagram("A", 0);
  d["blocks"][0]["params"]["file"] = tmp.string();
  std::ofstream(tmp) << "{\"format\": \"superblock-aero-data/1\", \"C\": [1, }";
  superblock::Error e = loadError(d);
  EXPECT_EQ(e.code(), superblock::ErrorCode::Json);
  EXPECT_EQ(e.where().file, tmp.string());
  EXPECT_NE(e.message().find("not valid JSON"), std::string::npos) << e.what();
  std::ofstream(tmp) << R"({"format": "superblock-aero-data/2", "C": [], "conditions": []})";
  e = loadError(d);
  EXPECT_EQ(e.code(), superblock::ErrorCode::Format);
  EXPECT_EQ(e.where().pointer, "/format");
  std::filesystem::remove(tmp);
}

TEST(FlightDataErrors, UnknownQuantityListsTheChoices) {
  json d = schedulerDiagram("Q", 0);
  const superblock::Error e = loadError(d);
  EXPECT_EQ(e.code(), superblock::ErrorCode::ParamValue);
  EXPECT_NE(e.message().find("pos_upper"), std::string::npos) << e.what();
  EXPECT_NE(e.where().pointer.find("/params/quantity"), std::string::npos) << e.where().pointer;
}

}  // namespace
