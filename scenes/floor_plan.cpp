#include "scenes/floor_plan.h"

#include "assets/core/check.h"
#include "assets/core/error.h"
#include "assets/room_types.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace emnav::scenes {

const char* roomLabel(RoomType t) {
  // The generator's indoor types are the first rows of the one room-type table; the outdoor
  // ones are its rows of that label.
  EMNAV_CHECK(int(t) >= 0 && int(t) < kRoomTypeCount, "room type " + std::to_string(int(t)));
  if (isOutdoorRoom(t)) {
    const assets::RoomType* row = assets::roomTypeOfLabel(t == RoomType::kTerrace ? "terrace" : "balcony");
    EMNAV_CHECK(row && row->outdoor, "the room-type table has terrace and balcony rows");
    return row->label;
  }
  return assets::roomTypes()[std::size_t(t)].label;
}

bool isOutdoorRoom(RoomType t) { return t == RoomType::kTerrace || t == RoomType::kBalcony; }

bool isLeafRoom(RoomType t) {
  return t == RoomType::kBathroom || t == RoomType::kToilet || t == RoomType::kCloset || t == RoomType::kLaundryRoom;
}

float Rect::distanceTo(const Vec2& p) const {
  const float dx = std::max({x0 - p.x(), 0.0f, p.x() - x1});
  const float dy = std::max({y0 - p.y(), 0.0f, p.y() - y1});
  return std::sqrt(dx * dx + dy * dy);
}

Stretches touchedStretches(const Rect& c, int side, const std::vector<Rect>& others) {
  const bool vertical = !alongX(side);
  const float line = sideLine(c, side);
  Stretches out;
  for (const Rect& o : others) {
    const float other = sideLine(o, (side + 2) % 4);
    const float lo = vertical ? std::max(c.y0, o.y0) : std::max(c.x0, o.x0);
    const float hi = vertical ? std::min(c.y1, o.y1) : std::min(c.x1, o.x1);
    if (std::abs(other - line) < 1e-3f && hi > lo) out.push_back({lo, hi});
  }
  return out;
}

Stretches untouchedStretches(const Rect& c, int side, Stretches touched) {
  const bool vertical = side == 1 || side == 3;
  std::sort(touched.begin(), touched.end());
  float at = vertical ? c.y0 : c.x0;
  const float end = vertical ? c.y1 : c.x1;
  touched.push_back({end, end});
  Stretches out;
  for (const auto& [lo, hi] : touched) {
    if (lo > at + 1e-3f) out.push_back({at, lo});
    at = std::max(at, hi);
  }
  return out;
}

std::vector<int> doorsOnSide(const FloorPlan& plan, const Room& r, int side) {
  std::vector<int> out;
  const float edge = sideLine(r.cell, side);
  for (int di : r.doors) {
    const Door& d = plan.doors[std::size_t(di)];
    if (d.vertical == !alongX(side) && std::abs(d.line - edge) <= 1e-3f) out.push_back(di);
  }
  return out;
}

Rect Door::opening(float t) const {
  return vertical ? Rect{line - 0.5f * t, lo, line + 0.5f * t, hi} : Rect{lo, line - 0.5f * t, hi, line + 0.5f * t};
}

Rect Door::clearZone(int room, float t, float depth, float margin) const {
  const float face = 0.5f * t;
  const bool below = room == room_a;  // room a lies at smaller x (vertical) or smaller y
  if (vertical) {
    return below ? Rect{line - face - depth, lo - margin, line - face, hi + margin}
                 : Rect{line + face, lo - margin, line + face + depth, hi + margin};
  }
  return below ? Rect{lo - margin, line - face - depth, hi + margin, line - face}
               : Rect{lo - margin, line + face, hi + margin, line + face + depth};
}

float Stair::heightAt(float x) const {
  // Risers crossed so far, walking from the foot.
  const float along = float(dir) * (x - first_riser);
  if (along < 0) return z0;
  const int k = std::min(risers, int(std::floor(along / tread)) + 1);
  return k >= risers ? z1 : z0 + float(k) * riser;
}

Rect Stair::run() const {
  const float end = first_riser + float(dir) * float(risers - 1) * tread;
  return {std::min(first_riser, end), y0, std::max(first_riser, end), y1};
}

}  // namespace emnav::scenes
