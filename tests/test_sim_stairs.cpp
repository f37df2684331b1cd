// The stair rule (sim/nav/physics_world.h) on real stairs: the FZK-Haus's spiral stair
// (Debian assimp-testmodels; 0.177 m risers, wedge treads, 1.44 m under the upper slab's
// edge) joins its two floors; Sweet Home 3D's stair models (Debian sweethome3d's jar, scaled
// as its example homes place them) join a ground slab and an upper slab with an opening over
// the stair; a stair drawn with every other riser, its treads plates, is climbed tread by tread
// from its foot. Negative cases: a 0.5 m ledge between two floors, and a wall, connect nothing.
#include "assets/core/error.h"
#include "assets/importer.h"
#include "assets/scene_builder.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

using namespace emnav;
using namespace emnav::sim;

namespace {

const char* kFzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";
const char* kSh3dJar = "/usr/share/sweethome3d/sweethome3d.jar";

// A closed hall [-3, 4] x [-2, 5] with walls and a roof 7.2 m up, a ground slab at 0 and an
// upper slab with its top at `top`, 0.12 m thick, open over [x0, x0 + w] x [y0, y0 + d];
// `inside(b, stairs)` adds what joins the floors (category stairs).
template <class Inside>
assets::Scene twoFloors(float top, float x0, float y0, float w, float d, Inside inside) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("concrete", Vec3(0.6f, 0.6f, 0.6f));
  b.box({-3, -2, 0}, {4, 5, 7.2f}, m, b.addObject("wall_0", "wall"), /*inward=*/true);
  const int floors = b.addObject("floor_0", "floor");
  b.box({-3, -2, -0.2f}, {4, 5, 0.0f}, m, floors);
  const float z0 = top - 0.12f;
  b.box({-3, -2, z0}, {x0, 5, top}, m, floors);
  b.box({x0 + w, -2, z0}, {4, 5, top}, m, floors);
  b.box({x0, -2, z0}, {x0 + w, y0, top}, m, floors);
  b.box({x0, y0 + d, z0}, {x0 + w, 5, top}, m, floors);
  inside(b, b.addObject("stairs_0", "stairs"), m);
  return b.build();
}

// The nodes per level, and whether one component holds nodes of both.
struct Floors {
  int lower = 0, upper = 0;
  bool joined = false;
};
Floors floorsOf(const NavGraph& g, float upper_z) {
  Floors f;
  std::map<int, int> comp_levels;  // component -> bitmask of levels
  for (int i = 0; i < g.size(); ++i) {
    const float z = g.node(i).floorPoint().z();
    const int level = z > upper_z - 0.1f ? 2 : z < 0.1f ? 1 : 0;
    f.upper += level == 2, f.lower += level == 1;
    comp_levels[g.component(i)] |= level;
  }
  for (const auto& [c, mask] : comp_levels) f.joined |= mask == 3;
  return f;
}

// The edges of the shortest path from the lowest node to the highest: the largest height
// change of one edge and the steepest rise per horizontal metre (empty path: -1, -1).
struct Climb {
  float dz = -1, slope = -1;
};
Climb climbOf(const NavGraph& g) {
  int lo = 0, hi = 0;
  for (int i = 0; i < g.size(); ++i) {
    if (g.node(i).position.z() < g.node(lo).position.z()) lo = i;
    if (g.node(i).position.z() > g.node(hi).position.z()) hi = i;
  }
  const auto path = g.shortestPath(lo, hi);
  Climb c;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec3 d = g.node(path[k]).position - g.node(path[k - 1]).position;
    c.dz = std::max(c.dz, std::abs(d.z()));
    c.slope = std::max(c.slope, std::abs(d.z()) / std::max(1e-3f, d.head<2>().norm()));
  }
  return c;
}

// One of Sweet Home 3D's stair models (its jar's resources), y-up in centimetres, unzipped
// into the build tree; empty when the jar or unzip is missing.
std::filesystem::path sh3dModel(const std::string& name) {
  if (!std::filesystem::exists(kSh3dJar)) return {};
  const auto dir = std::filesystem::path(testing::TempDir()) / "emnav_sh3d_stairs";
  const auto out = dir / "com/eteks/sweethome3d/io/resources" / name;
  if (!std::filesystem::exists(out)) {
    std::filesystem::create_directories(dir);
    const std::string cmd = "unzip -o -q " + std::string(kSh3dJar) + " com/eteks/sweethome3d/io/resources/" + name +
                            " -d " + dir.string() + " 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) return {};
  }
  return std::filesystem::exists(out) ? out : std::filesystem::path();
}

// The model's triangles scaled, as Sweet Home 3D does, to the piece's width x depth x
// height (m) and placed with its bounding box's corner at (x0, y0, 0).
void addModel(assets::SceneBuilder& b, const assets::Scene& model, Vec3 size, float x0, float y0, int material,
              int object) {
  assets::Aabb box;
  for (const auto& p : model.positions) box.extend(p);
  const Vec3 ext = box.max - box.min;
  auto place = [&](const Vec3& p) {
    const Vec3 u = (p - box.min).cwiseQuotient(ext);
    return Vec3(x0 + u.x() * size.x(), y0 + u.y() * size.y(), u.z() * size.z());
  };
  for (const auto& t : model.triangles)
    b.triangle(place(model.positions[t[0]]), place(model.positions[t[1]]), place(model.positions[t[2]]), material,
               object);
}

}  // namespace

TEST(Stairs, FzkHausFloorsAreOneGraph) {
  if (!std::filesystem::exists(kFzk)) GTEST_SKIP() << kFzk << " not installed (Debian assimp-testmodels)";
  const assets::Scene scene = assets::loadScene(kFzk);
  GraphBuildReport rep;
  const NavGraph g = buildNavGraph(scene, {}, &rep);
  ASSERT_EQ(rep.levels.size(), 2u);
  const Floors f = floorsOf(g, rep.levels[1]);
  std::printf("FZK-Haus: %d nodes (%d ground floor, %d upper floor), %d components, %.2f s\n", g.size(), f.lower,
              f.upper, g.componentCount(), rep.seconds_total);
  EXPECT_GE(f.lower, 20);
  EXPECT_GE(f.upper, 15);
  EXPECT_EQ(g.componentCount(), 1);
  // The climb goes edge by edge up the stair, no steeper than the stair (0.177 m risers on
  // treads 0.14 m deep on the walking line).
  const Climb c = climbOf(g);
  std::printf("FZK-Haus: climb's largest edge rise %.2f m, steepest %.2f m/m\n", c.dz, c.slope);
  EXPECT_GT(c.dz, 0.0f);
  EXPECT_LT(c.dz, rep.levels[1] - rep.levels[0]);
  EXPECT_LT(c.slope, 1.6f);
  // Without the stair rule the capsule fits on almost no tread: the upper floor is an island.
  GraphBuilderConfig off;
  off.body.stair_lift = 0;
  EXPECT_GT(buildNavGraph(scene, off).componentCount(), 1);
}

TEST(Stairs, Sh3dStairModelsJoinTwoFloors) {
  // As Sweet Home 3D's example homes place them (3BedroomHouseWithMezzanine.xml,
  // 3BedroomHouseWithAttic.xml): 88 x 284 x 362 cm (curve), 82 x 220 x 362 (straight), the
  // upper level 262 cm up (its floor's top; the model's top is the handrail, 1 m higher), the
  // cut-out the whole footprint.
  struct Piece {
    const char* model;
    Vec3 size;
  };
  const float upper = 2.62f;
  for (const Piece& piece :
       {Piece{"curveStaircase.obj", {0.88f, 2.84f, 3.62f}}, Piece{"staircase.obj", {0.82f, 2.20f, 3.62f}}}) {
    SCOPED_TRACE(piece.model);
    const auto path = sh3dModel(piece.model);
    if (path.empty()) GTEST_SKIP() << kSh3dJar << " (Debian sweethome3d) or unzip not installed";
    const assets::Scene model = assets::loadScene(path);
    const Vec3 s = piece.size;
    const assets::Scene scene =
        twoFloors(upper, 0.0f, 0.0f, s.x(), s.y(),
                  [&](assets::SceneBuilder& b, int obj, int m) { addModel(b, model, s, 0.0f, 0.0f, m, obj); });
    GraphBuildReport rep;
    const NavGraph g = buildNavGraph(scene, {}, &rep);
    const Floors f = floorsOf(g, upper);
    const Climb c = climbOf(g);
    GraphBuilderConfig off;
    off.body.stair_lift = 0;
    const int off_components = buildNavGraph(scene, off).componentCount();
    std::printf(
        "%s: %d nodes (%d ground, %d upper), %d components (%d without the stair rule), climb's largest edge rise "
        "%.2f m, steepest %.2f m/m, %.2f s\n",
        piece.model, g.size(), f.lower, f.upper, g.componentCount(), off_components, c.dz, c.slope, rep.seconds_total);
    EXPECT_GE(f.lower, 5);
    EXPECT_GE(f.upper, 5);
    EXPECT_TRUE(f.joined) << "the stair does not join the floors";
    EXPECT_EQ(g.componentCount(), 1);
    EXPECT_GT(c.dz, 0.0f);
    EXPECT_LT(c.dz, upper);
    EXPECT_LT(c.slope, 1.6f);
  }
}

// A straight flight of 10 risers of 0.18 m and 0.3 m treads, 1 m wide, up to an upper floor
// 1.8 m up; with `wall`, a wall across the hall (and the flight) at its middle.
assets::Scene flight(bool wall) {
  return twoFloors(1.8f, 0.0f, 0.0f, 1.0f, 3.0f, [&](assets::SceneBuilder& b, int obj, int m) {
    for (int k = 1; k <= 10; ++k) b.box({0.0f, 0.3f * float(k - 1), 0.0f}, {1.0f, 0.3f * float(k), 0.18f * k}, m, obj);
    if (wall) b.box({-3.0f, 1.5f, 0.0f}, {4.0f, 1.6f, 7.2f}, m, b.addObject("wall_1", "wall"));
  });
}

TEST(Stairs, ALedgeOrAWallDoesNotJoinFloors) {
  // A 0.5 m ledge, labelled as stairs so that the rule is on: half the hall raised 0.5 m.
  assets::SceneBuilder lb;
  const int m = lb.addMaterial("concrete", Vec3(0.6f, 0.6f, 0.6f));
  lb.box({-3, -2, 0}, {4, 5, 3.0f}, m, lb.addObject("wall_0", "wall"), /*inward=*/true);
  lb.box({-3, -2, -0.2f}, {4, 5, 0.0f}, m, lb.addObject("floor_0", "floor"));
  lb.box({0.5f, -2, 0.0f}, {4, 5, 0.5f}, m, lb.addObject("stairs_0", "stairs"));
  GraphBuildReport rep;
  const NavGraph ledge = buildNavGraph(lb.build(), {}, &rep);
  const Floors f = floorsOf(ledge, 0.5f);
  EXPECT_GT(f.lower, 0);
  EXPECT_GT(f.upper, 0);
  EXPECT_FALSE(f.joined) << "a 0.5 m ledge was climbed";
  // The same flight joins its floors, and with a wall across it does not.
  const NavGraph open = buildNavGraph(flight(false), {}, &rep);
  EXPECT_TRUE(floorsOf(open, 1.8f).joined);
  const NavGraph walled = buildNavGraph(flight(true), {}, &rep);
  const Floors fw = floorsOf(walled, 1.8f);
  EXPECT_GT(fw.lower, 0);
  EXPECT_GT(fw.upper, 0);
  EXPECT_FALSE(fw.joined) << "walked through a wall";
}

// A stair drawn as Allplan's IFC2x export draws Smiley West's: every other riser (0.34 m, climbed
// at its drawn riser), each tread a 3 cm plate, the flight 0.8 m between walls (the least a
// dwelling's main stair may be), up to the upper slab 2.72 m up through its opening. Its units'
// storeys were joined or not by the graph's seed (2 of 5 units cut off at seed 1).
assets::Scene platedFlight() {
  const float rise = 0.34f, going = 0.3f, width = 0.8f;
  return twoFloors(8 * rise, 0.0f, 0.0f, width, 7 * going, [&](assets::SceneBuilder& b, int obj, int m) {
    for (int k = 1; k < 8; ++k)
      b.box({0.0f, going * float(k - 1), rise * float(k) - 0.03f}, {width, going * float(k), rise * float(k)}, m, obj);
    const int walls = b.addObject("wall_1", "wall");
    b.box({-0.1f, -1.0f, 0.0f}, {0.0f, 7 * going, 7.2f}, m, walls);
    b.box({width, -1.0f, 0.0f}, {width + 0.1f, 7 * going, 7.2f}, m, walls);
  });
}

TEST(Stairs, AStepIsOntoTheTreadAboveNotUnderIt) {
  // From the front of one tread onto the next and back: the foot goes onto the plate 0.34 m up
  // (down), not onto the tread behind with the body under the plate (out over the edge).
  const auto mesh = std::make_shared<const CollisionMesh>(platedFlight());
  const PhysicsWorld world(mesh);
  for (int k = 1; k < 7; ++k) {
    SCOPED_TRACE("tread " + std::to_string(k));
    const float y = 0.3f * float(k) - 0.05f, z = 0.34f * float(k);
    const Vec3 on(0.4f, y, z), next(0.4f, y + 0.1f, z + 0.34f);
    ASSERT_TRUE(world.fitsOnStair(on));
    const auto f = world.step(on, next.x(), next.y());
    ASSERT_TRUE(f.has_value());
    EXPECT_NEAR(f->z(), next.z(), 0.01f);
    EXPECT_TRUE(world.canMoveStraight(on, next));
    EXPECT_TRUE(world.canMoveStraight(next, on));
  }
}

TEST(Stairs, ADrawnFlightJoinsItsFloorsFromItsFoot) {
  // The floor at the flight's foot, where the capsule no longer fits, is on the stair: a drawn
  // riser above it (not a body's step) is its tread. Every seed's graph climbs from it.
  const assets::Scene scene = platedFlight();
  int joined = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    GraphBuilderConfig cfg;
    cfg.seed = seed;
    const Floors f = floorsOf(buildNavGraph(scene, cfg), 8 * 0.34f);
    EXPECT_GT(f.lower, 0);
    EXPECT_GT(f.upper, 0);
    joined += f.joined;
  }
  EXPECT_EQ(joined, 8);
}
