// Nav graphs on real meshes: the FZK-Haus IFC model (Debian assimp-testmodels) and a
// generated house. The IFC has no rooms, so coverage is checked by floor area: every spot
// of the ground floor where the agent fits lies near a node, and the ground floor's nodes
// are one component (its rooms are joined through their doors).
#include "assets/core/error.h"
#include "assets/importer.h"
#include "scenes/house_generator.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace emnav;
using namespace emnav::sim;

namespace {

const char* kFzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";

// Fraction of a 0.5 m grid of standing spots on floor height z (the agent fits) that lie
// within `radius` (horizontally) of a node on that floor.
double coverage(const PhysicsWorld& w, const NavGraph& g, float z, float radius, int* spots) {
  const auto& b = w.mesh()->bounds();
  int total = 0, near = 0;
  for (float x = b.min.x(); x < b.max.x(); x += 0.5f)
    for (float y = b.min.y(); y < b.max.y(); y += 0.5f) {
      auto f = w.floorBelow(Vec3(x, y, z + 0.2f), 0.4f);
      if (!f || !w.fits(*f)) continue;
      // Indoors only: a ceiling above.
      if (!w.ray(*f + Vec3(0, 0, 0.05f), *f + Vec3(0, 0, 10.0f))) continue;
      ++total;
      for (const auto& n : g.nodes())
        if (std::abs(n.floorPoint().z() - f->z()) < 0.3f &&
            std::hypot(n.position.x() - x, n.position.y() - y) < radius) {
          ++near;
          break;
        }
    }
  *spots = total;
  return total ? double(near) / total : 0.0;
}

}  // namespace

TEST(RealMeshes, FzkHausGroundFloor) {
  if (!std::filesystem::exists(kFzk)) GTEST_SKIP() << kFzk << " not installed (Debian assimp-testmodels)";
  assets::Scene scene;
  try {
    scene = assets::loadScene(kFzk);
  } catch (const Error& e) {
    GTEST_SKIP() << "cannot import the FZK-Haus yet: " << e.what();
  }
  GraphBuildReport rep;
  GraphBuilderConfig cfg;
  auto mesh = std::make_shared<const CollisionMesh>(scene);
  NavGraph g = buildNavGraph(scene, cfg, &rep, mesh);
  std::printf("FZK-Haus: %zu triangles, %d nodes, %d edges, mean edge %.2f m, degree %.2f, %d components, levels",
              scene.triangleCount(), g.size(), int(g.edges().size()), g.meanEdgeLength(), g.meanDegree(),
              g.componentCount());
  for (std::size_t l = 0; l < rep.levels.size(); ++l)
    std::printf(" %.2f m (%.1f m2)", rep.levels[l], rep.level_area[l]);
  std::printf(", %.2f s\n", rep.seconds_total);
  ASSERT_GE(rep.levels.size(), 1u);
  ASSERT_GT(g.size(), 5);
  // The ground floor: its nodes are one component.
  const float z0 = rep.levels[0];
  std::set<int> comps;
  int ground = 0;
  for (int i = 0; i < g.size(); ++i)
    if (g.node(i).floor == 0) comps.insert(g.component(i)), ++ground;
  EXPECT_GE(ground, 8);
  EXPECT_EQ(comps.size(), 1u) << "ground floor split into islands";
  // ... and cover it: standing spots are within the covering distance of a node.
  PhysicsWorld w(mesh, cfg.body);
  int spots = 0;
  const double cov = coverage(w, g, z0, cfg.spacing, &spots);
  std::printf("FZK-Haus ground floor: %d standing spots on a 0.5 m grid, %.1f %% within %.2f m of a node\n", spots,
              100.0 * cov, cfg.spacing);
  EXPECT_GT(spots, 100);
  EXPECT_GE(cov, 0.97);
}

TEST(RealMeshes, GeneratedHouse) {
  scenes::HouseParams p;
  p.seed = 3;
  scenes::House house = scenes::generateHouse(p);
  GraphBuildReport rep;
  NavGraph g = buildNavGraph(house.scene, {}, &rep);
  double area = 0;
  for (const auto& r : house.scene.regions) area += r.area();
  std::printf(
      "generated house (seed 3): %zu rooms, %.1f m2, %d nodes, %d edges, mean edge %.2f m, degree %.2f, %d "
      "components, %.2f s\n",
      house.scene.regions.size(), area, g.size(), int(g.edges().size()), g.meanEdgeLength(), g.meanDegree(),
      g.componentCount(), rep.seconds_total);
  EXPECT_EQ(g.componentCount(), 1);
  EXPECT_TRUE(rep.rooms_without_nodes.empty());
  for (const auto& n : g.nodes()) EXPECT_GE(n.room, 0) << n.id;
}

// Houses 2 and 14 of `emnav gen-houses --seed 1` had rooms left as islands: a pocket of floor
// behind furniture (now kept out by placement) and 0.6 m passages the 0.3 m sample grid
// missed (now 0.2 m).
TEST(RealMeshes, GeneratedHousesWithoutIslands) {
  for (int index : {2, 14}) {
    scenes::HouseParams p;
    p.seed = scenes::houseSeed(1, index);
    p.render_colors = false;
    const scenes::House house = scenes::generateHouse(p);
    GraphBuildReport rep;
    NavGraph g = buildNavGraph(house.scene, {}, &rep);
    EXPECT_EQ(g.componentCount(), 1) << "house " << index;
    EXPECT_TRUE(rep.rooms_without_nodes.empty()) << "house " << index;
    for (const auto& w : rep.warnings) ADD_FAILURE() << "house " << index << ": " << w;
  }
}
