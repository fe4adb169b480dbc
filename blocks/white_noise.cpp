// WhiteNoise: Gaussian samples N(mean, stddev^2) per element, a new value at each sample hit.
#include <cmath>
#include <random>

#include "superblock/sdk.hpp"

namespace superblock::stdblocks {
namespace {

class WhiteNoise final : public Block {
 public:
  static auto declare() {
    return Declaration<WhiteNoise>(
               "WhiteNoise", "sources",
               "Discrete Gaussian white noise: at every sample hit each element is an independent "
               "N(mean, stddev^2) sample, held until the next hit. The generator is a "
               "std::mt19937_64 seeded with `seed`, or, when seed is -1, with the stream seed that the "
               "engine derives from the run seed and the block path (so runs are reproducible and "
               "blocks are independent).")
        .param("stddev", &WhiteNoise::stddev_, 1.0, "standard deviation, >= 0 (scalar or per element)")
        .param("mean", &WhiteNoise::mean_, 0.0, "mean (scalar or per element)")
        .param("seed", &WhiteNoise::seed_, -1, "generator seed >= 0; -1 derives it from the run seed and the block path")
        .output("y", "the noise sample of the current hit")
        .width("common length of stddev and mean", [](const WhiteNoise& b) { return b.mean_.size(); })
        .feedthrough(none)
        .metric("samples", &WhiteNoise::samples_, "number of samples drawn at hits")
        .metric("sample_mean", "per element, mean of the samples output", [](const WhiteNoise& b) { return b.sampleMean(); })
        .when("samples > 0", &WhiteNoise::sampled)
        .metric("sample_stddev", "per element, sample standard deviation of the samples output",
                [](const WhiteNoise& b) { return b.sampleStddev(); })
        .when("samples > 0", &WhiteNoise::sampled)
        .sampleTime(SampleTimeRule::Discrete)
        .example(R"({"id": "gust", "sample_time": 0.01, "params": {"stddev": 0.5, "seed": 42}})");
  }

  void setup(const Params& p) {
    const int n = std::max(1, commonLength(p, {"stddev", "mean"}));
    stddev_ = broadcast(stddev_, n);
    mean_ = broadcast(mean_, n);
    for (int i = 0; i < n; ++i)
      if (!(stddev_(i) >= 0.0))
        p.fail("stddev", "stddev" + (n > 1 ? "[" + std::to_string(i) + "]" : std::string()) + " is " +
                             num(stddev_(i)) + "; a standard deviation must be >= 0");
    if (seed_ < -1) p.fail("seed", "seed is " + std::to_string(seed_) + "; give a seed >= 0, or -1 to derive it from the run seed and the block path");
  }

  void initialize(const InitContext& ctx) override {
    rng_.seed(seed_ >= 0 ? static_cast<std::uint64_t>(seed_) : ctx.seed);
    silent_ = (stddev_.array() == 0.0).all() && !mean_.unaryExpr([](double m) { return std::signbit(m); }).any();
    normal_.reset();
    value_.resize(mean_.size());
    sum_ = Eigen::VectorXd::Zero(mean_.size());
    sum_sq_ = Eigen::VectorXd::Zero(mean_.size());
    samples_ = 0;
    draw();
  }

  // The value of this hit was drawn at the previous hit (or in initialize), so repeated output
  // calls within one hit see the same value.
  void output(const StepContext&) override { out(0) = value_; }
  void update(const StepContext&) override {
    sum_ += value_;
    sum_sq_ += value_.cwiseAbs2();
    ++samples_;
    draw();
  }

 private:
  // With every stddev 0 (noise off) and no mean -0, mean + 0 * n is mean + 0.0 for every draw n
  // (+0 + -0 is +0), so nothing is drawn: the same values, and no other block reads the stream.
  void draw() {
    if (silent_) {
      for (Eigen::Index i = 0; i < value_.size(); ++i) value_(i) = mean_(i) + 0.0;
      return;
    }
    for (Eigen::Index i = 0; i < value_.size(); ++i) value_(i) = mean_(i) + stddev_(i) * normal_(rng_);
  }

  static bool sampled(const WhiteNoise& b) { return b.samples_ > 0; }
  double mean(Eigen::Index i) const { return sum_(i) / static_cast<double>(samples_); }
  nlohmann::json sampleMean() const {
    nlohmann::json out = nlohmann::json::array();
    for (Eigen::Index i = 0; i < sum_.size(); ++i) out.push_back(mean(i));
    return out;
  }
  nlohmann::json sampleStddev() const {
    const double n = static_cast<double>(samples_);
    nlohmann::json out = nlohmann::json::array();
    for (Eigen::Index i = 0; i < sum_.size(); ++i) {
      const double mu = mean(i);
      out.push_back(samples_ > 1 ? std::sqrt(std::max(0.0, (sum_sq_(i) - n * mu * mu) / (n - 1))) : 0.0);
    }
    return out;
  }

  bool silent_ = false;
  long seed_ = -1;
  Eigen::VectorXd stddev_, mean_, value_, sum_, sum_sq_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  long samples_ = 0;
};
SUPERBLOCK_BLOCK(WhiteNoise);

}  // namespace
}  // namespace superblock::stdblocks
