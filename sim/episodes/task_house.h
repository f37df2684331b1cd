// What the task generators know about one house: its nav graph, its scene (rooms, objects),
// the colour name of every object (from the houses' semantics sidecar, the dominant paint the
// renderer shows) and, per graph node, the objects actually visible from there - found by
// rendering the node's 36-view semantic panorama (Embree, small images) and counting the
// pixels of each object id. Instructions only name objects from these lists, so every
// landmark they mention is in sight of the path.
#pragma once

#include "assets/scene.h"
#include "render/renderer.h"
#include "sim/nav/nav_graph.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::sim {

struct VisibleObject {
  int object = 0;         // object id (1-based)
  int pixels = 0;         // pixels of the panorama showing it
  float distance = 0.0f;  // plan distance from the node to the object's bounding box (m)
  float heading = 0.0f;   // heading from the node to the object's centre (radians)
};

struct VisibilityConfig {
  int width = 48, height = 36;  // per view; 36 views
  int min_pixels = 6;           // below: not considered visible
  float max_distance = 6.0f;    // farther objects are not used as landmarks
  int threads = 0;
};

struct TaskHouse {
  std::string scan;
  std::string split;  // train | val_unseen | test
  assets::ScenePtr scene;
  NavGraphPtr graph;
  std::vector<std::string> object_color;            // per object (id - 1); "" when unknown
  std::vector<int> node_room;                       // region index per node, -1 outside rooms
  std::vector<std::vector<VisibleObject>> visible;  // per node, most pixels first

  // A room's type to say in text: "" when outside every room or when the room is unlabelled
  // ("unknown": segmented from the floor by `emnav import`, or a name no room type matches).
  std::string roomLabel(int node) const;
  std::string regionLabel(int region) const;  // the same for a region index
  // True when no region has a label to say (a house whose rooms were segmented).
  bool roomsUnlabelled() const;
  std::string category(int object) const;
  std::string color(int object) const;
  // "the green sofa" / "the sofa" (colour omitted when unknown or with_color false).
  std::string objectPhrase(int object, bool with_color = true) const;
  // Nodes whose room is `region`.
  std::vector<int> roomNodes(int region) const;
};

// Categories never used as landmarks (structure, not furniture).
bool isLandmarkCategory(const std::string& category);

// Fills node_room (from the graph's rooms, else the scene's regions at the node's floor
// point) and visible (rendered panoramas).
void computeVisibility(TaskHouse& h, const VisibilityConfig& cfg = {});
// Objects of one node's rendered semantic panorama (for checks): (object id, pixel count).
std::vector<std::pair<int, int>> renderVisibleObjects(const render::Renderer& renderer, const Vec3& camera, int width,
                                                      int height);

// Colour names per scene object (index id - 1) from a semantics sidecar
// ({"objects": [{"name", "color"}]}), matched by object name (ids may be renumbered on import).
std::vector<std::string> readObjectColors(const std::filesystem::path& sidecar, const assets::Scene& scene);

}  // namespace emnav::sim
