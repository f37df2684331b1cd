#include "agent/experiment/experiment_results.h"

#include "assets/core/error.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace emnav::agent {

namespace {

const std::vector<std::string> kLabels = {"config", "run",   "seed",     "split",    "task",
                                          "agent",  "house", "episodes", "iteration"};

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& resultMetricColumns() {
  static const std::vector<std::string> cols = {"pl",  "ne",  "oracle_error", "sr",   "osr",
                                                "spl", "cls", "ndtw",         "sdtw", "progress"};
  return cols;
}

std::vector<ResultRow> resultRows(const nlohmann::json& report, const ResultRow& base) {
  std::vector<ResultRow> out;
  ResultRow all = base;
  all.house = "*";
  all.episodes = report.value("episodes", 0);
  for (const auto& c : resultMetricColumns())
    if (report.contains(c)) all.metrics[c] = report[c].get<double>();
  out.push_back(all);
  std::map<std::string, ResultRow> houses;
  for (const auto& e : report.value("per_episode", nlohmann::json::array())) {
    ResultRow& h = houses[e.at("scan").get<std::string>()];
    h.episodes += 1;
    for (const auto& c : resultMetricColumns())
      if (e.contains(c)) h.metrics[c] += e[c].get<double>();
  }
  for (auto& [scan, h] : houses) {
    ResultRow r = base;
    r.house = scan, r.episodes = h.episodes;
    for (const auto& [c, sum] : h.metrics) r.metrics[c] = sum / h.episodes;
    out.push_back(std::move(r));
  }
  return out;
}

std::string resultsToCsv(const std::vector<ResultRow>& rows) {
  std::string out;
  for (const auto& l : kLabels) out += l + ",";
  for (const auto& c : resultMetricColumns()) out += c + (c == resultMetricColumns().back() ? "\n" : ",");
  for (const auto& r : rows) {
    out += r.config + "," + r.run + "," + std::to_string(r.seed) + "," + r.split + "," + r.task + "," + r.agent + "," +
           r.house + "," + std::to_string(r.episodes) + "," + std::to_string(r.iteration);
    for (const auto& c : resultMetricColumns()) {
      const auto it = r.metrics.find(c);
      out += "," + (it == r.metrics.end() || std::isnan(it->second) ? std::string() : number(it->second));
    }
    out += "\n";
  }
  return out;
}

std::vector<ResultRow> resultsFromCsv(const std::string& text, const std::string& where) {
  std::istringstream is(text);
  std::string line;
  std::vector<std::string> header = kLabels;
  header.insert(header.end(), resultMetricColumns().begin(), resultMetricColumns().end());
  if (!std::getline(is, line) || splitCsvLine(line) != header)
    throw Error(where, "line 1: not an `emnav experiment` results header");
  std::vector<ResultRow> rows;
  for (int n = 2; std::getline(is, line); ++n) {
    if (line.empty()) continue;
    const auto f = splitCsvLine(line);
    const std::string at = "line " + std::to_string(n) + ": ";
    if (f.size() != header.size())
      throw Error(where, at + std::to_string(f.size()) + " fields, expected " + std::to_string(header.size()));
    ResultRow r;
    try {
      r.config = f[0], r.run = f[1], r.seed = std::stoi(f[2]), r.split = f[3], r.task = f[4], r.agent = f[5];
      r.house = f[6], r.episodes = std::stoi(f[7]), r.iteration = std::stoll(f[8]);
      for (std::size_t i = 0; i < resultMetricColumns().size(); ++i)
        if (!f[kLabels.size() + i].empty()) r.metrics[resultMetricColumns()[i]] = std::stod(f[kLabels.size() + i]);
    } catch (const std::exception&) {
      throw Error(where, at + "a number field is not a number");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace emnav::agent
