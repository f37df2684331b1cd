#include "scenes/room_grid.h"

#include <algorithm>
#include <cmath>

namespace emnav::scenes {

bool RoomGrid::cellOf(const Vec2& p, int& i, int& j) const {
  i = int(std::lround((p.x() - x0) / kGridCell));
  j = int(std::lround((p.y() - y0) / kGridCell));
  return i >= 0 && j >= 0 && i < nx && j < ny;
}

RoomGrid roomGrid(const Rect& in, const std::vector<Rect>& obstacles, float radius) {
  RoomGrid g;
  // Cell centres at world multiples of kGridCell, so every grid over the house agrees.
  const int i0 = int(std::ceil((in.x0 + radius) / kGridCell - 1e-4f));
  const int i1 = int(std::floor((in.x1 - radius) / kGridCell + 1e-4f));
  const int j0 = int(std::ceil((in.y0 + radius) / kGridCell - 1e-4f));
  const int j1 = int(std::floor((in.y1 - radius) / kGridCell + 1e-4f));
  g.x0 = i0 * kGridCell, g.y0 = j0 * kGridCell;
  g.nx = std::max(0, i1 - i0 + 1), g.ny = std::max(0, j1 - j0 + 1);
  g.free.assign(std::size_t(g.nx) * std::size_t(g.ny), 1);
  for (const Rect& o : obstacles) {
    const Rect big{o.x0 - radius, o.y0 - radius, o.x1 + radius, o.y1 + radius};
    const int a0 = std::max(0, int(std::floor((big.x0 - g.x0) / kGridCell)));
    const int a1 = std::min(g.nx - 1, int(std::ceil((big.x1 - g.x0) / kGridCell)));
    const int b0 = std::max(0, int(std::floor((big.y0 - g.y0) / kGridCell)));
    const int b1 = std::min(g.ny - 1, int(std::ceil((big.y1 - g.y0) / kGridCell)));
    for (int j = b0; j <= b1; ++j)
      for (int i = a0; i <= a1; ++i)
        if (o.distanceTo(g.center(i, j)) <= radius) g.free[std::size_t(j) * g.nx + i] = 0;
  }
  return g;
}

std::vector<std::uint8_t> floodFrom(const RoomGrid& g, const Vec2& seed) {
  std::vector<std::uint8_t> seen(g.free.size(), 0);
  int si, sj;
  if (!g.cellOf(seed, si, sj) || !g.at(si, sj)) return {};
  std::vector<int> stack{sj * g.nx + si};
  seen[std::size_t(stack[0])] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int i = c % g.nx, j = c / g.nx;
    const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
    for (int k = 0; k < 4; ++k) {
      if (!g.at(ni[k], nj[k])) continue;
      const int n = nj[k] * g.nx + ni[k];
      if (!seen[std::size_t(n)]) seen[std::size_t(n)] = 1, stack.push_back(n);
    }
  }
  return seen;
}

Vec2 doorSeed(const FloorPlan& plan, const Door& d, int room) {
  const Rect z = d.clearZone(room, plan.wall_thickness, kDoorClearDepth, 0.0f);
  const float face_off = 0.55f;
  const Vec2 c = d.center();
  if (d.vertical) return {room == d.room_a ? z.x1 - face_off : z.x0 + face_off, c.y()};
  return {c.x(), room == d.room_a ? z.y1 - face_off : z.y0 + face_off};
}

}  // namespace emnav::scenes
