#include "sim/tasks/ndh.h"

#include "assets/core/atomic_file.h"
#include "sim/tasks/task_json.h"

#include <unordered_set>

namespace emnav::sim {

namespace {
const char* const kNdhFields[] = {"inst_idx",     "scan",        "target",     "dialog_history", "nav_history",
                                  "planner_path", "player_path", "start_pano", "end_panos"};
}

std::vector<NdhEntry> parseNdh(const nlohmann::json& doc, const std::string& file) {
  const auto& list = expectList(doc, file);
  std::vector<NdhEntry> out;
  out.reserve(list.size());
  std::unordered_set<long long> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EntryReader r(list[i], file, i);
    NdhEntry e;
    e.inst_idx = r.integer("inst_idx");
    e.scan = r.str("scan");
    e.target = r.str("target");
    for (const auto& t : r.objectList("dialog_history")) {
      DialogTurn d;
      d.nav_idx = int(t.integer("nav_idx"));
      d.role = t.str("role");
      if (d.role != "navigator" && d.role != "oracle")
        t.fail("role", "expected \"navigator\" or \"oracle\", got \"" + d.role + "\"");
      d.message = t.str("message");
      e.dialog_history.push_back(std::move(d));
    }
    if (r.has("nav_history")) e.nav_history = r.strList("nav_history");  // VALAN's NDH files omit it
    e.planner_path = r.strList("planner_path");
    if (e.planner_path.empty()) r.fail("planner_path", "empty");
    e.player_path = r.strList("player_path");
    if (e.player_path.empty()) r.fail("player_path", "empty");
    const EntryReader sp = r.object("start_pano");
    e.start_pano.heading = sp.num("heading");
    e.start_pano.elevation = sp.num("elevation");
    e.start_pano.pano = sp.str("pano");
    e.end_panos = r.strList("end_panos");
    if (e.end_panos.empty()) r.fail("end_panos", "empty (the goal region needs at least one viewpoint)");
    if (!ids.insert(e.inst_idx).second) r.fail("inst_idx", "repeats inst_idx " + std::to_string(e.inst_idx));
    e.extra = r.otherFields(kNdhFields);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<NdhEntry> readNdh(const std::filesystem::path& file) { return parseNdh(readJson(file), file.string()); }

nlohmann::json ndhToJson(const NdhEntry& e) {
  nlohmann::json j = nlohmann::json::object();
  j["inst_idx"] = e.inst_idx;
  j["scan"] = e.scan;
  j["target"] = e.target;
  j["dialog_history"] = nlohmann::json::array();
  for (const auto& d : e.dialog_history)
    j["dialog_history"].push_back({{"nav_idx", d.nav_idx}, {"role", d.role}, {"message", d.message}});
  j["nav_history"] = e.nav_history;
  j["planner_path"] = e.planner_path;
  j["player_path"] = e.player_path;
  j["start_pano"] = {
      {"heading", e.start_pano.heading}, {"elevation", e.start_pano.elevation}, {"pano", e.start_pano.pano}};
  j["end_panos"] = e.end_panos;
  for (auto it = e.extra.begin(); it != e.extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

void writeNdh(const std::filesystem::path& file, const std::vector<NdhEntry>& entries) {
  nlohmann::json doc = nlohmann::json::array();
  for (const auto& e : entries) doc.push_back(ndhToJson(e));
  writeJsonAtomic(file, doc, 2);
}

}  // namespace emnav::sim
