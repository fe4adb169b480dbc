// Accuracy check of the peer runs (scripts/bench.sh): the PI loop's exact solution at the ticks,
// x(k+1) = Phi x(k) + Psi u(k) with the ZOH discretisation of the Mach 0.9 plant (Eigen, via
// superblock::lti), u(k) = K1 e(k) + K2 Z(k), Z(k+1) = Z(k) + T e(k), e = r - C x, K1 = H^-1
// Sigma, K2 = rho K1; against each CSV given (columns time, y1, y2, at least). Prints the largest
// |y - y_exact| per file and exits 1 if one is above the tolerance (1e-8) or rows are missing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "superblock/host/analysis/lti.hpp"

namespace {

struct Plant {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 2), C;
};

Plant mach09(const std::string& file) {
  std::ifstream in(file);
  const nlohmann::json doc = nlohmann::json::parse(in);
  const nlohmann::json& d = doc.at("conditions").at(0).at("derivatives");
  const char* st[] = {"theta", "u", "alpha", "q"};
  const char* ins[] = {"de", "df"};
  const char* rows[] = {"X'", "Z'", "M'"};
  Plant p;
  p.A(0, 3) = 1.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) p.A(i + 1, j) = d.at(std::string(rows[i]) + st[j]).get<double>();
    for (int j = 0; j < 2; ++j) p.B(i + 1, j) = d.at(std::string(rows[i]) + ins[j]).get<double>();
  }
  p.C = (Eigen::MatrixXd(2, 4) << 1, 0, -1, 0, 0, 0, 0, 1).finished();
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: peer_check <afti_f16.json> <t_final> <run.csv>...\n";
    return 2;
  }
  const double T = 0.01, rho = 0.8, tol = 1e-8;
  const long N = std::lround(std::stod(argv[2]) / T);
  const Plant p = mach09(argv[1]);
  const superblock::lti::Discrete zoh = superblock::lti::c2d(p.A, p.B, T);
  const Eigen::Matrix2d H = p.C * zoh.Psi;
  const Eigen::Matrix2d K1 = H.inverse() * Eigen::Vector2d(0.3, 0.7).asDiagonal();
  const Eigen::Matrix2d K2 = rho * K1;
  const Eigen::Vector2d r(1.0, 0.0);
  std::vector<Eigen::Vector2d> y(N + 1);
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  Eigen::Vector2d Z = Eigen::Vector2d::Zero();
  for (long k = 0; k <= N; ++k) {
    y[k] = p.C * x;
    const Eigen::Vector2d e = r - y[k];
    const Eigen::Vector2d u = K1 * e + K2 * Z;
    Z += T * e;
    x = zoh.Phi * x + zoh.Psi * u;
  }
  double peak = 0.0;
  for (const auto& v : y) peak = std::max(peak, v.cwiseAbs().maxCoeff());
  std::printf("exact ZOH solution: %ld ticks, max |y| = %.6g, y(end) = (%.12g, %.12g)\n", N, peak,
              y[N](0), y[N](1));
  int status = 0;
  for (int a = 3; a < argc; ++a) {
    std::ifstream in(argv[a]);
    std::string line;
    if (!in || !std::getline(in, line)) {
      std::printf("%s: unreadable\n", argv[a]);
      status = 1;
      continue;
    }
    double worst = 0.0;
    long rows = 0, at = -1;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream ss(line);
      double t, y1, y2;
      if (!(ss >> t >> y1 >> y2)) break;
      const long k = std::lround(t / T);
      if (std::abs(t - k * T) > 1e-9 || k < 0 || k > N) continue;
      const double d = std::max(std::abs(y1 - y[k](0)), std::abs(y2 - y[k](1)));
      if (!(d <= worst)) worst = d, at = k;
      ++rows;
    }
    const bool ok = rows == N + 1 && worst <= tol;
    std::printf("%s: %ld rows, max |y - y_exact| = %.3g (at t = %.2f s): %s\n", argv[a], rows, worst,
                at * T, ok ? "ok" : "FAILED");
    if (!ok) status = 1;
  }
  return status;
}
