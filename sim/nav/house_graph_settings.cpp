#include "sim/nav/house_graph_settings.h"

#include "assets/core/error.h"

#include <fstream>
#include <sstream>

namespace emnav::sim {

namespace fs = std::filesystem;

namespace {

// "key value" for every leaf of `after` that differs from `before` ("agent.radius 0.2").
void changedLeaves(const nlohmann::json& before, const nlohmann::json& after, const std::string& prefix,
                   std::vector<std::string>& out) {
  for (auto it = after.begin(); it != after.end(); ++it) {
    const std::string key = prefix + it.key();
    const nlohmann::json& was = before.contains(it.key()) ? before.at(it.key()) : nlohmann::json();
    if (it->is_object()) {
      changedLeaves(was.is_object() ? was : nlohmann::json::object(), *it, key + ".", out);
    } else if (*it != was) {
      std::ostringstream s;
      s << key << " ";
      if (it->is_string())
        s << it->get<std::string>();
      else if (it->is_number_float())
        s << it->get<double>();  // 6 digits: the float fields' 0.44, not 0.4399999976158142
      else
        s << it->dump();
      out.push_back(s.str());
    }
  }
}

}  // namespace

nlohmann::json importedHouseGraphSettings() {
  return {{"cover_ratio", 0.44}, {"passage_spots", true}, {"agent", {{"radius", 0.23}}}};
}

std::vector<std::string> applyHouseGraphSettings(const fs::path& mesh, GraphBuilderConfig& cfg) {
  if (mesh.filename() != "house.glb") return {};
  const fs::path info_path = mesh.parent_path() / "house.json";
  std::ifstream in(info_path);
  if (!in) return {};
  nlohmann::json info;
  try {
    in >> info;
  } catch (const nlohmann::json::exception& e) {
    throw Error(info_path.string(), std::string("not valid JSON: ") + e.what());
  }
  if (!info.is_object() || !info.contains("graph_settings")) return {};
  GraphBuilderConfig read = cfg;
  readFields(info.at("graph_settings"), info_path.string() + ": graph_settings", read);
  std::vector<std::string> applied = changedSettings(cfg, read);
  cfg = read;
  return applied;
}

std::vector<std::string> changedSettings(const GraphBuilderConfig& before, const GraphBuilderConfig& after) {
  std::vector<std::string> out;
  changedLeaves(before.toJson(), after.toJson(), "", out);
  return out;
}

}  // namespace emnav::sim
