// A seeded random source whose draws are identical on every platform and standard library:
// std::mt19937_64's output sequence is fixed by the standard, but std::uniform_*_distribution
// are not, so the distributions are implemented here (53-bit floats, unbiased integers by
// rejection). Houses must be byte-identical for a seed everywhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace emnav::scenes {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : eng_(seed) {}

  std::uint64_t next() { return eng_(); }
  // Uniform in [0, 1).
  double uniform() { return double(eng_() >> 11) * (1.0 / 9007199254740992.0); }
  float uniform(float lo, float hi) { return lo + float(uniform() * double(hi - lo)); }
  // Uniform integer in [lo, hi] (inclusive), unbiased.
  int uniformInt(int lo, int hi) {
    if (hi <= lo) return lo;
    const std::uint64_t span = std::uint64_t(std::int64_t(hi) - lo) + 1;
    const std::uint64_t limit = (~std::uint64_t(0)) - ((~std::uint64_t(0)) % span);
    std::uint64_t x;
    do x = eng_();
    while (x >= limit);
    return lo + int(x % span);
  }
  bool chance(double p) { return uniform() < p; }
  template <typename T>
  const T& pick(const std::vector<T>& v) {
    return v[std::size_t(uniformInt(0, int(v.size()) - 1))];
  }
  // Index drawn with probability proportional to weights (all >= 0, not all 0).
  int weighted(const std::vector<double>& w) {
    double total = 0;
    for (double x : w) total += x;
    double r = uniform() * total;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (r < w[i]) return int(i);
      r -= w[i];
    }
    return int(w.size()) - 1;
  }
  template <typename T>
  void shuffle(std::vector<T>& v) {  // Fisher-Yates with our own integers
    for (int i = int(v.size()) - 1; i > 0; --i) std::swap(v[std::size_t(i)], v[std::size_t(uniformInt(0, i))]);
  }
  // An independent child stream (for one house, one room, one object).
  Rng fork(std::uint64_t salt) { return Rng(mix(eng_() ^ (salt * 0x9E3779B97F4A7C15ull))); }

  // SplitMix64 finaliser: spreads nearby seeds (seed, seed + 1, ...) over the state space.
  static std::uint64_t mix(std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::mt19937_64 eng_;
};

}  // namespace emnav::scenes
