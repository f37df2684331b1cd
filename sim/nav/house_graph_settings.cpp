#include "sim/nav/house_graph_settings.h"

#include "assets/core/error.h"
#include "assets/core/json_fields.h"

#include <fstream>
#include <sstream>

namespace emnav::sim {

namespace fs = std::filesystem;

nlohmann::json importedHouseGraphSettings() { return {{"cover_ratio", 0.44}}; }

std::vector<std::string> applyHouseGraphSettings(const fs::path& mesh, GraphBuilderConfig& cfg,
                                                 const std::set<std::string>& keep) {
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
  const std::string where = info_path.string() + ": graph_settings";
  JsonFields f(info.at("graph_settings"), where);
  std::vector<std::string> applied;
  auto field = [&](const char* key, float& value, float lo, float hi) {
    if (keep.count(key)) {
      f.sub(key);  // known, but the flag wins
      return;
    }
    const float before = value;
    f.get(key, value);
    if (!(value >= lo && value <= hi))
      throw Error(where,
                  std::string("'") + key + "' must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    if (value != before) {
      std::ostringstream s;
      s << key << " " << value;
      applied.push_back(s.str());
    }
  };
  field("cover_ratio", cfg.cover_ratio, 0.2f, 2.0f);
  field("spacing", cfg.spacing, 0.5f, 10.0f);
  f.finish();
  return applied;
}

}  // namespace emnav::sim
