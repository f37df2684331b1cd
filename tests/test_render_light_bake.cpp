// Baked light (render/light_bake.h) on scenes built for each effect: a lamp lights what faces
// it and is near, a table shadows the floor under it, corners are darker (ambient occlusion),
// a window lights the floor in front of it and not the room behind a wall; the same bake
// whatever the thread count; subdivision (assets/mesh_subdivide.h) keeps the surface and its
// seams; the light survives a .glb round trip.
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/mesh_subdivide.h"
#include "assets/scene_builder.h"
#include "render/light_bake.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <set>

using namespace emnav;
using assets::Vec3;

namespace {

// A 6 x 4 x 2.7 m room (faces inwards) with a table (1 x 1 m, 0.75 m high) near one corner,
// and a closed 2 m room beyond its east wall (x 6..8).
assets::Scene twoRooms() {
  assets::SceneBuilder b;
  const int m = b.addMaterial("white", Vec3::Constant(0.8f));
  b.box(Vec3(0, 0, 0), Vec3(6, 4, 2.7f), m, b.addObject("room", "wall"), true);
  b.box(Vec3(6, 0, 0), Vec3(8, 4, 2.7f), m, b.addObject("closet", "wall"), true);
  b.box(Vec3(1, 1, 0), Vec3(2, 2, 0.75f), m, b.addObject("table", "dining table"));
  assets::Scene s = b.build();
  assets::subdivideTriangles(s, 0.25f, std::vector<bool>(s.triangles.size(), true));
  return s;
}

// The light of the vertex nearest p among those whose normal is n.
Vec3 lightAt(const assets::Scene& s, const Vec3& p, const Vec3& n) {
  float best = std::numeric_limits<float>::infinity();
  Vec3 out = Vec3::Constant(-1);
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    if (s.normals[i].dot(n) < 0.99f) continue;
    const float d = (s.positions[i] - p).squaredNorm();
    if (d < best) best = d, out = s.light[i];
  }
  EXPECT_LT(best, 0.2f * 0.2f) << "no vertex near " << p.transpose();
  return out;
}

const Vec3 kUp = Vec3::UnitZ();

}  // namespace

TEST(LightBake, LampLightsWhatIsNearAndFacesItAndTheTableShadowsTheFloor) {
  assets::Scene s = twoRooms();
  render::LightRig rig;
  rig.ambient = Vec3::Zero();  // the lamp alone
  rig.lamps.push_back({Vec3(3, 2, 2.5f), Vec3::Ones(), 2.5f, 0.05f});
  render::bakeLight(s, rig);
  ASSERT_EQ(s.light.size(), s.positions.size());
  const float under = lightAt(s, Vec3(3, 2, 0), kUp).x(), corner = lightAt(s, Vec3(5.5f, 3.5f, 0), kUp).x();
  EXPECT_GT(under, 1.5f * corner) << under << " vs " << corner;
  // Under the table (its top hides the lamp) against the open floor as far from the lamp.
  const float shadowed = lightAt(s, Vec3(1.5f, 1.5f, 0), kUp).x(), open = lightAt(s, Vec3(4.5f, 2.5f, 0), kUp).x();
  EXPECT_LT(shadowed, 0.2f * open) << shadowed << " vs " << open;
  // The closed room beyond the wall gets nothing.
  EXPECT_EQ(lightAt(s, Vec3(7, 2, 0), kUp).x(), 0.0f);
}

TEST(LightBake, AmbientOcclusionDarkensCornersAndTheFloorUnderFurniture) {
  assets::Scene s = twoRooms();
  render::LightRig rig;
  rig.ambient = Vec3::Constant(0.5f);
  render::BakeOptions o;
  o.ao_rays = 64;
  render::bakeLight(s, rig, o);
  const float centre = lightAt(s, Vec3(4, 2, 0), kUp).x();
  const float corner = lightAt(s, Vec3(5.95f, 3.95f, 0), kUp).x();
  const float under = lightAt(s, Vec3(1.5f, 1.5f, 0), kUp).x();
  EXPECT_GT(centre, corner + 0.05f) << centre << " vs " << corner;
  EXPECT_GT(centre, under + 0.2f) << centre << " vs " << under;
  EXPECT_NEAR(centre, 1.0f - std::exp(-2.0f * 0.5f), 0.02f);  // open floor: no occlusion within 1 m
}

TEST(LightBake, AWindowLightsTheFloorInFrontOfItNotBehindItsWall) {
  assets::Scene s = twoRooms();
  render::LightRig rig;
  rig.ambient = Vec3::Zero();
  // In the south wall (y = 0), 1.2 m wide, 0.9 to 2.1 m, shining north into the room.
  rig.windows.push_back({Vec3(3.4f, 0.002f, 0.9f), Vec3(1.2f, 0, 0), Vec3(0, 0, 1.2f), Vec3::UnitY(), Vec3::Ones()});
  render::bakeLight(s, rig);
  const float near = lightAt(s, Vec3(4, 1, 0), kUp).x(), far = lightAt(s, Vec3(4, 3.75f, 0), kUp).x();
  EXPECT_GT(near, 1.5f * far) << near << " vs " << far;
  EXPECT_GT(far, 0.0f);
  EXPECT_EQ(lightAt(s, Vec3(7, 1, 0), kUp).x(), 0.0f);  // the closet beside it
  // The south wall itself faces away from its own window's light.
  EXPECT_EQ(lightAt(s, Vec3(1, 0, 1.5f), Vec3::UnitY()).x(), 0.0f);
}

TEST(LightBake, TheSameWhateverTheThreadsAndGlowingMaterialsShowTheirLight) {
  assets::Scene a = twoRooms(), b = a;
  render::LightRig rig;
  rig.lamps.push_back({Vec3(3, 2, 2.5f), Vec3(1, 0.9f, 0.8f), 2.5f});
  rig.emissive.push_back({0, Vec3(0.25f, 0.5f, 0.75f)});
  render::BakeOptions o;
  o.threads = 1;
  render::bakeLight(a, rig, o);
  o.threads = 2;
  render::bakeLight(b, rig, o);
  EXPECT_EQ(a.light, b.light);
  for (const Vec3& l : a.light) ASSERT_EQ(l, Vec3(0.25f, 0.5f, 0.75f));  // material 0 is everything here
}

TEST(MeshSubdivide, KeepsTheSurfaceSplitsLongEdgesAndLeavesNoCracks) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("grey", Vec3::Constant(0.5f));
  b.quad(Vec3(0, 0, 0), Vec3(5, 0, 0), Vec3(5, 3, 0), Vec3(0, 3, 0), m, b.addObject("floor", "floor"));
  b.box(Vec3(1, 1, 0), Vec3(1.2f, 1.2f, 0.2f), m, b.addObject("block", "block"));
  assets::Scene s = b.build();
  const std::size_t before = s.triangles.size();
  std::vector<bool> which(before, false);
  which[0] = which[1] = true;  // the floor quad only
  assets::subdivideTriangles(s, 0.5f, which);
  double area = 0;
  std::size_t floor_tris = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    const Vec3 &p0 = s.positions[std::size_t(v[0])], &p1 = s.positions[std::size_t(v[1])],
               &p2 = s.positions[std::size_t(v[2])];
    if (s.triangle_object[t] != 1) continue;
    ++floor_tris;
    area += 0.5 * double((p1 - p0).cross(p2 - p0).norm());
    for (const Vec3* e : {&p0, &p1, &p2}) EXPECT_NEAR(e->z(), 0.0f, 1e-6f);
    EXPECT_LE((p1 - p0).norm(), 0.5f + 1e-4f);
    EXPECT_GT(s.faceNormal(t).z(), 0.99f);  // still facing up
  }
  EXPECT_NEAR(area, 15.0, 1e-3);
  EXPECT_EQ(floor_tris, 2u * 12u * 12u);  // diagonal 5.83 m: n = 12 per half
  EXPECT_EQ(s.triangles.size(), floor_tris + (before - 2));
  // No cracks: every vertex on the diagonal, from either half, is shared bit for bit (the
  // set of distinct positions on it is n + 1).
  std::set<std::tuple<float, float>> on_diagonal;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (s.triangle_object[t] != 1) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = s.positions[std::size_t(s.triangles[t][k])];
      if (std::abs(p.y() - 0.6f * p.x()) < 1e-4f) on_diagonal.insert({p.x(), p.y()});
    }
  }
  EXPECT_EQ(on_diagonal.size(), 13u);
}

TEST(LightBake, SurvivesAGlbRoundTrip) {
  assets::Scene s = twoRooms();
  render::LightRig rig;
  rig.lamps.push_back({Vec3(3, 2, 2.5f), Vec3(1, 0.9f, 0.8f), 2.5f});
  render::bakeLight(s, rig);
  const auto dir = std::filesystem::temp_directory_path() / ("emnav_test_light_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  assets::saveScene(s, dir / "lit.glb");
  const assets::Scene back = assets::loadScene(dir / "lit.glb");
  ASSERT_EQ(back.light.size(), back.positions.size());
  // Each vertex read back has the light of the same place and normal in the original.
  for (std::size_t i = 0; i < back.positions.size(); i += 97) {
    const Vec3 l = lightAt(s, back.positions[i], back.normals[i]);
    EXPECT_LT((l - back.light[i]).norm(), 1e-5f) << i;
  }
  // PLY carries material colours in its vertices, not the light: it reads back unlit.
  assets::saveScene(s, dir / "lit.ply");
  EXPECT_TRUE(assets::loadScene(dir / "lit.ply").light.empty());
  // A scene without baked light reads back without it (vertex colours of other files stay colours).
  assets::Scene plain = twoRooms();
  assets::saveScene(plain, dir / "plain.glb");
  EXPECT_TRUE(assets::loadScene(dir / "plain.glb").light.empty());
  std::filesystem::remove_all(dir);
}
