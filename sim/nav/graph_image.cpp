#include "sim/nav/graph_image.h"

#include "render/canvas.h"
#include "render/color.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace emnav::sim {

namespace {

using render::Vec2;

// Segment where triangle (a, b, c) crosses the plane z = h; false when it does not.
bool sectionSegment(const Vec3& a, const Vec3& b, const Vec3& c, float h, Vec2& p, Vec2& q) {
  Vec2 pts[3];
  int n = 0;
  const Vec3* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3 && n < 3; ++i) {
    const Vec3& s = *v[i];
    const Vec3& t = *v[(i + 1) % 3];
    const float ds = s.z() - h, dt = t.z() - h;
    if ((ds < 0) == (dt < 0)) continue;
    const float u = ds / (ds - dt);
    const Vec3 x = s + u * (t - s);
    pts[n++] = Vec2(x.x(), x.y());
  }
  if (n < 2) return false;
  p = pts[0], q = pts[1];
  return true;
}

}  // namespace

render::ImageRGB drawGraph(const assets::Scene& scene, const NavGraph& g, const GraphImageOptions& opt) {
  // Floors present in the graph (unknown floor -1 counts as one).
  std::map<int, float> floor_z;  // floor -> lowest node floor height
  for (const auto& n : g.nodes()) {
    auto it = floor_z.find(n.floor);
    const float z = n.floorPoint().z();
    if (it == floor_z.end())
      floor_z.emplace(n.floor, z);
    else
      it->second = std::min(it->second, z);
  }
  // Storeys without a node get a panel of their own (keys past the graph's floors).
  int extra = 1000;
  for (float z : opt.storeys) {
    bool drawn = false;
    for (const auto& [f, z0] : floor_z) drawn |= std::abs(z0 - z) < 1.0f;
    if (!drawn) floor_z.emplace(extra++, z);
  }
  if (floor_z.empty()) floor_z.emplace(0, scene.bounds().min.z());
  // The largest component, for by_component.
  std::map<int, int> sizes;
  for (int i = 0; i < g.size(); ++i) ++sizes[g.component(i)];
  int largest = -1;
  for (const auto& [c, n] : sizes)
    if (largest < 0 || n > sizes[largest]) largest = c;
  const assets::Aabb box = scene.bounds();
  const Vec2 lo(box.min.x(), box.min.y()), hi(box.max.x(), box.max.y());
  const render::MapTransform one = render::MapTransform::fitScale(lo, hi, opt.pixels_per_metre, 20.0f);
  const int pw = one.width(), ph = one.height();
  render::Canvas cv(pw * int(floor_z.size()), ph, render::colors::kWhite);
  int panel = 0;
  for (const auto& [floor, z0] : floor_z) {
    const render::MapTransform m(one.scale(), one.offsetX() + float(panel * pw), one.offsetY(), cv.width(), ph);
    // Rooms on this floor.
    for (const auto& r : scene.regions) {
      if (std::abs(r.floor_z - z0) > 1.0f) continue;
      std::vector<Vec2> poly;
      for (const auto& q : r.polygon) poly.push_back(m.toPixel(q.x(), q.y()));
      cv.fillPolygon(poly, render::idColor(r.id + 1), 0.18f);
    }
    // Plan: sections at 0.5 m (light) and 1.0 m (dark).
    for (float cut : {0.5f, 1.0f}) {
      const render::Rgb col = cut < 0.75f ? render::Rgb{170, 170, 170} : render::Rgb{40, 40, 40};
      for (const auto& t : scene.triangles) {
        Vec2 p, q;
        if (sectionSegment(scene.positions[t[0]], scene.positions[t[1]], scene.positions[t[2]], z0 + cut, p, q))
          cv.line(m.toPixel(p), m.toPixel(q), col, cut < 0.75f ? 1.0f : 1.5f);
      }
    }
    for (const auto& e : g.edges()) {
      const auto &a = g.node(e.a), &b = g.node(e.b);
      if (a.floor != floor && b.floor != floor) continue;
      const bool stair = a.floor != b.floor;
      cv.line(m.toPixel(a.position.x(), a.position.y()), m.toPixel(b.position.x(), b.position.y()),
              stair ? render::Rgb{200, 80, 0} : render::Rgb{120, 120, 140}, 1.5f, 0.9f);
    }
    const float rad = std::max(3.0f, m.toPixels(0.15f));
    for (int i = 0; i < g.size(); ++i) {
      const NavNode& n = g.node(i);
      if (n.floor != floor) continue;
      const Vec2 c = m.toPixel(n.position.x(), n.position.y());
      const int comp = g.component(i);
      if (opt.by_component && comp != largest) cv.disc(c, rad + 4.0f, render::Rgb{220, 0, 0});
      cv.disc(c, rad + 1.0f, render::colors::kBlack);
      const render::Rgb room = n.room >= 0 ? render::idColor(n.room + 1) : render::Rgb{128, 128, 128};
      cv.disc(c, rad,
              !opt.by_component ? room
              : comp == largest ? render::Rgb{40, 90, 200}
                                : render::idColor(comp + 7));
    }
    for (const auto& r : scene.regions) {
      if (std::abs(r.floor_z - z0) > 1.0f ||
          std::find(opt.marked_rooms.begin(), opt.marked_rooms.end(), r.name) == opt.marked_rooms.end())
        continue;
      std::vector<Vec2> poly;
      for (const auto& q : r.polygon) poly.push_back(m.toPixel(q.x(), q.y()));
      cv.polyline(poly, render::Rgb{220, 0, 0}, 3.0f, 1.0f, /*closed=*/true);
    }
    if (opt.labels)
      for (const auto& r : scene.regions) {
        if (std::abs(r.floor_z - z0) > 1.0f || r.polygon.empty()) continue;
        Vec2 c(0, 0);
        for (const auto& q : r.polygon) c += Vec2(q.x(), q.y()) / float(r.polygon.size());
        const Vec2 px = m.toPixel(c);
        const bool marked =
            std::find(opt.marked_rooms.begin(), opt.marked_rooms.end(), r.name) != opt.marked_rooms.end();
        const std::string text = marked ? r.name + " (uncovered)" : r.name;
        const Vec2 sz = render::Canvas::textSize(text, 1.2f);
        cv.text(px - 0.5f * sz, text, marked ? render::Rgb{200, 0, 0} : render::colors::kBlack, 1.2f, 0.8f);
      }
    std::string title = g.scan() + (floor >= 1000 ? "  storey at " + std::to_string(z0).substr(0, 4) + " m: no node"
                                    : floor >= 0  ? "  floor " + std::to_string(floor)
                                                  : "");
    cv.text(Vec2(float(panel * pw) + 6.0f, 4.0f), title, render::colors::kBlack, 1.5f);
    ++panel;
  }
  return cv.take();
}

}  // namespace emnav::sim
