// The `MatterSim` Python module's simulator: MatterSim's setter-then-initialize API over
// emnav's batch `sim::Simulator`, which already has MatterSim's stepping semantics.
//
// What this class adds: MatterSim's settings and defaults (320 x 240, vfov 0.8 rad,
// elevation limits +-0.94 rad in continuous mode), scans loaded from the nav-graph folder
// when first used (or all at initialize() with preloading; scans.txt, when present, lists
// the scans allowed), meshes from the dataset folder (`<scan>/house.glb`) only when
// rendering, and MatterSim's error kinds: std::invalid_argument for bad ids and sizes
// (Python ValueError), std::runtime_error for calls out of order.
#pragma once

#include "sim/nav/simulator.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace emnav::python {

class MatterSimulator {
 public:
  // Setters take effect at the next initialize(), as MatterSim's.
  void setDatasetPath(const std::string& p) { dataset_ = p; }
  void setNavGraphPath(const std::string& p) { navgraphs_ = p; }
  void setCameraResolution(int width, int height);
  void setCameraVFOV(double vfov);
  void setElevationLimits(double min, double max);
  void setDiscretizedViewingAngles(bool v) { discretized_ = v; }
  void setRenderingEnabled(bool v) { rendering_ = v; }
  void setDepthEnabled(bool v) { depth_ = v; }
  void setRestrictedNavigation(bool v) { restricted_ = v; }
  void setPreloadingEnabled(bool v) { preloading_ = v; }
  void setBatchSize(int n);
  void setCacheSize(int n) { cache_ = n; }  // kept for compatibility: scenes stay loaded
  bool renderingEnabled() const { return rendering_; }
  bool depthEnabled() const { return depth_; }

  void initialize();
  void close() { sim_.reset(); }

  void newEpisode(const std::vector<std::string>& scanIds, const std::vector<std::string>& viewpointIds,
                  const std::vector<double>& headings, const std::vector<double>& elevations);
  void makeAction(const std::vector<int>& indices, const std::vector<double>& headings,
                  const std::vector<double>& elevations);
  const std::vector<sim::SimState>& getState();
  // A copy of the states (they outlive the next action, as MatterSim's) whose locations'
  // `node` is MatterSim's `ix`: the viewpoint's index in its connectivity file, which counts
  // the excluded viewpoints the graph drops.
  std::vector<sim::SimState> copyStates();
  int batchSize() const { return batch_; }
  // The loop of tools/python/bench_mattersim.py, in C++, for its speed table: per episode a
  // random navigable location (a right turn when only "stay" is offered), makeAction, then a
  // copy of the states (as Python's getState), for `seconds`. Returns agent-steps per second.
  double benchmarkLoop(double seconds, unsigned seed);

 private:
  sim::Simulator& live(const char* call);
  void loadScan(const std::string& scan);

  std::filesystem::path dataset_ = "./data/v1/scans", navgraphs_ = "./connectivity";
  int width_ = 320, height_ = 240;
  double vfov_ = 0.8, min_elevation_ = -0.94, max_elevation_ = 0.94;
  bool discretized_ = false, rendering_ = true, depth_ = false, restricted_ = true, preloading_ = false;
  int batch_ = 1, cache_ = 200;
  std::optional<std::set<std::string>> allowed_;  // scans.txt, when the folder has one
  std::unique_ptr<sim::Simulator> sim_;
  std::map<std::string, std::vector<int>> file_index_;  // per scan: graph node -> file entry
};

}  // namespace emnav::python
