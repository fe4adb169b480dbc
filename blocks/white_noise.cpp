// WhiteNoise: Gaussian samples N(mean, stddev^2) per element, a new value at each sample hit.
#include <cmath>
#include <random>

#include "block_util.hpp"
#include "std_blocks.hpp"

namespace superblock::stdblocks {
namespace {

class WhiteNoise final : public Block {
 public:
  explicit WhiteNoise(const Params& p) : seed_(p.integer("seed")) {
    const int n = std::max(1, commonLength(p, {"stddev", "mean"}));
    stddev_ = broadcast(p.vector("stddev"), n);
    mean_ = broadcast(p.vector("mean"), n);
    for (int i = 0; i < n; ++i)
      if (!(stddev_(i) >= 0.0))
        p.fail("stddev", "stddev" + (n > 1 ? "[" + std::to_string(i) + "]" : std::string()) + " is " +
                             num(stddev_(i)) + "; a standard deviation must be >= 0");
    if (seed_ < -1) p.fail("seed", "seed is " + std::to_string(seed_) + "; give a seed >= 0, or -1 to derive it from the run seed and the block path");
    addOutput("y", n);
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

  nlohmann::json metrics() const override {
    nlohmann::json m = {{"samples", samples_}};
    if (samples_ > 0) {
      const double n = static_cast<double>(samples_);
      nlohmann::json mean = nlohmann::json::array(), sd = nlohmann::json::array();
      for (Eigen::Index i = 0; i < sum_.size(); ++i) {
        const double mu = sum_(i) / n;
        mean.push_back(mu);
        sd.push_back(samples_ > 1 ? std::sqrt(std::max(0.0, (sum_sq_(i) - n * mu * mu) / (n - 1))) : 0.0);
      }
      m["sample_mean"] = mean;
      m["sample_stddev"] = sd;
    }
    return m;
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
  bool silent_ = false;

  long seed_;
  Eigen::VectorXd stddev_, mean_, value_, sum_, sum_sq_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  long samples_ = 0;
};

}  // namespace

void registerWhiteNoise(Registry& registry) {
  BlockTypeInfo info;
  info.type = "WhiteNoise";
  info.category = "sources";
  info.doc = "Discrete Gaussian white noise: at every sample hit each element is an independent "
             "N(mean, stddev^2) sample, held until the next hit. The generator is a "
             "std::mt19937_64 seeded with `seed`, or, when seed is -1, with the stream seed that the "
             "engine derives from the run seed and the block path (so runs are reproducible and "
             "blocks are independent). Width = common length of stddev and mean.";
  info.params = {
      param("stddev", ParamKind::Vector, 1.0, "", "standard deviation, >= 0 (scalar or per element)"),
      param("mean", ParamKind::Vector, 0.0, "", "mean (scalar or per element)"),
      param("seed", ParamKind::Integer, -1, "", "generator seed >= 0; -1 derives it from the run seed and the block path"),
  };
  info.outputs = {{"y", -1, "the noise sample of the current hit"}};
  info.sample_time = SampleTimeRule::Discrete;
  info.feedthrough = "none (no inputs)";
  info.states = "none (generator state is internal)";
  info.metrics = {{"samples", "number of samples drawn at hits"},
                  {"sample_mean", "per element, mean of the samples output"},
                  {"sample_stddev", "per element, sample standard deviation of the samples output"}};
  info.example = {{"id", "gust"}, {"type", "WhiteNoise"}, {"sample_time", 0.01}, {"params", {{"stddev", 0.5}, {"seed", 42}}}};
  info.create = [](const Params& p) { return std::make_unique<WhiteNoise>(p); };
  registry.add(std::move(info));
}

}  // namespace superblock::stdblocks
