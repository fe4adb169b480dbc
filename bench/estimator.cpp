// Estimator kernel: time per update of the U-D Hagglund estimator for p = 4, 20, 40 parameters
// against the covariance-form RLS (CovarianceHagglundEstimator: P propagated directly), both
// O(p^2) per scalar update. One output, a persistently exciting random regressor.
#include <random>

#include <benchmark/benchmark.h>

#include "adaptive/covariance_estimator.hpp"
#include "adaptive/hagglund_estimator.hpp"

namespace {

template <class Estimator>
void updates(benchmark::State& state) {
  const int p = static_cast<int>(state.range(0));
  adaptive::HagglundConfig cfg;
  const Eigen::VectorXd theta_true = Eigen::VectorXd::LinSpaced(p, -1.0, 1.0);
  Estimator est(p, 1, cfg, Eigen::VectorXd::Zero(p));
  // A fixed bank of samples, generated before the timed loop.
  constexpr int kBank = 256;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01;
  Eigen::MatrixXd Phi(kBank, p);
  Eigen::VectorXd y(kBank);
  for (int k = 0; k < kBank; ++k) {
    for (int j = 0; j < p; ++j) Phi(k, j) = n01(rng);
    y(k) = Phi.row(k).dot(theta_true) + 1e-3 * n01(rng);
  }
  const Eigen::VectorXd omega = Eigen::VectorXd::Zero(1);
  Eigen::MatrixXd row(1, p);
  Eigen::VectorXd yk(1);
  int k = 0;
  for (auto _ : state) {
    row = Phi.row(k);
    yk(0) = y(k);
    est.step(row, yk, omega, true);
    benchmark::DoNotOptimize(est.theta().data());
    k = (k + 1) % kBank;
  }
  state.SetComplexityN(p);
}

void BM_Hagglund_UD(benchmark::State& state) { updates<adaptive::HagglundEstimator>(state); }
BENCHMARK(BM_Hagglund_UD)->Arg(4)->Arg(20)->Arg(40)->Complexity(benchmark::oNSquared);

void BM_Covariance_RLS(benchmark::State& state) { updates<adaptive::CovarianceHagglundEstimator>(state); }
BENCHMARK(BM_Covariance_RLS)->Arg(4)->Arg(20)->Arg(40)->Complexity(benchmark::oNSquared);

}  // namespace

BENCHMARK_MAIN();
