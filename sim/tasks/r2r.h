// The Room-to-Room episode format (R2R_<split>.json): a list of paths, each with three
// instructions. Fields: distance (metres, absent in the test split), scan, path_id, path
// (viewpoint ids, start first; the test split keeps only the start), heading (radians, start
// heading), instructions. Unknown fields (VALAN's "label", ...) are kept in `extra` so that a
// file read and written again is unchanged.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace emnav::sim {

struct R2REntry {
  std::optional<double> distance;
  std::string scan;
  long long path_id = 0;
  std::vector<std::string> path;
  double heading = 0.0;
  std::vector<std::string> instructions;
  nlohmann::json extra = nlohmann::json::object();
};

// Throws emnav::Error naming `file`, the entry index and the field for missing or wrongly
// typed fields, an empty path, or a repeated path_id.
std::vector<R2REntry> parseR2R(const nlohmann::json& doc, const std::string& file);
std::vector<R2REntry> readR2R(const std::filesystem::path& file);

nlohmann::json r2rToJson(const R2REntry& e);
void writeR2R(const std::filesystem::path& file, const std::vector<R2REntry>& entries);  // atomic

}  // namespace emnav::sim
