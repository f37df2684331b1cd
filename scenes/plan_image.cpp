#include "scenes/plan_image.h"

#include "render/canvas.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace emnav::scenes {

namespace {

render::Rgb roomColor(RoomType t) {
  switch (t) {
    case RoomType::kLivingRoom: return {250, 220, 160};
    case RoomType::kKitchen: return {190, 230, 170};
    case RoomType::kDiningRoom: return {245, 200, 150};
    case RoomType::kBedroom: return {180, 200, 245};
    case RoomType::kBathroom: return {170, 225, 235};
    case RoomType::kToilet: return {200, 240, 240};
    case RoomType::kOffice: return {220, 200, 240};
    case RoomType::kHallway: return {225, 225, 225};
    case RoomType::kLaundryRoom: return {210, 235, 210};
    case RoomType::kCloset: return {235, 215, 200};
    case RoomType::kEntryway: return {240, 235, 190};
    case RoomType::kStairs: return {200, 200, 200};
    case RoomType::kTerrace:
    case RoomType::kBalcony: return {205, 225, 190};
  }
  return {230, 230, 230};
}

}  // namespace

render::ImageRGB drawPlan(const House& h, float ppm) {
  const FloorPlan& p = h.plan;
  // One panel per level, side by side (ground floor on the left), 1 m apart.
  const float panel = p.footprint.width() + 1.0f;
  const float extra = float(std::max(0, p.levels - 1)) * panel;
  const render::Vec2 lo(p.footprint.x0 - 0.3f, p.footprint.y0 - 0.3f),
      hi(p.footprint.x1 + extra + 0.3f, p.footprint.y1 + (p.levels > 1 ? 0.8f : 0.3f));
  const render::MapTransform T = render::MapTransform::fitScale(lo, hi, ppm, 12.0f);
  render::Canvas cv(T.width(), T.height(), render::colors::kWhite);
  int level = 0;
  auto px = [&](float x, float y) { return T.toPixel(x + float(level) * panel, y); };
  auto rect = [&](const Rect& r) {
    const render::Vec2 a = px(r.x0, r.y1), b = px(r.x1, r.y0);
    return std::array<float, 4>{a.x(), a.y(), b.x(), b.y()};
  };
  // The stairs room spans both storeys: drawn on every level (on the upper one as the well).
  auto onLevel = [&](const Room& r) {
    return r.level == level || (r.type == RoomType::kStairs && level == r.level + 1);
  };
  for (level = 0; level < p.levels; ++level) {
    for (const Room& r : p.rooms) {
      if (!onLevel(r)) continue;
      const auto q = rect(r.cell);
      cv.fillRect(q[0], q[1], q[2], q[3], roomColor(r.type));
    }
    // Treads: a line per riser, the climbing direction as an arrow from the foot.
    for (const Stair& st : p.stairs) {
      if (!st.treads.empty()) {  // the homes generator's: each tread outlined, an arrow up the flight
        const int from = p.rooms[std::size_t(st.room)].level;
        if (level != from && level != from + 1) continue;
        for (const auto& tr : st.treads) {
          if (!tr.poly.empty()) {
            std::vector<render::Vec2> pts;
            for (const auto& q : tr.poly) pts.push_back(px(q.x(), q.y()));
            cv.polyline(pts, {90, 90, 90}, 1.0f, 1.0f, true, false);
            continue;
          }
          const auto q = rect(tr.r);
          cv.strokeRect(q[0], q[1], q[2], q[3], {90, 90, 90}, 1.0f);
        }
        const Vec2 a = st.treads.front().r.center(), b = st.treads.back().r.center();
        cv.arrow(px(a.x(), a.y()), px(b.x(), b.y()), {60, 60, 60}, 1.5f, 8.0f);
        continue;
      }
      for (int k = 1; k <= st.risers; ++k) {
        const float x = st.first_riser + float(st.dir) * float(k - 1) * st.tread;
        cv.line(px(x, st.y0), px(x, st.y1), {90, 90, 90}, 1.0f);
      }
      const Rect run = st.run();
      const float yc = 0.5f * (st.y0 + st.y1);
      const float xa = st.dir > 0 ? run.x0 : run.x1, xb = st.dir > 0 ? run.x1 : run.x0;
      cv.arrow(px(xa, yc), px(xb, yc), {60, 60, 60}, 1.5f, 8.0f);
    }
    // Furniture outlines (rugs lighter, under the rest).
    for (int pass = 0; pass < 2; ++pass)
      for (const Item& it : h.furniture) {
        if ((it.category == "rug") != (pass == 0) || p.rooms[std::size_t(it.room)].level != level) continue;
        const auto q = rect(it.footprint);
        if (pass == 0) {
          cv.strokeRect(q[0], q[1], q[2], q[3], {150, 150, 150}, 1.0f);
        } else {
          cv.fillRect(q[0], q[1], q[2], q[3], render::colors::kWhite, 0.45f);
          cv.strokeRect(q[0], q[1], q[2], q[3], {70, 70, 70}, 1.2f);
        }
      }
    // Walls on the cell edges, then the door openings cut through them and marked.
    const float wt = std::max(2.0f, T.toPixels(p.wall_thickness));
    const render::Rgb wall{40, 40, 45};
    for (const Room& r : p.rooms) {
      if (!onLevel(r)) continue;
      const Rect& c = r.cell;
      const render::Vec2 a = px(c.x0, c.y0), b = px(c.x1, c.y0), cc = px(c.x1, c.y1), d = px(c.x0, c.y1);
      cv.polyline({a, b, cc, d}, wall, wt, 1.0f, true, false);
    }
    for (const Door& d : p.doors) {
      if (d.level != level) continue;
      const Rect o = d.opening(p.wall_thickness * 1.6f);
      const auto q = rect(o);
      cv.fillRect(q[0], q[1], q[2], q[3], roomColor(p.rooms[std::size_t(d.room_a)].type));
      const render::Vec2 a = d.vertical ? px(d.line, d.lo) : px(d.lo, d.line);
      const render::Vec2 b = d.vertical ? px(d.line, d.hi) : px(d.hi, d.line);
      cv.line(a, b, render::colors::kRed, 3.0f);
    }
    // Views and labels.
    for (const Room& r : p.rooms) {
      if (r.level != level) continue;
      if (std::size_t(r.index) < h.views.size()) {
        const RoomView& v = h.views[std::size_t(r.index)];
        const render::Vec2 a = px(v.position.x(), v.position.y());
        const render::Vec2 b =
            px(v.position.x() + 0.7f * std::sin(v.heading), v.position.y() + 0.7f * std::cos(v.heading));
        cv.arrow(a, b, render::colors::kBlue, 1.5f, 6.0f);
      }
      const std::string label = r.name;
      const float scale = 1.6f;
      const render::Vec2 sz = render::Canvas::textSize(label, scale);
      const render::Vec2 c = px(r.cell.center().x(), r.cell.center().y());
      const render::Vec2 at(c.x() - 0.5f * sz.x(), c.y() - 0.5f * sz.y());
      cv.fillRect(at.x() - 2, at.y() - 2, at.x() + sz.x() + 2, at.y() + sz.y() + 2, render::colors::kWhite, 0.7f);
      cv.text(at, label, render::colors::kBlack, scale);
    }
    if (p.levels > 1) {
      const std::string title = level == 0 ? "ground floor" : "floor " + std::to_string(level);
      cv.text(px(p.footprint.x0, p.footprint.y1 + 0.6f), title, render::colors::kBlack, 2.0f);
    }
  }
  return cv.take();
}

}  // namespace emnav::scenes
