#include "tools/import_rooms.h"

#include "assets/region_match.h"
#include "assets/room_contents.h"
#include "assets/room_segmentation.h"
#include "assets/room_zones.h"

#include <cstdio>
#include <set>

namespace emnav::tools {

nlohmann::json segmentImportedRooms(assets::Scene& scene, const std::string& why, std::vector<std::string>* lines) {
  const std::vector<assets::Region> truth = std::move(scene.regions);
  assets::RoomSegmentationReport rep;
  scene.regions = assets::segmentRooms(scene, {}, &rep);
  for (auto& object : scene.objects) object.region = -1;
  assets::assignRegions(scene);
  nlohmann::json j = {{"method", "distance-transform watershed of the walkable floor (assets/room_segmentation.h)"},
                      {"why", why},
                      {"rooms", scene.regions.size()},
                      {"level_z", rep.level_z},
                      {"cell", rep.cell},
                      {"open_dropped", rep.open_dropped},
                      {"small_merged", rep.small_merged},
                      {"narrow_dropped", rep.narrow_dropped}};
  char buf[256];
  std::set<int> levels;  // that hold rooms (a ceiling's top can look like a floor and hold none)
  for (const auto& r : scene.regions) levels.insert(r.level);
  std::snprintf(buf, sizeof buf, "rooms segmented from the walkable floor (%s): %zu rooms on %zu level(s)", why.c_str(),
                scene.regions.size(), levels.size());
  lines->push_back(buf);
  if (truth.empty()) return j;
  const auto matches = assets::matchRooms(truth, scene.regions);
  nlohmann::json m = nlohmann::json::array();
  for (const auto& r : matches) {
    const assets::Region& t = truth[std::size_t(r.truth)];
    const std::string best = r.best >= 0 ? scene.regions[std::size_t(r.best)].name : "-";
    m.push_back({{"true_room", t.name}, {"label", t.label}, {"level", t.level}, {"segment", best}, {"iou", r.iou}});
    std::snprintf(buf, sizeof buf, "  IoU %.3f  %-20s %-14s level %d  best segment %s", r.iou, t.name.c_str(),
                  t.label.c_str(), t.level, best.c_str());
    lines->push_back(buf);
  }
  const float share = assets::shareMatched(matches, 0.7f);
  std::snprintf(buf, sizeof buf, "  %.0f %% of %zu true rooms matched with IoU >= 0.7 (issue #18's bar: 80 %%)",
                100.0 * share, truth.size());
  lines->push_back(buf);
  j["matches"] = m;
  j["share_iou_0.7"] = share;
  return j;
}

nlohmann::json typeRoomsByContents(assets::Scene& scene, bool withhold_names, std::vector<std::string>* lines) {
  nlohmann::json rooms = nlohmann::json::array();
  int by_name = 0, by_contents = 0, unknown = 0, furnished = 0, correct = 0, unfurnished = 0, unfurnished_correct = 0;
  for (std::size_t i = 0; i < scene.regions.size(); ++i) {
    assets::Region& r = scene.regions[i];
    const std::string named = r.label == "unknown" ? "" : r.label;
    const std::string contents = assets::roomTypeFromContents(scene, int(i));
    const int pieces = assets::furnitureCount(scene, int(i));
    nlohmann::json room = {
        {"name", r.name}, {"pieces", pieces}, {"contents", assets::furnitureCategoryCounts(scene, int(i))}};
    if (withhold_names) {
      room["by_name"] = named.empty() ? nlohmann::json(nullptr) : nlohmann::json(named);
      room["by_contents"] = contents.empty() ? "unknown" : contents;
      if (!named.empty()) {
        (pieces > 0 ? furnished : unfurnished) += 1;
        (pieces > 0 ? correct : unfurnished_correct) += contents == named;
      }
    }
    std::string source = named.empty() || withhold_names ? "contents" : "name";
    const std::string label = source == "name" ? named : contents;
    if (label.empty()) source = "none";
    r.label = label.empty() ? "unknown" : label;
    room["label"] = r.label, room["by"] = source;
    (source == "name" ? by_name : source == "contents" ? by_contents : unknown) += 1;
    rooms.push_back(room);
  }
  // Open plans: a kitchen zone cut from each room that is also a living room.
  nlohmann::json zones = nlohmann::json::array();
  for (std::size_t i = 0, n = scene.regions.size(); i < n; ++i) {
    const int zone = assets::splitOpenPlan(scene, int(i));
    if (zone < 0) continue;
    zones.push_back({{"room", scene.regions[i].name}, {"kitchen_zone", scene.regions[std::size_t(zone)].name}});
    rooms.push_back({{"name", scene.regions[std::size_t(zone)].name},
                     {"label", "kitchen"},
                     {"by", "zone"},
                     {"pieces", assets::furnitureCount(scene, zone)},
                     {"contents", assets::furnitureCategoryCounts(scene, zone)}});
    rooms[i]["label"] = scene.regions[i].label;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "room types: %d from their names, %d from their contents, %d unknown", by_name,
                by_contents, unknown);
  lines->push_back(buf);
  if (!zones.empty())
    lines->push_back("open plans: " + std::to_string(zones.size()) +
                     " room(s) cut into a living zone and a kitchen zone (assets/room_zones.h)");
  nlohmann::json j = {{"by_name", by_name},
                      {"by_contents", by_contents},
                      {"unknown", unknown},
                      {"rooms", rooms},
                      {"open_plans", zones}};
  if (withhold_names) {
    std::snprintf(buf, sizeof buf,
                  "--withhold-room-names: %d of %d furnished named rooms typed as their names say (%.1f %%); "
                  "unfurnished %d of %d",
                  correct, furnished, furnished ? 100.0 * correct / furnished : 0.0, unfurnished_correct, unfurnished);
    lines->push_back(buf);
    j["withheld"] = {{"furnished", furnished},
                     {"correct", correct},
                     {"unfurnished", unfurnished},
                     {"unfurnished_correct", unfurnished_correct}};
  }
  return j;
}

}  // namespace emnav::tools
