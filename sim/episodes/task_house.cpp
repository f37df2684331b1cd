#include "sim/episodes/task_house.h"

#include "assets/core/atomic_file.h"
#include "render/panorama.h"
#include "render/renderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace emnav::sim {

bool isLandmarkCategory(const std::string& c) {
  // The building itself, which no one says "stop near" of: the generator's structure and the
  // structural classes real IFC houses bring (assets/node_names.cpp), so that an imported
  // house's instructions do not send the agent to "the slab" or "the beam".
  static const char* const kStructure[] = {"",        "unknown", "floor",   "ceiling",  "wall",    "door",
                                           "window",  "stairs",  "railing", "slab",     "roof",    "beam",
                                           "column",  "member",  "plate",   "covering", "footing", "pile",
                                           "opening", "space",   "terrain", "ramp",     "chimney", "shading"};
  return std::none_of(std::begin(kStructure), std::end(kStructure), [&](const char* s) { return c == s; });
}

std::string TaskHouse::roomLabel(int node) const { return regionLabel(node_room[std::size_t(node)]); }

std::string TaskHouse::regionLabel(int region) const {
  if (region < 0 || std::size_t(region) >= scene->regions.size()) return "";
  const std::string& l = scene->regions[std::size_t(region)].label;
  return l == "unknown" ? "" : l;
}

bool TaskHouse::roomsUnlabelled() const {
  for (int r = 0; r < int(scene->regions.size()); ++r)
    if (!regionLabel(r).empty()) return false;
  return true;
}

std::string TaskHouse::category(int object) const {
  const auto& o = scene->objects.at(std::size_t(object - 1));
  return scene->categories.at(std::size_t(o.category));
}

std::string TaskHouse::color(int object) const {
  return std::size_t(object - 1) < object_color.size() ? object_color[std::size_t(object - 1)] : "";
}

std::string TaskHouse::objectPhrase(int object, bool with_color) const {
  const std::string c = color(object);
  return "the " + (with_color && !c.empty() ? c + " " : "") + category(object);
}

std::vector<int> TaskHouse::roomNodes(int region) const {
  std::vector<int> out;
  for (int i = 0; i < int(node_room.size()); ++i)
    if (node_room[std::size_t(i)] == region) out.push_back(i);
  return out;
}

std::vector<std::pair<int, int>> renderVisibleObjects(const render::Renderer& r, const Vec3& camera, int width,
                                                      int height) {
  render::Intrinsics k;
  k.width = width;
  k.height = height;
  render::RenderOptions opt;
  opt.outputs = render::kSemantic;
  opt.textures = false;
  const render::Panorama p = render::renderPanorama(r, camera, k, opt);
  std::map<int, int> count;
  for (const auto& v : p.views)
    for (int id : v.object.data)
      if (id > 0) ++count[id];
  return {count.begin(), count.end()};
}

void computeVisibility(TaskHouse& h, const VisibilityConfig& cfg) {
  const NavGraph& g = *h.graph;
  const assets::Scene& s = *h.scene;
  h.node_room.assign(std::size_t(g.size()), -1);
  for (int i = 0; i < g.size(); ++i) {
    int room = g.node(i).room;
    if (room < 0 || std::size_t(room) >= s.regions.size()) room = s.regionAt(g.node(i).floorPoint());
    h.node_room[std::size_t(i)] = room;
  }
  auto renderer = render::makeRenderer(h.scene, {"embree", cfg.threads});
  render::Intrinsics k;
  k.width = cfg.width;
  k.height = cfg.height;
  render::RenderOptions opt;
  opt.outputs = render::kSemantic;
  opt.textures = false;
  h.visible.assign(std::size_t(g.size()), {});
  std::vector<int> count(s.objects.size() + 1);
  for (int i = 0; i < g.size(); ++i) {
    const Vec3 cam = g.node(i).position;
    const render::Panorama p = render::renderPanorama(*renderer, cam, k, opt);
    std::fill(count.begin(), count.end(), 0);
    for (const auto& v : p.views)
      for (int id : v.object.data)
        if (id > 0 && std::size_t(id) < count.size()) ++count[std::size_t(id)];
    auto& vis = h.visible[std::size_t(i)];
    for (std::size_t id = 1; id < count.size(); ++id) {
      if (count[id] < cfg.min_pixels) continue;
      const auto& o = s.objects[id - 1];
      if (!isLandmarkCategory(s.categories.at(std::size_t(o.category))) || o.bounds.empty()) continue;
      const float dx = std::max({o.bounds.min.x() - cam.x(), 0.0f, cam.x() - o.bounds.max.x()});
      const float dy = std::max({o.bounds.min.y() - cam.y(), 0.0f, cam.y() - o.bounds.max.y()});
      const float d = std::hypot(dx, dy);
      if (d > cfg.max_distance) continue;
      vis.push_back({int(id), count[id], d, headingTo(cam, o.bounds.center())});
    }
    std::sort(vis.begin(), vis.end(), [](const VisibleObject& a, const VisibleObject& b) {
      return a.pixels != b.pixels ? a.pixels > b.pixels : a.object < b.object;
    });
  }
}

std::vector<std::string> readObjectColors(const std::filesystem::path& sidecar, const assets::Scene& scene) {
  std::vector<std::string> out(scene.objects.size());
  std::error_code ec;
  if (!std::filesystem::exists(sidecar, ec)) return out;
  const nlohmann::json j = readJson(sidecar);
  if (!j.contains("objects") || !j["objects"].is_array()) return out;
  std::map<std::string, std::string> by_name;
  for (const auto& o : j["objects"])
    if (o.is_object() && o.contains("name") && o["name"].is_string() && o.contains("color") && o["color"].is_string())
      by_name[o["name"].get<std::string>()] = o["color"].get<std::string>();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    auto it = by_name.find(scene.objects[i].name);
    if (it != by_name.end()) out[i] = it->second;
  }
  return out;
}

}  // namespace emnav::sim
