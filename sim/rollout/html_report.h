// The static HTML over a rollout (no server, no network: open OUT/index.html from disk):
// index.html is a table of the episodes, sortable by clicking a column header (the rows are
// plain HTML, so the table also reads without JavaScript); each episode's page shows its
// text, metrics and step images with a slider (and arrow keys) to step through them.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::sim {

struct ReportRow {
  std::string id, folder, task, scan;  // folder: relative to index.html
  int steps = 0;
  double sr = 0, spl = 0, progress = 0, pl = 0, ne = 0;
  bool ndh = false;
};

std::string htmlEscape(const std::string& s);
std::string indexHtml(const std::vector<ReportRow>& rows, const std::string& title);
// `episode` is the episode.json content; image paths are relative to the page.
std::string episodeHtml(const nlohmann::json& episode);

}  // namespace emnav::sim
