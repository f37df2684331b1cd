#include "agent/vision/vision_dataset.h"

#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "assets/importer.h"
#include "render/panorama.h"
#include "render/parallel.h"
#include "render/renderer.h"
#include "sim/episodes/task_house.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/connectivity.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>

namespace emnav::agent {

namespace fs = std::filesystem;

std::vector<VisionHouse> listVisionHouses(const fs::path& houses_dir, const fs::path& graphs_dir) {
  std::error_code ec;
  const fs::path index = houses_dir / "houses.json";
  // gen-houses always writes houses.json; without it the splits would be guessed, and a
  // guessed split could put a held-out house into pre-training.
  if (!fs::exists(index, ec)) throw Error(index.string(), "no such file (expected `emnav gen-houses` output)");
  std::vector<VisionHouse> out;
  for (const auto& ref : sim::listHouses(houses_dir)) {
    VisionHouse h;
    h.scan = ref.scan;
    h.split = ref.split;
    h.mesh = ref.dir / "house.glb";
    if (!fs::exists(h.mesh, ec))
      throw Error(h.mesh.string(), "no such file (house '" + ref.scan + "' of " + index.string() + ")");
    h.connectivity = sim::connectivityPath(graphs_dir, ref.scan);
    if (!fs::exists(h.connectivity, ec))
      throw Error(h.connectivity.string(), "no such file (graph of house '" + ref.scan + "')");
    h.graph = std::make_shared<const sim::NavGraph>(sim::readConnectivity(h.connectivity));
    if (h.graph->size() == 0) throw Error(h.connectivity.string(), "graph has no nodes");
    out.push_back(std::move(h));
  }
  return out;
}

void loadScenes(std::vector<VisionHouse>& houses, int threads) {
  std::mutex mu;
  std::exception_ptr failure;
  render::parallelFor(houses.size(), std::max(1, threads), [&](std::size_t h, int) {
    if (houses[h].scene) return;
    try {
      assets::ImportOptions io;
      io.log_warnings = false;
      houses[h].scene = std::make_shared<const assets::Scene>(assets::loadScene(houses[h].mesh, io));
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!failure) failure = std::current_exception();
    }
  });
  if (failure) std::rethrow_exception(failure);
}

LabelSpace labelSpace(const std::vector<VisionHouse>& houses) {
  std::set<std::string> rooms, cats;
  for (const auto& h : houses) {
    if (!h.scene) throw Error(h.mesh.string(), "scene not loaded");
    for (const auto& r : h.scene->regions)
      if (!r.label.empty()) rooms.insert(r.label);
    for (const auto& c : h.scene->categories)
      if (sim::isLandmarkCategory(c)) cats.insert(c);
  }
  return {{rooms.begin(), rooms.end()}, {cats.begin(), cats.end()}};
}

int nodeRegion(const assets::Scene& scene, const sim::NavNode& node) {
  if (node.room >= 0 && std::size_t(node.room) < scene.regions.size()) return node.room;
  return scene.regionAt(node.floorPoint());
}

std::vector<std::uint8_t> visibleCategories(const render::ImageI& category_image, const assets::Scene& scene,
                                            const std::vector<std::string>& categories, double min_fraction) {
  std::vector<int> count(scene.categories.size(), 0);
  for (int c : category_image.data)
    if (c > 0 && std::size_t(c) < count.size()) ++count[std::size_t(c)];
  std::vector<std::uint8_t> out(categories.size(), 0);
  const double need = min_fraction * double(category_image.data.size());
  for (std::size_t c = 1; c < count.size(); ++c) {
    if (count[c] == 0 || double(count[c]) < need) continue;
    auto it = std::lower_bound(categories.begin(), categories.end(), scene.categories[c]);
    if (it != categories.end() && *it == scene.categories[c]) out[std::size_t(it - categories.begin())] = 1;
  }
  return out;
}

std::vector<std::uint8_t> visibleRoomTypes(const render::ImageI& region_image, const assets::Scene& scene,
                                           const std::vector<std::string>& room_types, double min_fraction) {
  std::vector<int> count(room_types.size(), 0);
  // Region index -> label index, once per image rather than a search per pixel.
  std::vector<int> type_of(scene.regions.size(), -1);
  for (std::size_t r = 0; r < scene.regions.size(); ++r) {
    auto it = std::lower_bound(room_types.begin(), room_types.end(), scene.regions[r].label);
    if (it != room_types.end() && *it == scene.regions[r].label) type_of[r] = int(it - room_types.begin());
  }
  for (int r : region_image.data)
    if (r >= 0 && std::size_t(r) < type_of.size() && type_of[std::size_t(r)] >= 0)
      ++count[std::size_t(type_of[std::size_t(r)])];
  std::vector<std::uint8_t> out(room_types.size(), 0);
  const double need = min_fraction * double(region_image.data.size());
  for (std::size_t t = 0; t < count.size(); ++t) out[t] = count[t] > 0 && double(count[t]) >= need;
  return out;
}

std::vector<float> coarseLogDepth(const render::ImageF& depth, int rows, int cols) {
  std::vector<double> sum(std::size_t(rows * cols), 0.0);
  std::vector<int> n(sum.size(), 0);
  for (int y = 0; y < depth.height; ++y) {
    const int r = std::min(rows - 1, y * rows / depth.height);
    for (int x = 0; x < depth.width; ++x) {
      const int c = std::min(cols - 1, x * cols / depth.width);
      float d = depth.at(x, y);
      if (!(d > 0) || !std::isfinite(d)) d = kFarDepth;
      d = std::clamp(d, kNearDepth, kFarDepth);
      sum[std::size_t(r * cols + c)] += std::log(d);
      ++n[std::size_t(r * cols + c)];
    }
  }
  std::vector<float> out(sum.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = n[i] ? float(sum[i] / n[i]) : std::log(kFarDepth);
  return out;
}

ViewSet renderViewSet(std::vector<VisionHouse>& houses, const LabelSpace& labels, const VisionTrainConfig& cfg,
                      bool keep_scenes) {
  ViewSet vs;
  vs.width = cfg.net.width;
  vs.height = cfg.net.height;
  vs.depth_rows = cfg.net.depth_rows;
  vs.depth_cols = cfg.net.depth_cols;
  vs.labels = labels;
  std::vector<std::size_t> first(houses.size() + 1, 0);
  for (std::size_t h = 0; h < houses.size(); ++h) {
    vs.scans.push_back(houses[h].scan);
    vs.splits.push_back(houses[h].split);
    const auto& g = *houses[h].graph;
    for (int i = 0; i < g.size(); ++i) vs.nodes.push_back({int(h), g.node(i).id, -1, -1});
    first[h + 1] = vs.nodes.size();
  }
  const std::size_t n = vs.nodes.size(), cats = labels.categories.size(), types = labels.room_types.size();
  vs.rgb.resize(n * 36 * vs.imageBytes());
  vs.objects.assign(n * 36 * cats, 0);
  vs.view_rooms.assign(n * 36 * types, 0);
  vs.depth.resize(n * 36 * vs.depthCells());

  render::Intrinsics k;
  k.width = cfg.net.width;
  k.height = cfg.net.height;
  k.vfov = float(cfg.vfov_degrees * M_PI / 180.0);
  render::RenderOptions opt;  // RGB + depth + semantics, textured
  Progress bar("render views", n, cfg.progress && isatty(2));
  std::mutex mu;
  std::exception_ptr failure;
  double load_s = 0, render_s = 0;
  // Houses in parallel, one Embree thread each: scene import is serial per house, so this
  // keeps both cores busy where a per-panorama pool would wait on the importer.
  render::parallelFor(houses.size(), std::max(1, cfg.threads), [&](std::size_t h, int) {
    try {
      using clock = std::chrono::steady_clock;
      const auto t0 = clock::now();
      VisionHouse& house = houses[h];
      assets::ScenePtr scene = house.scene;
      if (!scene) {
        assets::ImportOptions io;
        io.log_warnings = false;
        scene = std::make_shared<const assets::Scene>(assets::loadScene(house.mesh, io));
      }
      const auto t1 = clock::now();
      auto renderer = render::makeRenderer(scene, {"embree", 1});
      std::vector<render::Frame> frames;
      const auto& g = *house.graph;
      for (int i = 0; i < g.size(); ++i) {
        const std::size_t node = first[h] + std::size_t(i);
        ViewNode& vn = vs.nodes[node];
        vn.region = nodeRegion(*scene, g.node(i));
        if (vn.region >= 0) {
          const std::string& label = scene->regions[std::size_t(vn.region)].label;
          auto it = std::lower_bound(labels.room_types.begin(), labels.room_types.end(), label);
          vn.room = it != labels.room_types.end() && *it == label ? int(it - labels.room_types.begin()) : -1;
        }
        renderer->renderViews(render::panoramaPoses(g.node(i).position), k, opt, frames);
        for (int v = 0; v < 36; ++v) {
          const render::Frame& f = frames[std::size_t(v)];
          std::copy(f.rgb.data.begin(), f.rgb.data.end(),
                    vs.rgb.begin() + std::ptrdiff_t((node * 36 + v) * vs.imageBytes()));
          const auto vis = visibleCategories(f.category, *scene, labels.categories, cfg.object_min_fraction);
          std::copy(vis.begin(), vis.end(), vs.objects.begin() + std::ptrdiff_t((node * 36 + v) * cats));
          const auto seen = visibleRoomTypes(f.region, *scene, labels.room_types, cfg.room_view_min_fraction);
          std::copy(seen.begin(), seen.end(), vs.view_rooms.begin() + std::ptrdiff_t((node * 36 + v) * types));
          const auto d = coarseLogDepth(f.depth, cfg.net.depth_rows, cfg.net.depth_cols);
          std::copy(d.begin(), d.end(), vs.depth.begin() + std::ptrdiff_t((node * 36 + v) * vs.depthCells()));
        }
        bar.tick();
      }
      const auto t2 = clock::now();
      std::lock_guard<std::mutex> lock(mu);
      load_s += std::chrono::duration<double>(t1 - t0).count();
      render_s += std::chrono::duration<double>(t2 - t1).count();
      if (keep_scenes) house.scene = scene;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!failure) failure = std::current_exception();
    }
  });
  if (failure) std::rethrow_exception(failure);
  if (!keep_scenes)
    for (auto& h : houses) h.scene.reset();
  vs.load_seconds = load_s;
  vs.render_seconds = render_s;
  return vs;
}

}  // namespace emnav::agent
