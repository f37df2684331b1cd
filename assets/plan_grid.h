// A plan raster: square cells over the xy plane (metres), for geometry that is easier on a
// grid than on polygons: room segmentation (room_segmentation.h) and comparing room outlines
// (region_match.h). Cell (x, y) covers [origin + (x, y) * cell, origin + (x + 1, y + 1) * cell);
// a polygon covers the cells whose centres it contains.
#pragma once

#include "assets/scene.h"

#include <cstdint>
#include <vector>

namespace emnav::assets {

struct PlanGrid {
  Vec2 origin = Vec2::Zero();
  float cell = 0.05f;
  int width = 0, height = 0;

  // The cells over [lo, hi] plus `margin` cells on every side.
  static PlanGrid covering(const Vec2& lo, const Vec2& hi, float cell, int margin);
  std::size_t size() const { return std::size_t(width) * std::size_t(height); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Vec2 centre(int x, int y) const { return origin + Vec2((float(x) + 0.5f) * cell, (float(y) + 0.5f) * cell); }
  float cellArea() const { return cell * cell; }
};

// Sets mask to `value` on the cells whose centres lie inside the polygon (even-odd).
void fillPolygon(const PlanGrid& g, const std::vector<Vec2>& polygon, std::vector<std::uint8_t>& mask,
                 std::uint8_t value = 1);
// Sets mask to `value` on every cell the segment a-b passes through (so that a wall seen edge-on,
// whose plan is a line, still blocks).
void drawSegment(const PlanGrid& g, const Vec2& a, const Vec2& b, std::vector<std::uint8_t>& mask,
                 std::uint8_t value = 1);

// The outer boundary of the cells where labels == label, counter-clockwise in world
// coordinates (holes ignored, diagonal pinches joined), simplified by Douglas-Peucker within
// `tolerance` metres; empty when no cell has the label.
std::vector<Vec2> outlineOfCells(const PlanGrid& g, const std::vector<int>& labels, int label, float tolerance);

}  // namespace emnav::assets
