#include "tools/python/mattersim_simulator.h"

#include "assets/core/error.h"
#include "assets/importer.h"
#include "render/renderer.h"
#include "sim/nav/connectivity.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <random>
#include <stdexcept>

namespace emnav::python {

namespace fs = std::filesystem;

namespace {

void checkSize(const char* call, std::size_t got, int batch, const char* what) {
  if (got != std::size_t(batch))
    throw std::invalid_argument(std::string("MatterSim: ") + call + ": " + std::to_string(got) + " " + what +
                                " for batch size " + std::to_string(batch));
}

}  // namespace

void MatterSimulator::setCameraResolution(int width, int height) {
  if (width < 1 || height < 1) throw std::invalid_argument("MatterSim: setCameraResolution needs a positive size");
  width_ = width, height_ = height;
}

void MatterSimulator::setCameraVFOV(double vfov) {
  if (!(vfov > 0 && vfov < M_PI)) throw std::invalid_argument("MatterSim: setCameraVFOV needs 0 < vfov < pi radians");
  vfov_ = vfov;
}

void MatterSimulator::setElevationLimits(double min, double max) {
  if (!(min < max)) throw std::invalid_argument("MatterSim: setElevationLimits needs min < max");
  min_elevation_ = min, max_elevation_ = max;
}

void MatterSimulator::setBatchSize(int n) {
  if (n < 1) throw std::invalid_argument("MatterSim: setBatchSize needs at least 1");
  batch_ = n;
}

void MatterSimulator::initialize() {
  if (!fs::is_directory(navgraphs_))
    throw std::invalid_argument("MatterSim: nav graph path " + navgraphs_.string() + " is not a folder");
  allowed_.reset();
  file_index_.clear();
  if (std::ifstream in(navgraphs_ / "scans.txt"); in) {
    allowed_.emplace();
    for (std::string s; in >> s;) allowed_->insert(s);
  }
  sim::SimulatorConfig cfg;
  cfg.batch_size = batch_;
  cfg.discretized = discretized_;
  cfg.navigable_in_view_only = restricted_;
  cfg.camera = {width_, height_, float(vfov_)};
  cfg.render = rendering_;
  cfg.render_options.outputs = render::kRGB | (depth_ ? render::kDepth : 0u);
  cfg.min_elevation = float(min_elevation_), cfg.max_elevation = float(max_elevation_);
  sim_ = std::make_unique<sim::Simulator>(cfg);
  if (preloading_) {
    std::vector<std::string> scans;
    if (allowed_) scans.assign(allowed_->begin(), allowed_->end());
    for (const auto& f : fs::directory_iterator(navgraphs_)) {
      const std::string name = f.path().filename().string();
      const std::string tail = "_connectivity.json";
      if (!allowed_ && name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
        scans.push_back(sim::scanFromConnectivityFile(f.path()));
    }
    for (const auto& s : scans) loadScan(s);
  }
}

sim::Simulator& MatterSimulator::live(const char* call) {
  if (!sim_) throw std::runtime_error(std::string("MatterSim: ") + call + " before initialize()");
  return *sim_;
}

void MatterSimulator::loadScan(const std::string& scan) {
  if (allowed_ && !allowed_->count(scan))
    throw std::invalid_argument("MatterSim: scan " + scan + " is not in " + (navgraphs_ / "scans.txt").string());
  const fs::path file = sim::connectivityPath(navgraphs_, scan);
  if (!fs::exists(file)) throw std::invalid_argument("MatterSim: unknown scan " + scan + " (no " + file.string() + ")");
  std::shared_ptr<const render::Renderer> renderer;
  try {
    auto graph = std::make_shared<const sim::NavGraph>(sim::readConnectivity(file));
    std::map<std::string, int> entry;
    int n = 0;
    for (const auto& e : nlohmann::json::parse(std::ifstream(file))) entry[e.at("image_id").get<std::string>()] = n++;
    auto& ix = file_index_[scan];
    for (const auto& node : graph->nodes()) ix.push_back(entry.at(node.id));
    if (rendering_) {
      const fs::path mesh = dataset_ / scan / "house.glb";
      if (!fs::exists(mesh))
        throw std::invalid_argument("MatterSim: no mesh " + mesh.string() +
                                    " (setRenderingEnabled(False) runs on graphs alone)");
      renderer = render::makeRenderer(std::make_shared<const assets::Scene>(assets::loadScene(mesh)));
    }
    sim_->addScan(graph, renderer);
  } catch (const Error& e) {
    throw std::invalid_argument(std::string("MatterSim: ") + e.what());
  }
}

std::vector<sim::SimState> MatterSimulator::copyStates() {
  std::vector<sim::SimState> out = getState();
  for (auto& s : out) {
    const auto& ix = file_index_.at(s.scanId);
    s.location.node = ix[std::size_t(s.location.node)];
    for (auto& l : s.navigableLocations) l.node = ix[std::size_t(l.node)];
  }
  return out;
}

void MatterSimulator::newEpisode(const std::vector<std::string>& scanIds, const std::vector<std::string>& viewpointIds,
                                 const std::vector<double>& headings, const std::vector<double>& elevations) {
  sim::Simulator& s = live("newEpisode");
  checkSize("newEpisode", scanIds.size(), batch_, "scanIds");
  checkSize("newEpisode", viewpointIds.size(), batch_, "viewpointIds");
  checkSize("newEpisode", headings.size(), batch_, "headings");
  checkSize("newEpisode", elevations.size(), batch_, "elevations");
  for (std::size_t i = 0; i < scanIds.size(); ++i) {
    if (!s.hasScan(scanIds[i])) loadScan(scanIds[i]);
    if (!s.graph(scanIds[i])->contains(viewpointIds[i]))
      throw std::invalid_argument("MatterSim: could not find viewpoint id " + viewpointIds[i] + " in scan " +
                                  scanIds[i]);
  }
  s.newEpisode(scanIds, viewpointIds, std::vector<float>(headings.begin(), headings.end()),
               std::vector<float>(elevations.begin(), elevations.end()));
}

void MatterSimulator::makeAction(const std::vector<int>& indices, const std::vector<double>& headings,
                                 const std::vector<double>& elevations) {
  sim::Simulator& s = live("makeAction");
  checkSize("makeAction", indices.size(), batch_, "indices");
  checkSize("makeAction", headings.size(), batch_, "headings");
  checkSize("makeAction", elevations.size(), batch_, "elevations");
  const auto& states = getState();  // validate every index before moving any episode
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (indices[i] < 0 || indices[i] >= int(states[i].navigableLocations.size()))
      throw std::invalid_argument("MatterSim: invalid action index " + std::to_string(indices[i]) + " for episode " +
                                  std::to_string(i) + " (" + std::to_string(states[i].navigableLocations.size()) +
                                  " navigable locations)");
  s.makeAction(indices, std::vector<float>(headings.begin(), headings.end()),
               std::vector<float>(elevations.begin(), elevations.end()));
}

double MatterSimulator::benchmarkLoop(double seconds, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<sim::SimState> states = copyStates();
  const auto n = static_cast<std::size_t>(batch_);
  std::vector<int> idx(n);
  std::vector<double> heading(n), elevation(n, 0.0);
  std::size_t steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (elapsed() < seconds) {
    for (std::size_t i = 0; i < states.size(); ++i) {
      idx[i] = std::uniform_int_distribution<int>(0, int(states[i].navigableLocations.size()) - 1)(rng);
      heading[i] = idx[i] == 0 ? 1.0 : 0.0;
    }
    makeAction(idx, heading, elevation);
    states = copyStates();
    steps += std::size_t(batch_);
  }
  return double(steps) / elapsed();
}

const std::vector<sim::SimState>& MatterSimulator::getState() {
  try {
    return live("getState").getState();
  } catch (const Error& e) {
    throw std::runtime_error(std::string("MatterSim: ") + e.what());
  }
}

}  // namespace emnav::python
