#include "sim/rollout/topdown_map.h"

#include "assets/core/atomic_file.h"
#include "render/image_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace emnav::sim {

namespace fs = std::filesystem;
using render::Vec2;

namespace {

render::Rgb roomFill(const std::string& label) {
  return render::mix(render::idColor(1 + long(std::hash<std::string>{}(label) % 9973)), render::colors::kWhite, 0.65f);
}

// The house's plan.png and the transform it was drawn with (MapTransform::plan: footprint
// grown by 0.3 m, 48 px/m, 12 px margin). Empty when absent, multi-level, or the
// image size does not match that transform (a plan drawn some other way).
bool loadPlan(const fs::path& dir, render::ImageRGB& img, render::MapTransform& P) {
  std::error_code ec;
  if (dir.empty() || !fs::exists(dir / "plan.png", ec) || !fs::exists(dir / "house.json", ec)) return false;
  try {
    const nlohmann::json j = readJson(dir / "house.json");
    if (!j.contains("footprint") || j.value("levels", 1) > 1) return false;
    const auto f = j["footprint"].get<std::vector<float>>();
    if (f.size() != 4) return false;
    P = render::MapTransform::plan(Vec2(f[0], f[1]), Vec2(f[2], f[3]));
    img = render::readPngRGB(dir / "plan.png");
    return img.width == P.width() && img.height == P.height();
  } catch (const std::exception&) {
    return false;  // a plan we cannot read is only a missing background: draw the rooms instead
  }
}

}  // namespace

TopDownMap::TopDownMap(const assets::Scene& scene, NavGraphPtr graph, int width, int height, const fs::path& house_dir)
    : graph_(std::move(graph)) {
  const NavGraph& g = *graph_;
  Vec2 lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
  auto grow = [&](float x, float y) {
    lo = lo.cwiseMin(Vec2(x, y));
    hi = hi.cwiseMax(Vec2(x, y));
  };
  for (const auto& n : g.nodes()) grow(n.position.x(), n.position.y());
  for (const auto& r : scene.regions)
    for (const auto& p : r.polygon) grow(p.x(), p.y());
  if (lo.x() > hi.x()) lo = hi = Vec2::Zero();
  lo -= Vec2(0.5f, 0.5f);
  hi += Vec2(0.5f, 0.5f);
  T_ = render::MapTransform::fit(lo, hi, width, height, 8.0f);

  // A node's level is its room's when it has one (graph builders may number floors
  // differently, e.g. a node on a raised step), else its own floor.
  bool node_floors = false;
  for (const auto& n : g.nodes()) node_floors |= n.floor >= 0;
  std::set<int> levels;
  for (const auto& n : g.nodes()) {
    const bool in_room = n.room >= 0 && std::size_t(n.room) < scene.regions.size();
    node_level_.push_back(in_room ? scene.regions[std::size_t(n.room)].level : std::max(n.floor, 0));
    levels.insert(node_level_.back());
  }
  if (levels.empty()) levels.insert(0);

  for (const auto& r : scene.regions) {
    std::vector<Vec2> poly;
    for (const auto& p : r.polygon) poly.push_back(T_.toPixel(p.x(), p.y()));
    region_polygon_.push_back(std::move(poly));
    region_level_.push_back(node_floors || levels.size() > 1 ? r.level : 0);
  }

  render::ImageRGB plan;
  render::MapTransform P;
  plan_used_ = levels.size() == 1 && loadPlan(house_dir, plan, P);

  for (int level : levels) {
    render::Canvas cv(width, height, render::colors::kWhite);
    if (plan_used_) {
      // Resample the plan into this map's transform (nearest pixel).
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const Vec2 q = P.toPixel(T_.toWorld(Vec2(float(x) + 0.5f, float(y) + 0.5f)));
          const int u = int(std::floor(q.x())), v = int(std::floor(q.y()));
          if (u < 0 || v < 0 || u >= plan.width || v >= plan.height) continue;
          const std::uint8_t* s = plan.pixel(u, v);
          cv.blend(x, y, {s[0], s[1], s[2]});
        }
    } else {
      for (std::size_t i = 0; i < scene.regions.size(); ++i) {
        if (region_level_[i] != level || region_polygon_[i].size() < 3) continue;
        cv.fillPolygon(region_polygon_[i], roomFill(scene.regions[i].label));
        cv.polyline(region_polygon_[i], {60, 60, 65}, 1.5f, 1.0f, true);
      }
      for (std::size_t i = 0; i < scene.regions.size(); ++i) {
        if (region_level_[i] != level || region_polygon_[i].empty()) continue;
        Vec2 c = Vec2::Zero();
        for (const auto& p : region_polygon_[i]) c += p;
        c /= float(region_polygon_[i].size());
        const std::string& type = scene.regions[i].label;
        const std::string& label = type.empty() || type == "unknown" ? scene.regions[i].name : type;
        const Vec2 sz = render::Canvas::textSize(label);
        cv.text(c - 0.5f * sz, label, {50, 50, 50});
      }
    }
    // The nav graph, faint.
    for (const auto& e : g.edges()) {
      if (node_level_[std::size_t(e.a)] != level && node_level_[std::size_t(e.b)] != level) continue;
      cv.line(T_.toPixel(g.node(e.a).position.x(), g.node(e.a).position.y()),
              T_.toPixel(g.node(e.b).position.x(), g.node(e.b).position.y()), map_colors::kGraph, 1.0f, 0.45f);
    }
    for (int i = 0; i < g.size(); ++i)
      if (node_level_[std::size_t(i)] == level)
        cv.disc(T_.toPixel(g.node(i).position.x(), g.node(i).position.y()), 1.6f, map_colors::kGraph, 0.7f);
    floors_.emplace(level, cv.take());
  }
}

render::ImageRGB TopDownMap::background(int floor) const {
  auto it = floors_.find(floor);
  return it != floors_.end() ? it->second : floors_.begin()->second;
}

render::ImageRGB TopDownMap::draw(const MapOverlay& o) const {
  const NavGraph& g = *graph_;
  int floor = o.floor;
  if (floor < 0)
    floor = o.current >= 0 ? node_level_[std::size_t(o.current)] : o.start >= 0 ? node_level_[std::size_t(o.start)] : 0;
  render::Canvas cv(background(floor));
  auto px = [&](int n) { return T_.toPixel(g.node(n).position.x(), g.node(n).position.y()); };
  auto pxv = [&](const Vec3& p) { return T_.toPixel(p.x(), p.y()); };
  const float r = std::max(3.0f, float(std::min(width(), height())) / 60.0f);

  // NDH goal rooms shaded, and the goal viewpoints.
  std::set<int> goal_rooms;
  for (int n : o.goal_region)
    if (g.node(n).room >= 0 && std::size_t(g.node(n).room) < region_polygon_.size()) goal_rooms.insert(g.node(n).room);
  for (int room : goal_rooms)
    if (region_polygon_[std::size_t(room)].size() >= 3)
      cv.fillPolygon(region_polygon_[std::size_t(room)], map_colors::kGoal, 0.22f);
  for (int n : o.goal_region) cv.disc(px(n), r * 0.6f, map_colors::kGoal, 0.8f);

  std::vector<Vec2> ref, agent, swept;
  for (int n : o.reference) ref.push_back(px(n));
  for (int n : o.agent) agent.push_back(px(n));
  for (const auto& p : o.swept) swept.push_back(pxv(p));
  if (ref.size() >= 2) cv.polyline(ref, map_colors::kReference, std::max(2.0f, r * 0.9f), 0.8f);
  if (agent.size() >= 2) cv.polyline(agent, map_colors::kAgent, std::max(1.5f, r * 0.5f), 0.9f);
  if (swept.size() >= 2) cv.polyline(swept, map_colors::kSwept, std::max(1.5f, r * 0.45f), 0.95f);
  for (const auto& c : o.collisions) {
    const Vec2 p = pxv(c);
    const float k = r * 0.8f;
    cv.line(p - Vec2(k, k), p + Vec2(k, k), map_colors::kCollision, 2.0f);
    cv.line(p - Vec2(k, -k), p + Vec2(k, -k), map_colors::kCollision, 2.0f);
  }
  // The agent: a ring and a heading arrow, so that the start and goal discs stay visible
  // under it.
  if (o.current >= 0) {
    const Vec2 a = pxv(o.position);
    const Vec2 b = a + 2.8f * r * Vec2(std::sin(o.heading), -std::cos(o.heading));
    cv.arrow(a, b, map_colors::kAgent, 2.0f, r * 1.4f);
    cv.circle(a, r * 1.6f, map_colors::kAgent, 2.0f);
  }
  if (o.start >= 0) cv.disc(px(o.start), r, map_colors::kStart);
  if (o.goal >= 0) cv.disc(px(o.goal), r, map_colors::kGoal);
  return cv.take();
}

}  // namespace emnav::sim
