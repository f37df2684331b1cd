// A MatterSim-like simulator over emnav nav graphs: a batch of episodes, each at a
// viewpoint with a heading and an elevation, moving along graph edges.
//
// As MatterSim (Anderson et al. 2018, batch API):
// - newEpisode(scanIds, viewpointIds, headings, elevations); makeAction(indices, headings,
//   elevations) moves to navigableLocations[index] (0 = stay), keeping the absolute heading,
//   then turns by the given heading/elevation changes (discretized: by +-30 degrees, by
//   their sign; elevation within -30..+30 degrees); every action counts one step.
// - navigableLocations[0] is the current viewpoint; the others are the neighbours within
//   the horizontal field of view (all of them when `navigable_in_view_only` is false),
//   sorted by angular distance sqrt(rel_heading^2 + rel_elevation^2) from the view centre.
// - viewIndex = 12 * elevationIndex + headingIndex.
// Scenes, graphs and renderers are shared immutable objects (shared_ptr<const ...>);
// per-episode state is small. Stepping without rendering costs a few hundred nanoseconds:
// neighbour directions are precomputed per node.
#pragma once

#include "render/panorama.h"
#include "render/renderer.h"
#include "sim/nav/nav_graph.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace emnav::sim {

struct SimulatorConfig {
  int batch_size = 1;
  bool discretized = true;             // MatterSim's setDiscretizedViewingAngles
  bool navigable_in_view_only = true;  // MatterSim: only neighbours inside the horizontal FOV
  render::Intrinsics camera;           // 640 x 480, vfov 60 degrees
  bool render = false;                 // render the current view in getState()
  render::RenderOptions render_options;
  float min_elevation = -float(M_PI) / 2, max_elevation = float(M_PI) / 2;  // continuous mode
};

struct NavigableLocation {
  std::string viewpointId;
  int node = -1;          // index in the graph
  Vec3 point;             // camera position
  float rel_heading = 0;  // (-pi, pi], clockwise positive
  float rel_elevation = 0;
  float rel_distance = 0;
};

struct SimState {
  std::string scanId;
  int step = 0;
  NavigableLocation location;  // the current viewpoint (rel_* are 0)
  float heading = 0;           // [0, 2pi)
  float elevation = 0;
  int viewIndex = 0;
  std::vector<NavigableLocation> navigableLocations;
  render::Frame view;  // when SimulatorConfig::render
};

// A neighbour in the panoramic action space (as R2R-EnvDrop / RCM): every neighbour with
// the one of the 36 views whose centre is closest to it.
struct Candidate {
  int node = -1;
  std::string viewpointId;
  int pointId = 0;                                 // view index 0..35
  float heading = 0, elevation = 0, distance = 0;  // absolute heading/elevation to it
};

class Simulator {
 public:
  explicit Simulator(SimulatorConfig cfg = {});
  // Registers a scan; renderer may be null (no images).
  void addScan(NavGraphPtr graph, std::shared_ptr<const render::Renderer> renderer = nullptr);
  bool hasScan(const std::string& scan) const { return scans_.count(scan) != 0; }
  NavGraphPtr graph(const std::string& scan) const;
  const SimulatorConfig& config() const { return cfg_; }

  // Throws emnav::Error for an unknown scan or viewpoint or a size mismatch.
  void newEpisode(const std::vector<std::string>& scanIds, const std::vector<std::string>& viewpointIds,
                  const std::vector<float>& headings, const std::vector<float>& elevations);
  void makeAction(const std::vector<int>& index, const std::vector<float>& heading,
                  const std::vector<float>& elevation);
  const std::vector<SimState>& getState();

  // The panoramic candidates of episode i's current viewpoint.
  const std::vector<Candidate>& candidates(int i) const;
  // Renders the 36-view panorama at episode i's viewpoint (needs a renderer).
  render::Panorama panorama(int i, const render::Intrinsics& k, const render::RenderOptions& opt = {}) const;
  // Renders the current view of episode i into `out`.
  void renderView(int i, render::Frame& out) const;

 private:
  struct Scan {
    NavGraphPtr graph;
    std::shared_ptr<const render::Renderer> renderer;
    std::vector<std::vector<Candidate>> candidates;  // per node
  };
  struct Episode {
    const Scan* scan = nullptr;
    int node = -1;
    float heading = 0, elevation = 0;
    int step = 0;
  };
  void populate(int i);
  const Scan& scanOf(const std::string& id) const;

  SimulatorConfig cfg_;
  float half_hfov_;
  std::map<std::string, Scan> scans_;
  std::vector<Episode> episodes_;
  std::vector<SimState> states_;
  bool stale_ = true;
};

}  // namespace emnav::sim
