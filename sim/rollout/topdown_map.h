// The top-down map of a rollout: the house's floor plan (the houses generator's plan.png when
// the house folder has one, else the scene's room polygons filled and labelled), the nav graph
// faint, and per step the reference path, the agent's path so far, start, goal (or the NDH
// goal room shaded), and in continuous mode the swept path with collisions marked.
//
// One TopDownMap per house and image size: immutable after construction, shared by threads.
// The world -> pixel mapping is a render::MapTransform fitted to the graph and the rooms, so
// a node at world (x, y) is drawn at transform().toPixel(x, y).
#pragma once

#include "assets/scene.h"
#include "render/canvas.h"
#include "sim/nav/nav_graph.h"

#include <filesystem>
#include <map>
#include <vector>

namespace emnav::sim {

// Marker colours (tests read them back at the nodes' pixels).
namespace map_colors {
constexpr render::Rgb kStart{30, 160, 60};
constexpr render::Rgb kGoal{215, 35, 35};
constexpr render::Rgb kAgent{30, 80, 220};
constexpr render::Rgb kReference{245, 150, 20};
constexpr render::Rgb kGraph{150, 150, 150};
constexpr render::Rgb kSwept{120, 40, 200};
constexpr render::Rgb kCollision{0, 0, 0};
}  // namespace map_colors

struct MapOverlay {
  std::vector<int> reference;    // node indices of the reference path
  std::vector<int> agent;        // nodes visited so far (discrete path)
  std::vector<Vec3> swept;       // continuous mode: camera points of the swept path
  std::vector<Vec3> collisions;  // continuous mode: where the body touched something
  int start = -1, goal = -1;     // goal: VLN's path end; -1 for NDH (goal_region shaded)
  std::vector<int> goal_region;  // NDH end_panos
  int current = -1;              // the agent's node now
  Vec3 position = Vec3::Zero();  // the agent's position now (== current's unless continuous)
  float heading = 0.0f;
  int floor = -1;  // the floor to draw; -1: the current node's
};

class TopDownMap {
 public:
  // `house_dir` may hold plan.png + house.json (the generator's plan, used as background).
  TopDownMap(const assets::Scene& scene, NavGraphPtr graph, int width, int height,
             const std::filesystem::path& house_dir = {});

  const render::MapTransform& transform() const { return T_; }
  const NavGraph& graph() const { return *graph_; }
  int width() const { return T_.width(); }
  int height() const { return T_.height(); }
  bool usesPlanImage() const { return plan_used_; }

  // The background of one floor (plan, graph faint) with the overlay drawn on it.
  render::ImageRGB draw(const MapOverlay& o) const;

 private:
  render::ImageRGB background(int floor) const;

  NavGraphPtr graph_;
  render::MapTransform T_;
  std::map<int, render::ImageRGB> floors_;                 // floor level -> background
  std::vector<std::vector<render::Vec2>> region_polygon_;  // per scene region (pixels), for shading goal rooms
  std::vector<int> region_level_;
  std::vector<int> node_level_;  // per node: its room's level, else its floor
  bool plan_used_ = false;
};

}  // namespace emnav::sim
