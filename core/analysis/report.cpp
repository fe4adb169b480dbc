// Renderings of LinearModel and PlantProperties (see superblock/analysis/report.hpp).
#include "superblock/host/analysis/report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace superblock::analysis {

nlohmann::json matrixToJson(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json complexToJson(const std::vector<std::complex<double>>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& z : v) a.push_back({{"re", z.real()}, {"im", z.imag()}});
  return a;
}

nlohmann::json toJson(const LinearModel& lm) {
  return {{"kind", lm.discrete ? "sampled-data" : "continuous"},
          {"period", lm.discrete ? nlohmann::json(lm.period) : nlohmann::json(nullptr)},
          {"at", lm.at},
          {"states", lm.states},
          {"inputs", lm.inputs},
          {"outputs", lm.outputs},
          {"A", matrixToJson(lm.A)},
          {"B", matrixToJson(lm.B)},
          {"C", matrixToJson(lm.C)},
          {"D", matrixToJson(lm.D)},
          {"frozen", lm.frozen},
          {"eigenvalues", complexToJson(eigenvaluesByModulus(lm.A))}};
}

nlohmann::json toJson(const PlantProperties& p) {
  nlohmann::json de_a = nlohmann::json::array(), de_b = nlohmann::json::array();
  for (const auto& M : p.difference.A) de_a.push_back(matrixToJson(M));
  for (const auto& M : p.difference.B) de_b.push_back(matrixToJson(M));
  return {{"n", p.n},
          {"inputs", p.m},
          {"outputs", p.p},
          {"eigenvalues", complexToJson(p.eigenvalues)},
          {"controllability_rank", p.controllability_rank},
          {"controllability_tol", p.controllability_tol},
          {"observability_rank", p.observability_rank},
          {"observability_tol", p.observability_tol},
          {"augmented_rank", p.augmented_rank},
          {"augmented_full_rank", p.n + p.m},
          {"augmented_tol", p.augmented_tol},
          {"square", p.square},
          {"transmission_zeros", complexToJson(p.zeros)},
          {"T", p.T},
          {"Phi", matrixToJson(p.discretised.Phi)},
          {"Psi", matrixToJson(p.discretised.Psi)},
          {"discrete_eigenvalues", complexToJson(p.discrete_eigenvalues)},
          {"discrete_transmission_zeros", complexToJson(p.discrete_zeros)},
          {"H", matrixToJson(p.H)},
          {"difference_A", de_a},
          {"difference_B", de_b}};
}

std::string formatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string formatMatrix(const std::string& name, const Eigen::MatrixXd& M,
                         const std::vector<std::string>& rl, const std::vector<std::string>& cl) {
  std::ostringstream o;
  o << name << " (" << M.rows() << "x" << M.cols() << ")\n";
  if (M.size() == 0) return o.str();
  std::size_t lw = 0;
  for (const auto& s : rl) lw = std::max(lw, s.size());
  std::vector<std::string> cells(M.size());
  std::size_t w = 0;
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      cells[r * M.cols() + c] = formatNumber(M(r, c));
      w = std::max(w, cells[r * M.cols() + c].size());
    }
  for (const auto& s : cl) w = std::max(w, s.size());
  auto pad = [](const std::string& s, std::size_t n) { return std::string(n - std::min(n, s.size()), ' ') + s; };
  if (!cl.empty() && static_cast<Eigen::Index>(cl.size()) == M.cols()) {
    o << "  " << std::string(lw, ' ');
    for (const auto& s : cl) o << "  " << pad(s, w);
    o << "\n";
  }
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    o << "  " << (static_cast<Eigen::Index>(rl.size()) == M.rows() ? rl[r] + std::string(lw - rl[r].size(), ' ')
                                                                    : std::string(lw, ' '));
    for (Eigen::Index c = 0; c < M.cols(); ++c) o << "  " << pad(cells[r * M.cols() + c], w);
    o << "\n";
  }
  return o.str();
}

std::string formatRoots(const std::string& title, const std::vector<std::complex<double>>& v) {
  std::ostringstream o;
  o << title << " (" << v.size() << ")\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "  %-4s %20s %20s %20s\n", "#", "re", "im", "|.|");
  o << buf;
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "  %-4zu %20.12g %20.12g %20.12g\n", i + 1, v[i].real(), v[i].imag(),
                  std::abs(v[i]));
    o << buf;
  }
  return o.str();
}

std::string formatFrozen(const std::vector<std::string>& frozen) {
  if (frozen.empty()) return {};
  std::string o = "held frozen (memory outside their states, not perturbed):";
  for (const std::string& p : frozen) o += " " + p;
  return o + "\n\n";
}

std::string formatText(const LinearModel& lm) {
  std::ostringstream o;
  if (lm.discrete)
    o << "sampled-data map over one frame of " << formatNumber(lm.period) << " s about t = "
      << formatNumber(lm.at) << " s: z(k+1) = A z(k) + B u(k), y(k) = C z(k) + D u(k)\n\n";
  else
    o << "continuous linear model about t = " << formatNumber(lm.at)
      << " s: dx/dt = A x + B u, y = C x + D u\n\n";
  o << formatFrozen(lm.frozen);
  o << formatMatrix("A", lm.A, lm.states, lm.states) << "\n"
    << formatMatrix("B", lm.B, lm.states, lm.inputs) << "\n"
    << formatMatrix("C", lm.C, lm.outputs, lm.states) << "\n"
    << formatMatrix("D", lm.D, lm.outputs, lm.inputs) << "\n"
    << formatRoots(lm.discrete ? "eigenvalues (closed-loop discrete roots)" : "eigenvalues",
                   eigenvaluesByModulus(lm.A));
  return o.str();
}

std::string formatText(const PlantProperties& p) {
  std::ostringstream o;
  o << "plant: " << p.n << " states, " << p.m << " inputs, " << p.p << " outputs\n\n"
    << formatRoots("eigenvalues", p.eigenvalues) << "\n"
    << "controllability rank (4-5): " << p.controllability_rank << " of " << p.n
    << (p.controllability_rank == p.n ? " (completely controllable)" : " (uncontrollable)")
    << ", SVD tol " << formatNumber(p.controllability_tol) << "\n"
    << "observability rank (4-6):   " << p.observability_rank << " of " << p.n
    << (p.observability_rank == p.n ? " (completely observable)" : " (unobservable)") << ", SVD tol "
    << formatNumber(p.observability_tol) << "\n"
    << "rank of [[B, A], [0, -C]] (4-8): " << p.augmented_rank << " of n + m = " << p.n + p.m
    << " (deficiency " << p.n + p.m - p.augmented_rank << "), SVD tol " << formatNumber(p.augmented_tol)
    << "\n\n";
  if (p.square)
    o << formatRoots("transmission zeros (continuous)", p.zeros) << "\n";
  else
    o << "transmission zeros: not computed (the plant is not square)\n\n";
  o << "ZOH discretisation at T = " << formatNumber(p.T) << " s\n"
    << formatMatrix("Phi", p.discretised.Phi) << formatMatrix("Psi", p.discretised.Psi)
    << formatRoots("eigenvalues of Phi", p.discrete_eigenvalues) << "\n";
  if (p.square) o << formatRoots("transmission zeros (discrete)", p.discrete_zeros) << "\n";
  o << formatMatrix("H(T) = C Psi (2-45)", p.H) << "\n"
    << "difference equation (3-9): y(k) = sum_i B_i u(k-i) - A_i y(k-i)\n";
  for (std::size_t i = 0; i < p.difference.A.size(); ++i)
    o << formatMatrix("A" + std::to_string(i + 1), p.difference.A[i])
      << formatMatrix("B" + std::to_string(i + 1), p.difference.B[i]);
  return o.str();
}

}  // namespace superblock::analysis
