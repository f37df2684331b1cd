#include "agent/experiment/bootstrap.h"

#include "assets/core/check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace emnav::agent {

namespace {

// A term's value for drawn seeds and houses: its mean plus the drawn seeds' and the drawn houses'
// deviations from it, each scaled by its inflation (a seed x house interaction is left out).
double termValue(const ContrastTerm& t, const std::vector<int>& seeds, const std::vector<int>& houses,
                 double inflate_seeds, double inflate_houses) {
  const int S = int(t.values.size()), H = int(t.episodes.size());
  // Per seed: its episode-weighted mean over the drawn houses; and the full-data means.
  double total_n = 0;
  for (int h = 0; h < H; ++h) total_n += t.episodes[std::size_t(h)];
  std::vector<double> seed_mean(std::size_t(S), 0.0);
  for (int s = 0; s < S; ++s) {
    double sum = 0;
    for (int h = 0; h < H; ++h) sum += t.episodes[std::size_t(h)] * t.values[std::size_t(s)][std::size_t(h)];
    seed_mean[std::size_t(s)] = sum / total_n;
  }
  double grand = 0;
  for (double m : seed_mean) grand += m / S;
  // House part: the drawn houses' weighted mean of the seed-averaged values, minus the grand mean.
  double hn = 0, hv = 0;
  for (int h : houses) {
    double v = 0;
    for (int s = 0; s < S; ++s) v += t.values[std::size_t(s)][std::size_t(h)] / S;
    hn += t.episodes[std::size_t(h)];
    hv += t.episodes[std::size_t(h)] * v;
  }
  const double house_part = hn > 0 ? hv / hn - grand : 0.0;
  double seed_part = 0;
  for (int s : seeds) seed_part += (seed_mean[std::size_t(s)] - grand) / double(seeds.size());
  return grand + inflate_seeds * seed_part + inflate_houses * house_part;
}

double inflation(int n) { return n > 1 ? std::sqrt(double(n) / double(n - 1)) : 0.0; }

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

BootstrapInterval bootstrapContrast(const std::vector<ContrastTerm>& terms, int replicates, std::uint64_t seed) {
  EMNAV_CHECK(!terms.empty() && replicates > 1, "a contrast needs terms and replicates");
  std::map<int, int> houses_of, seeds_of;  // group -> count
  for (const auto& t : terms) {
    EMNAV_CHECK(!t.values.empty() && !t.episodes.empty(), "a term needs seeds and houses");
    for (const auto& row : t.values) EMNAV_CHECK(row.size() == t.episodes.size(), "a value per house");
    auto [h, new_h] = houses_of.emplace(t.house_group, int(t.episodes.size()));
    EMNAV_CHECK(new_h || h->second == int(t.episodes.size()), "one house count per house group");
    auto [s, new_s] = seeds_of.emplace(t.seed_group, int(t.values.size()));
    EMNAV_CHECK(new_s || s->second == int(t.values.size()), "one seed count per seed group");
  }
  auto contrast = [&](const std::map<int, std::vector<int>>& hd, const std::map<int, std::vector<int>>& sd,
                      bool resampled) {
    double c = 0;
    for (const auto& t : terms) {
      const int S = seeds_of.at(t.seed_group), H = houses_of.at(t.house_group);
      c += t.weight * termValue(t, sd.at(t.seed_group), hd.at(t.house_group), resampled ? inflation(S) : 1.0,
                                resampled ? inflation(H) : 1.0);
    }
    return c;
  };
  auto identity = [](const std::map<int, int>& groups) {
    std::map<int, std::vector<int>> d;
    for (const auto& [g, n] : groups)
      for (int i = 0; i < n; ++i) d[g].push_back(i);
    return d;
  };
  BootstrapInterval out;
  out.estimate = contrast(identity(houses_of), identity(seeds_of), false);
  std::mt19937_64 rng(seed);
  std::vector<double> draws;
  draws.reserve(std::size_t(replicates));
  for (int r = 0; r < replicates; ++r) {
    auto draw = [&](const std::map<int, int>& groups) {
      std::map<int, std::vector<int>> d;
      for (const auto& [g, n] : groups) {
        std::uniform_int_distribution<int> pick(0, n - 1);
        for (int i = 0; i < n; ++i) d[g].push_back(pick(rng));
      }
      return d;
    };
    const auto hd = draw(houses_of);
    const auto sd = draw(seeds_of);
    draws.push_back(contrast(hd, sd, true));
  }
  out.lo = percentile(draws, 0.025);
  out.hi = percentile(draws, 0.975);
  return out;
}

std::string verdict(const BootstrapInterval& ci) {
  if (ci.lo > 0) return "holds";
  if (ci.hi < 0) return "reversed";
  return "not resolved at this size";
}

}  // namespace emnav::agent
