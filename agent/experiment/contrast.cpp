#include "agent/experiment/contrast.h"

#include "agent/experiment/student_t.h"
#include "assets/core/check.h"

#include <cmath>
#include <limits>
#include <map>

namespace emnav::agent {

namespace {

// The houses' episode weights, summing to 1.
std::vector<double> houseWeights(const ContrastTerm& t) {
  double total = 0;
  for (double n : t.episodes) total += n;
  std::vector<double> w;
  for (double n : t.episodes) w.push_back(n / total);
  return w;
}

// Per seed, the term's episode-weighted mean over its houses.
std::vector<double> seedMeans(const ContrastTerm& t) {
  const std::vector<double> w = houseWeights(t);
  std::vector<double> out;
  for (const auto& row : t.values) {
    double m = 0;
    for (std::size_t h = 0; h < row.size(); ++h) m += w[h] * row[h];
    out.push_back(m);
  }
  return out;
}

// Per house, the term's mean over its seeds.
std::vector<double> houseMeans(const ContrastTerm& t) {
  std::vector<double> out(t.episodes.size(), 0.0);
  for (const auto& row : t.values)
    for (std::size_t h = 0; h < row.size(); ++h) out[h] += row[h] / double(t.values.size());
  return out;
}

// The seed x house residual mean square of the term's two-way table (0 with one seed or house).
double residualMeanSquare(const ContrastTerm& t) {
  const std::size_t S = t.values.size(), H = t.episodes.size();
  if (S < 2 || H < 2) return 0;
  std::vector<double> seed_mean(S, 0.0);
  const std::vector<double> house_mean = houseMeans(t);
  double grand = 0;
  for (std::size_t s = 0; s < S; ++s) {
    for (double v : t.values[s]) seed_mean[s] += v / double(H);
    grand += seed_mean[s] / double(S);
  }
  double ss = 0;
  for (std::size_t s = 0; s < S; ++s)
    for (std::size_t h = 0; h < H; ++h) {
      const double r = t.values[s][h] - seed_mean[s] - house_mean[h] + grand;
      ss += r * r;
    }
  return ss / double((S - 1) * (H - 1));
}

double sampleVariance(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::infinity();
  double mean = 0;
  for (double x : v) mean += x / double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return ss / double(v.size() - 1);
}

// A variance component and its degrees of freedom.
struct Component {
  double variance = 0, df = 1;
};

// Per seed group: the variance of the mean over seeds of the group's per-seed contrast.
std::vector<Component> seedComponents(const std::vector<ContrastTerm>& terms) {
  std::map<int, std::vector<double>> per_seed;  // group -> contrast per seed
  for (const auto& t : terms) {
    const std::vector<double> m = seedMeans(t);
    auto& c = per_seed[t.seed_group];
    if (c.empty()) c.assign(m.size(), 0.0);
    for (std::size_t s = 0; s < m.size(); ++s) c[s] += t.weight * m[s];
  }
  std::vector<Component> out;
  for (const auto& [g, c] : per_seed) out.push_back({sampleVariance(c) / double(c.size()), double(c.size()) - 1});
  return out;
}

// Per house group: the variance of the weighted mean of the per-house contrasts that the houses
// add: their weighted spread, minus what the seed x house interaction adds to it. Its degrees
// of freedom are Satterthwaite's for that difference (the spread's houses - 1, each term's
// (seeds - 1)(houses - 1)), at least 1. None when the difference is not positive: the houses
// then add nothing that the seeds' spread does not already hold.
std::vector<Component> houseComponents(const std::vector<ContrastTerm>& terms) {
  struct Group {
    std::vector<double> weights, contrast;
    std::vector<Component> interaction;  // per term: w^2 MS_res / S, df (S - 1)(H - 1)
  };
  std::map<int, Group> groups;
  for (const auto& t : terms) {
    Group& g = groups[t.house_group];
    if (g.weights.empty()) g.weights = houseWeights(t), g.contrast.assign(t.episodes.size(), 0.0);
    const std::vector<double> m = houseMeans(t);
    for (std::size_t h = 0; h < m.size(); ++h) g.contrast[h] += t.weight * m[h];
    const double S = double(t.values.size()), H = double(t.episodes.size());
    if (S > 1 && H > 1) g.interaction.push_back({t.weight * t.weight * residualMeanSquare(t) / S, (S - 1) * (H - 1)});
  }
  std::vector<Component> out;
  for (const auto& [k, g] : groups) {
    const std::size_t H = g.weights.size();
    if (H < 2) continue;  // one house: no spread to estimate (its seeds still are)
    double mean = 0, sum_w2 = 0;
    for (std::size_t h = 0; h < H; ++h) mean += g.weights[h] * g.contrast[h], sum_w2 += g.weights[h] * g.weights[h];
    double ss = 0;
    for (std::size_t h = 0; h < H; ++h) ss += g.weights[h] * (g.contrast[h] - mean) * (g.contrast[h] - mean);
    const double spread = sum_w2 * ss / (1 - sum_w2);  // unbiased for weighted houses
    double net = spread, denominator = spread * spread / (double(H) - 1);
    for (const Component& c : g.interaction) {
      const double part = sum_w2 * c.variance;
      net -= part, denominator += part * part / c.df;
    }
    if (net > 0) out.push_back({net, std::max(1.0, net * net / denominator)});
  }
  return out;
}

}  // namespace

ContrastInterval contrastInterval(const std::vector<ContrastTerm>& terms, double level) {
  EMNAV_CHECK(!terms.empty() && level > 0 && level < 1, "a contrast needs terms and a level in (0, 1)");
  std::map<int, std::size_t> houses_of, seeds_of;
  ContrastInterval out;
  for (const auto& t : terms) {
    EMNAV_CHECK(!t.values.empty() && !t.episodes.empty(), "a term needs seeds and houses");
    for (const auto& row : t.values) EMNAV_CHECK(row.size() == t.episodes.size(), "a value per house");
    auto [h, new_h] = houses_of.emplace(t.house_group, t.episodes.size());
    EMNAV_CHECK(new_h || h->second == t.episodes.size(), "one house count per house group");
    auto [s, new_s] = seeds_of.emplace(t.seed_group, t.values.size());
    EMNAV_CHECK(new_s || s->second == t.values.size(), "one seed count per seed group");
    const std::vector<double> m = seedMeans(t);
    double mean = 0;
    for (double v : m) mean += v / double(m.size());
    out.estimate += t.weight * mean;
  }
  std::vector<Component> parts = seedComponents(terms);
  for (const Component& c : houseComponents(terms)) parts.push_back(c);
  double variance = 0, denominator = 0;
  for (const Component& c : parts) {
    variance += c.variance;
    denominator += c.variance * c.variance / c.df;  // Satterthwaite
  }
  out.standard_error = std::sqrt(variance);
  if (!std::isfinite(variance)) {
    out.lo = -std::numeric_limits<double>::infinity(), out.hi = std::numeric_limits<double>::infinity();
    return out;
  }
  out.degrees_of_freedom = denominator > 0 ? variance * variance / denominator : 1e9;
  const double t = studentTQuantile(0.5 + level / 2, out.degrees_of_freedom);
  out.lo = out.estimate - t * out.standard_error;
  out.hi = out.estimate + t * out.standard_error;
  return out;
}

std::string comparisonVerdict(const ContrastInterval& ci) {
  if (ci.lo > 0) return "holds";
  if (ci.hi < 0) return "reversed";
  return "not resolved";
}

std::string claimVerdict(const std::vector<std::string>& verdicts) {
  int holds = 0, reversed = 0;
  for (const auto& v : verdicts) holds += v == "holds", reversed += v == "reversed";
  const int n = int(verdicts.size());
  if (n > 0 && holds == n) return "holds";
  if (n > 0 && reversed == n) return "reversed";
  if (holds > 0 && reversed > 0) return "mixed";
  return "not resolved";
}

}  // namespace emnav::agent
