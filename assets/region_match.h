// How well one set of rooms matches another: per true room, the best intersection over union
// (IoU) of its floor polygon with any candidate room on the same level (floor heights within
// 0.5 m), both rasterised on one plan grid (plan_grid.h, 5 cm cells). This is the quality
// measure of room segmentation (room_segmentation.h): on labelled homes with their labels
// withheld, a true room counts as found when its best IoU is 0.7 or more (issue #18's bar:
// 80 % of the rooms found). Any source of true rooms works: IFC spaces, room_<Name> floors,
// a sidecar's regions, generated houses, Sweet Home 3D rooms.
#pragma once

#include "assets/scene.h"

#include <vector>

namespace emnav::assets {

struct RoomMatch {
  int truth = -1;    // index into the true rooms
  int best = -1;     // index into the candidates, -1 when none overlaps
  float iou = 0.0f;  // of truth and candidates[best]
};

// IoU of two rooms' polygons (0 when their floors are more than 0.5 m apart).
float roomIoU(const Region& a, const Region& b, float cell = 0.05f);

// One RoomMatch per true room, in order.
std::vector<RoomMatch> matchRooms(const std::vector<Region>& truth, const std::vector<Region>& candidates,
                                  float cell = 0.05f);

// The share of true rooms matched with IoU >= threshold (1 when there are none).
float shareMatched(const std::vector<RoomMatch>& matches, float threshold = 0.7f);

}  // namespace emnav::assets
