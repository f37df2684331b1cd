// A real mesh nobody on the project made: a panorama inside the ground floor of the FZK-Haus
// (Debian's assimp-testmodels, IFC, metres, y-up) has plausible depth in every view and sees
// walls, slabs (floor/ceiling) and more.
#include "assets/furniture_categories.h"
#include "assets/importer.h"
#include "render/panorama.h"
#include "render/ray_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

using namespace emnav;

namespace {
const char* kFzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";

// Probes from p: straight down, straight up and a horizontal ring of 72 rays.
struct Probe {
  float down = 0, up = 0, ring_min = 0, ring_max = 0;
  bool ring_closed = false;
};

Probe probe(const render::Renderer& r, const render::Vec3& p) {
  render::RayImage rays;
  rays.width = 74, rays.height = 1;
  rays.origins = {p};
  rays.directions.push_back(render::Vec3(0, 0, -1));
  rays.directions.push_back(render::Vec3(0, 0, 1));
  for (int i = 0; i < 72; ++i) {
    const float a = float(i) * float(M_PI) / 36.0f;
    rays.directions.push_back(render::Vec3(std::sin(a), std::cos(a), 0));
  }
  render::RenderOptions opt;
  opt.outputs = render::kDepth;
  render::Frame f;
  render::renderRays(r, rays, opt, f);
  Probe pr;
  pr.down = f.depth.data[0], pr.up = f.depth.data[1];
  pr.ring_min = INFINITY, pr.ring_closed = true;
  for (int i = 2; i < 74; ++i) {
    const float d = f.depth.data[std::size_t(i)];
    if (!(d > 0)) pr.ring_closed = false;
    pr.ring_min = std::min(pr.ring_min, d), pr.ring_max = std::max(pr.ring_max, d);
  }
  return pr;
}
}  // namespace

TEST(FzkHaus, PanoramaInsideTheGroundFloorHasPlausibleDepthEverywhere) {
  if (!std::filesystem::exists(kFzk))
    GTEST_SKIP() << kFzk << " not installed (tools/install-deps.sh --test installs assimp-testmodels)";
  assets::Scene loaded;
  try {
    loaded = assets::loadScene(kFzk);
  } catch (const std::exception& e) {
    FAIL() << "cannot import " << kFzk << ": " << e.what();
  }
  auto scene = std::make_shared<const assets::Scene>(std::move(loaded));
  const assets::Aabb bb = scene->bounds();
  // A two-storey house in metres, z up after the import.
  ASSERT_GT(bb.size().z(), 4.0f);
  ASSERT_LT(bb.size().z(), 15.0f);
  ASSERT_LT(bb.size().x(), 40.0f);
  auto r = render::makeRenderer(scene, {"embree", 2});

  // Search the ground floor for an enclosed spot: floor 1.2-1.8 m below, a ceiling above,
  // walls all around within 15 m; the spot farthest from its nearest wall wins.
  render::Vec3 best(0, 0, 0);
  float best_clear = 0;
  for (float z = bb.min.z() + 1.0f; z < bb.min.z() + 3.0f; z += 0.25f)
    for (float x = bb.min.x() + 0.25f; x < bb.max.x(); x += 0.5f)
      for (float y = bb.min.y() + 0.25f; y < bb.max.y(); y += 0.5f) {
        const render::Vec3 p(x, y, z);
        const Probe pr = probe(*r, p);
        if (!(pr.down > 1.2f && pr.down < 1.8f && pr.up > 0.6f && pr.up < 3.5f && pr.ring_closed &&
              pr.ring_max < 15.0f))
          continue;
        if (pr.ring_min > best_clear) best_clear = pr.ring_min, best = p;
      }
  ASSERT_GT(best_clear, 0.8f) << "no enclosed spot with 0.8 m clearance found in the ground floor";

  const render::Intrinsics k{64, 48, float(M_PI) / 3.0f};
  const render::Panorama pano = render::renderPanorama(*r, best, k);
  std::set<std::string> categories;
  std::set<int> objects;
  for (int v = 0; v < render::kViews; ++v) {
    const render::Frame& f = pano.views[std::size_t(v)];
    int hits = 0, plausible = 0;
    for (std::size_t i = 0; i < f.depth.data.size(); ++i) {
      const float d = f.depth.data[i];
      ASSERT_TRUE(std::isfinite(d));
      if (d > 0) ++hits;
      if (d >= 0.3f && d <= 15.0f) ++plausible;
      if (f.object.data[i] > 0) {
        objects.insert(f.object.data[i]);
        categories.insert(scene->categories[std::size_t(f.category.data[i])]);
      }
    }
    const int n = int(f.depth.data.size());
    EXPECT_GE(hits, n * 95 / 100) << "view " << v << " at " << best.transpose() << " is mostly empty";
    EXPECT_GE(plausible, hits * 99 / 100) << "view " << v << ": depth outside 0.3-15 m";
  }
  // Walls, floor/ceiling slabs and other elements (doors, windows, furniture) are all seen.
  std::string seen;
  for (const auto& c : categories) seen += c + " ";
  EXPECT_GE(objects.size(), 5u) << seen;
  auto has = [&](const char* word) {
    return std::any_of(categories.begin(), categories.end(), [&](std::string c) {
      std::transform(c.begin(), c.end(), c.begin(), ::tolower);
      return c.find(word) != std::string::npos;
    });
  };
  EXPECT_TRUE(has("wall")) << seen;
  EXPECT_TRUE(has("slab") || has("floor")) << seen;
  // Furniture: generic, or named by its IFC element's name since #18 (the bed is "bed").
  const auto& furniture = assets::furnitureCategoryNames();
  EXPECT_TRUE(has("furni") || std::any_of(categories.begin(), categories.end(),
                                          [&](const std::string& c) {
                                            return std::find(furniture.begin(), furniture.end(), c) != furniture.end();
                                          }))
      << seen;
  std::cout << "camera " << best.transpose() << ", clearance " << best_clear << " m, categories seen: " << seen << "\n";
}
