#include "tools/import_rooms.h"

#include "assets/region_match.h"
#include "assets/room_segmentation.h"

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

}  // namespace emnav::tools
