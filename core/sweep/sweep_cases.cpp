// Case k of a sweep: its grid point, its Monte Carlo draws and its run seed, from k alone.
#include <cmath>
#include <numbers>

#include "superblock/host/random.hpp"
#include "superblock/host/sweep.hpp"

namespace superblock::sweep {

namespace {

constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ull;

// SplitMix64 as a generator: state advances by the golden gamma, outputs through the mixer.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    const std::uint64_t out = splitmix64(state_);  // splitmix64() adds the gamma itself
    state_ += kGamma;
    return out;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

}  // namespace

std::uint64_t caseSeed(std::uint64_t base_seed, std::size_t k) {
  return splitmix64(base_seed + static_cast<std::uint64_t>(k) * kGamma);
}

Case caseAt(const SweepSpec& spec, std::size_t k) {
  Case c;
  c.index = k;
  // Grid point: odometer with the last grid variable fastest; the Monte Carlo run fastest of all.
  std::size_t rest = k / spec.runs;
  std::vector<std::size_t> idx(spec.grid.size());
  for (std::size_t g = spec.grid.size(); g-- > 0;) {
    idx[g] = rest % spec.grid[g].values.size();
    rest /= spec.grid[g].values.size();
  }
  for (std::size_t g = 0; g < spec.grid.size(); ++g)
    c.variables.emplace_back(spec.grid[g].name, spec.grid[g].values[idx[g]]);
  if (!spec.monte_carlo) return c;
  c.seed = caseSeed(spec.base_seed, k);
  SplitMix64 rng(*c.seed ^ fnv1a64("monte_carlo"));
  for (const SweepVariable& v : spec.random) {
    double x;
    if (v.draw.kind == Draw::Kind::Uniform) {
      x = v.draw.a + (v.draw.b - v.draw.a) * rng.uniform();
    } else {
      const double u1 = rng.uniform(), u2 = rng.uniform();
      x = v.draw.a + v.draw.b * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    c.variables.emplace_back(v.name, x);
  }
  return c;
}

std::string caseFolder(std::size_t k, std::size_t count) {
  const std::size_t width = std::to_string(count > 0 ? count - 1 : 0).size();
  std::string s = std::to_string(k);
  return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
}

}  // namespace superblock::sweep
