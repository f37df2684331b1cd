// The CVDN Navigation-from-Dialog-History format (NDH_<split>.json): one instance per
// dialog turn. Fields read: inst_idx, scan, target, dialog_history [{nav_idx, role
// ("navigator"|"oracle"), message}], nav_history (viewpoints the navigator walked before this
// turn), planner_path (the oracle's shortest path from the current position), player_path (the
// navigator's actual path from the current position), start_pano {heading (radians),
// elevation (not radians in CVDN; ignored by its environment), pano}, end_panos (the goal
// room's viewpoints). Optional: nav_history (VALAN's files omit it), game_idx, nav_camera and the CVDN quality and
// R2R_* scores; those and any unknown field are kept in `extra` for a lossless round trip.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::sim {

struct DialogTurn {
  int nav_idx = 0;   // index into the navigator's path at which the turn was spoken
  std::string role;  // "navigator" (a question) or "oracle" (an answer)
  std::string message;
};

struct StartPano {
  double heading = 0.0;
  double elevation = 0.0;
  std::string pano;
};

struct NdhEntry {
  long long inst_idx = 0;
  std::string scan;
  std::string target;
  std::vector<DialogTurn> dialog_history;
  std::vector<std::string> nav_history;
  std::vector<std::string> planner_path;
  std::vector<std::string> player_path;
  StartPano start_pano;
  std::vector<std::string> end_panos;
  nlohmann::json extra = nlohmann::json::object();
};

// Throws emnav::Error naming `file`, the entry index and the field for missing or wrongly
// typed fields, an unknown role, empty paths or end_panos, or a repeated inst_idx.
std::vector<NdhEntry> parseNdh(const nlohmann::json& doc, const std::string& file);
std::vector<NdhEntry> readNdh(const std::filesystem::path& file);

nlohmann::json ndhToJson(const NdhEntry& e);
void writeNdh(const std::filesystem::path& file, const std::vector<NdhEntry>& entries);  // atomic

}  // namespace emnav::sim
