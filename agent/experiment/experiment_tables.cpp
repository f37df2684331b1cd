#include "agent/experiment/experiment_tables.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace emnav::agent {

namespace {

bool isPercent(const std::string& metric) { return metric == "sr" || metric == "spl"; }
double shown(const std::string& metric, double v) { return isPercent(metric) ? 100 * v : v; }

std::string fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int digitsOf(const std::string& metric) { return isPercent(metric) ? 1 : 2; }

std::string paperCell(const std::optional<double>& v, int digits) { return v ? fixed(*v, digits) : "–"; }

// The houses a split x task was scored on (per-house rows), sorted, with their episode counts.
std::vector<std::pair<std::string, double>> housesOf(const std::vector<ResultRow>& rows, const std::string& split,
                                                     const std::string& task) {
  std::map<std::string, double> h;
  for (const auto& r : rows)
    if (r.agent == "agent" && r.split == split && r.task == task && r.house != "*") h[r.house] = r.episodes;
  return {h.begin(), h.end()};
}

// A term's values [seed][house]; empty when the configuration has no rows. A seed without a
// row for one of the split's houses, or a row without the metric, is an error naming them: a
// missing value is never read as 0.
ContrastTerm term(const std::vector<ResultRow>& rows, const std::string& source, const std::string& config,
                  const std::string& split, const std::string& task, const std::string& metric, double weight,
                  int house_group, int seed_group) {
  ContrastTerm t;
  t.weight = weight, t.house_group = house_group, t.seed_group = seed_group;
  const auto houses = housesOf(rows, split, task);
  std::map<std::string, std::size_t> index;
  for (const auto& [h, n] : houses) index[h] = t.episodes.size(), t.episodes.push_back(n);
  std::map<int, std::vector<double>> by_seed;
  std::map<int, std::vector<bool>> seen;
  const std::string what = "configuration " + config + ", " + split + " " + task;
  for (const auto& r : rows) {
    if (r.agent != "agent" || r.config != config || r.split != split || r.task != task || r.house == "*") continue;
    auto& v = by_seed[r.seed];
    auto& have = seen[r.seed];
    v.resize(houses.size(), 0.0), have.resize(houses.size(), false);
    const auto m = r.metrics.find(metric);
    if (m == r.metrics.end())
      throw Error(source, what + ", seed " + std::to_string(r.seed) + ", house " + r.house + ": no '" + metric + "'");
    v[index.at(r.house)] = shown(metric, m->second);
    have[index.at(r.house)] = true;
  }
  for (const auto& [s, have] : seen)
    for (std::size_t h = 0; h < have.size(); ++h)
      if (!have[h]) throw Error(source, what + ", seed " + std::to_string(s) + ": no row for house " + houses[h].first);
  for (auto& [s, v] : by_seed) t.values.push_back(std::move(v));
  return t;
}

}  // namespace

std::vector<std::pair<int, double>> seedValues(const std::vector<ResultRow>& rows, const std::string& config,
                                               const std::string& split, const std::string& task,
                                               const std::string& metric) {
  std::map<int, double> v;
  for (const auto& r : rows)
    if (r.agent == "agent" && r.config == config && r.split == split && r.task == task && r.house == "*") {
      const auto m = r.metrics.find(metric);
      if (m != r.metrics.end()) v[r.seed] = m->second;
    }
  return {v.begin(), v.end()};
}

std::string formatCell(const std::vector<std::pair<int, double>>& values, const std::string& metric) {
  if (values.empty()) return "not yet run";
  const int d = digitsOf(metric);
  double mean = 0;
  for (const auto& [s, v] : values) mean += shown(metric, v) / double(values.size());
  double ss = 0;
  for (const auto& [s, v] : values) ss += (shown(metric, v) - mean) * (shown(metric, v) - mean);
  const double sd = values.size() > 1 ? std::sqrt(ss / double(values.size() - 1)) : 0.0;
  std::string per;
  for (const auto& [s, v] : values) per += (per.empty() ? "" : ", ") + fixed(shown(metric, v), d);
  return fixed(mean, d) + " ± " + fixed(sd, d) + " (" + per + ")";
}

std::optional<ContrastInterval> compare(const std::vector<ResultRow>& rows, const Comparison& c,
                                        const TablesOptions& o) {
  // Seed groups: one per configuration; house groups: one per split.
  const int better = 0, worse = 1, seen = 0, test = 1;
  std::vector<ContrastTerm> terms;
  if (c.split == "gap") {
    // gap(worse) - gap(better), gap = val_seen - test: positive when `better` has the smaller gap.
    terms = {term(rows, o.source, c.worse, "val_seen", c.task, c.metric, +1, seen, worse),
             term(rows, o.source, c.worse, "test", c.task, c.metric, -1, test, worse),
             term(rows, o.source, c.better, "val_seen", c.task, c.metric, -1, seen, better),
             term(rows, o.source, c.better, "test", c.task, c.metric, +1, test, better)};
  } else {
    terms = {term(rows, o.source, c.better, c.split, c.task, c.metric, +1, test, better),
             term(rows, o.source, c.worse, c.split, c.task, c.metric, -1, test, worse)};
  }
  for (const auto& t : terms)
    if (t.values.empty() || t.episodes.empty()) return std::nullopt;
  return contrastInterval(terms);
}

std::string experimentTables(const std::vector<ResultRow>& rows, const Plan& plan, const TablesOptions& o) {
  std::string md = "# `emnav experiment --plan " + plan.name + "`\n\n" + plan.about + ".\n\n";
  std::set<int> seeds;
  std::map<std::string, std::set<std::string>> houses;
  for (const auto& r : rows) {
    if (r.agent == "agent") seeds.insert(r.seed);
    if (r.house != "*") houses[r.split].insert(r.house);
  }
  std::string seed_list;
  for (int s : seeds) seed_list += (seed_list.empty() ? "" : ", ") + std::to_string(s);
  md += "Seeds: " + (seed_list.empty() ? std::string("none yet") : seed_list) + ". Evaluation houses:";
  for (const auto& [split, h] : houses) md += " " + split + " " + std::to_string(h.size()) + ";";
  md += " every figure is a mean ± standard deviation over seeds, with the per-seed values in brackets.\n\n";

  struct Column {
    std::string task, metric, split;
  };
  const std::vector<Column> cols = {
      {"vln", "sr", "val_seen"},         {"vln", "sr", "val_unseen"}, {"vln", "sr", "test"},
      {"vln", "spl", "val_unseen"},      {"vln", "spl", "test"},      {"ndh", "progress", "val_seen"},
      {"ndh", "progress", "val_unseen"}, {"ndh", "progress", "test"}};
  auto baseline = [&](const std::string& agent, const Column& c) -> std::string {
    for (const auto& r : rows)
      if (r.agent == agent && r.split == c.split && r.task == c.task && r.house == "*" && r.metrics.count(c.metric))
        return fixed(shown(c.metric, r.metrics.at(c.metric)), digitsOf(c.metric));
    return "–";
  };
  for (const auto& t : plan.tables) {
    md += "## " + t.title + "\n\n" + t.note + "\n\n| strategy |";
    for (const auto& c : cols)
      md += " " + std::string(c.task == "vln" ? (c.metric == "sr" ? "VLN SR %" : "VLN SPL %") : "NDH progress m") +
            " " + c.split + " |";
    md += " paper VLN SR seen / unseen | paper SPL unseen | paper NDH seen / unseen |\n|---|";
    for (std::size_t i = 0; i < cols.size() + 3; ++i) md += "---|";
    md += "\n";
    for (const auto& row : t.rows) {
      md += "| " + row.label + " |";
      for (const auto& c : cols) {
        const std::string& config = c.task == "vln" ? row.vln : row.ndh;
        md += " " + formatCell(seedValues(rows, config, c.split, c.task, c.metric), c.metric) + " |";
      }
      const PaperFigures& p = row.paper;
      md += " " + paperCell(p.vln_sr_seen, 2) + " / " + paperCell(p.vln_sr_unseen, 2) + " | " +
            paperCell(p.vln_spl_unseen, 2) + " | " + paperCell(p.ndh_seen, 2) + " / " + paperCell(p.ndh_unseen, 2) +
            " |\n";
    }
    for (const char* agent : {"random", "shortest"}) {
      md += std::string("| ") + agent + " agent |";
      for (const auto& c : cols) md += " " + baseline(agent, c) + " |";
      md += std::string(" – / – | – | – / ") + (std::string(agent) == "random" ? "1.09" : "9.58") + " |\n";
    }
    md += "\n";
  }

  md += "## Claims\n\n";
  md +=
      "Difference of means (better minus worse; for the gap, the worse strategy's val_seen - test gap minus the "
      "better one's), a 95 % interval for new seeds on new houses (seeds, houses and their interaction, a t quantile "
      "at Satterthwaite's degrees of freedom; agent/experiment/contrast.h) and the verdict: \"holds\" when the "
      "interval lies above 0, \"reversed\" below, else \"not resolved\". A claim holds when every comparison "
      "holds, is reversed when every one is reversed, is mixed when at least one holds and one is reversed, and is "
      "otherwise not resolved. SR and SPL in percentage points, progress in m.\n\n";
  for (int id : plan.claims) {
    const Claim* claim = nullptr;
    for (const auto& c : claims())
      if (c.id == id) claim = &c;
    if (!claim) continue;
    std::string table, overall;
    std::vector<std::string> verdicts;
    int missing = 0;
    for (const auto& cmp : claim->comparisons) {
      const auto ci = compare(rows, cmp, o);
      const std::string what = configurationNamed(cmp.better).label + " vs " + configurationNamed(cmp.worse).label +
                               ", " + (cmp.task == "vln" ? "VLN " : "NDH ") + cmp.metric + ", " +
                               (cmp.split == "gap" ? "seen-unseen gap" : cmp.split);
      if (!ci) {
        ++missing;
        table += "| " + what + " | not yet run | | |\n";
        continue;
      }
      const std::string v = comparisonVerdict(*ci);
      verdicts.push_back(v);
      const int d = digitsOf(cmp.metric);
      table += "| " + what + " | " + fixed(ci->estimate, d) + " | [" + fixed(ci->lo, d) + ", " + fixed(ci->hi, d) +
               "] | " + v + " |\n";
    }
    overall = missing ? "not yet run" : claimVerdict(verdicts);
    md += "### Claim " + std::to_string(id) + ": " + claim->text + " — " + overall + "\n\n";
    md += "| comparison | difference | 95 % interval | verdict |\n|---|---|---|---|\n" + table + "\n";
  }
  return md;
}

}  // namespace emnav::agent
