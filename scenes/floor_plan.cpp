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
