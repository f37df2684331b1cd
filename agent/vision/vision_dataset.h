// The views the view CNN learns from and is run on: the 36 MatterSim views (viewIndex =
// 12 * elevationIndex + headingIndex) rendered with Embree at every nav-graph viewpoint of
// every house, with the labels the renderer gives for free:
//   room type   the label of the scene region of the node (the graph's room when it names a
//               region, else the region under the camera's floor point); one label per node,
//               -1 outside every room (no room loss there). Label space: the sorted union of
//               the region labels of all houses (generated houses: bathroom, bedroom, closet,
//               dining room, entryway, hallway, kitchen, laundry room, living room, office,
//               stairs, toilet). Names only: no pixel of a held-out house is used for it.
//   objects     per view, the furniture categories (sim::isLandmarkCategory: not walls,
//               floors, ceilings, doors, windows, stairs, railings, unknown) covering at least
//               `object_min_fraction` of the view's pixels, from the semantic image. Label
//               space: the sorted union of the scene categories of all houses.
//   rooms seen  per view, the room types whose regions (floors and walls) cover at least
//               `room_view_min_fraction` of the view's pixels: the camera's own room and the
//               rooms seen through its doors. The node's room type says where the agent is;
//               this one says where a direction leads ("go into the kitchen"), which is what
//               the agent reads off a candidate's view.
//   depth       per view, a depth_rows x depth_cols grid of the mean log z-depth (metres) of
//               each cell's pixels; no-hit pixels count as kFarDepth, depths are clamped to
//               [kNearDepth, kFarDepth].
// Plain header (no torch): tests and tools can use it.
#pragma once

#include "agent/formats/vision_config.h"
#include "assets/scene.h"
#include "render/image.h"
#include "sim/nav/nav_graph.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace emnav::agent {

constexpr float kNearDepth = 0.1f, kFarDepth = 20.0f;

struct VisionHouse {
  std::string scan, split;  // split: train | val_unseen | test (houses.json)
  std::filesystem::path mesh, connectivity;
  assets::ScenePtr scene;  // null until loaded (renderViewSet loads it when null)
  sim::NavGraphPtr graph;
};

// Lists the houses of HOUSES/houses.json (sim::listHouses) and reads each one's graph from
// GRAPHS/<scan>_connectivity.json. Scenes are not loaded yet (renderViewSet does, in
// parallel). Throws emnav::Error naming houses.json, a missing connectivity file or a missing
// house.glb.
std::vector<VisionHouse> listVisionHouses(const std::filesystem::path& houses_dir,
                                          const std::filesystem::path& graphs_dir);

struct LabelSpace {
  std::vector<std::string> room_types, categories;
};
// Loads the scenes not loaded yet, houses in parallel on `threads` threads.
void loadScenes(std::vector<VisionHouse>& houses, int threads);
// Sorted unions over the given houses (their scenes must be loaded).
LabelSpace labelSpace(const std::vector<VisionHouse>& houses);

struct ViewNode {
  int house = 0;          // index into ViewSet::scans
  std::string viewpoint;  // nav-graph node id
  int room = -1;          // index into room_types, -1 outside rooms
  int region = -1;        // scene region index, -1 outside rooms
};

// Every view of every node, in house order then graph node order then viewIndex order.
struct ViewSet {
  int width = 0, height = 0, depth_rows = 0, depth_cols = 0;
  LabelSpace labels;
  std::vector<std::string> scans, splits;  // per house
  std::vector<ViewNode> nodes;
  std::vector<std::uint8_t> rgb;         // [nodes, 36, height, width, 3]
  std::vector<std::uint8_t> objects;     // [nodes, 36, categories] 0/1
  std::vector<std::uint8_t> view_rooms;  // [nodes, 36, room_types] 0/1
  std::vector<float> depth;              // [nodes, 36, depth_rows * depth_cols] log metres
  double render_seconds = 0, load_seconds = 0;

  std::size_t imageBytes() const { return std::size_t(width) * std::size_t(height) * 3; }
  std::size_t depthCells() const { return std::size_t(depth_rows) * std::size_t(depth_cols); }
  const std::uint8_t* image(std::size_t node, int view) const {
    return rgb.data() + (node * 36 + std::size_t(view)) * imageBytes();
  }
  bool isSplit(std::size_t node, const std::string& split) const {
    return splits[std::size_t(nodes[node].house)] == split;
  }
};

// Renders and labels every view at the net's size and cfg's field of view, labels and depth
// grid (houses in parallel on cfg.threads threads, one Embree thread each); loads the scenes
// that are not loaded yet, and frees them after rendering unless keep_scenes (tests).
ViewSet renderViewSet(std::vector<VisionHouse>& houses, const LabelSpace& labels, const VisionTrainConfig& cfg,
                      bool keep_scenes = false);

// The labels of one rendered view, exposed for tests.
// The scene region of a graph node: its own room when valid, else the region under its
// floor point (-1 when none).
int nodeRegion(const assets::Scene& scene, const sim::NavNode& node);
// 0/1 per entry of `categories` (category names): visible on at least min_fraction of the
// pixels of `category_image` (scene category ids).
std::vector<std::uint8_t> visibleCategories(const render::ImageI& category_image, const assets::Scene& scene,
                                            const std::vector<std::string>& categories, double min_fraction);
// 0/1 per entry of `room_types` (sorted labels): the regions of that label cover at least
// min_fraction of the pixels of `region_image` (scene region indices, -1 for none).
std::vector<std::uint8_t> visibleRoomTypes(const render::ImageI& region_image, const assets::Scene& scene,
                                           const std::vector<std::string>& room_types, double min_fraction);
// rows x cols mean log depth (see the header comment), row-major, top row first.
std::vector<float> coarseLogDepth(const render::ImageF& depth, int rows, int cols);

}  // namespace emnav::agent
