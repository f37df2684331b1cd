// Small scenes and files for the assets tests: a furnished two-room scene built in code, a
// scratch directory, and running the emnav binary (cli_runner.h).
#pragma once

#include "assets/scene_builder.h"
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace emnav::testkit {

// Two rooms [0,4]x[0,3] and [4,8]x[0,3], 2.5 m high, a bed, a table and two chairs, a
// checker-textured floor; every object named "<category>_<n>".
inline assets::Scene twoRoomScene() {
  using assets::Vec3;
  assets::SceneBuilder b;
  assets::Texture t;
  t.source = "checker";
  t.width = t.height = 16;
  t.channels = 3;
  t.texels.resize(16 * 16 * 3);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 3; ++c) t.texels[std::size_t((y * 16 + x) * 3 + c)] = ((x / 4 + y / 4) % 2) ? 220 : 40;
  const int tex = b.addTexture(t);
  const int floor_m = b.addMaterial("floor", Vec3(1.0f, 0.9f, 0.8f), tex);
  const int wall_m = b.addMaterial("wall", Vec3(0.8f, 0.8f, 0.75f));
  const int wood = b.addMaterial("wood", Vec3(0.6f, 0.4f, 0.2f));
  const int red = b.addMaterial("fabric", Vec3(0.8f, 0.1f, 0.1f));
  const int walls = b.addObject("wall_0", "wall");
  b.box(Vec3(0, 0, 0), Vec3(8, 3, 2.5f), wall_m, walls, /*inward=*/true);
  b.box(Vec3(3.95f, 0, 0), Vec3(4.05f, 2.0f, 2.5f), wall_m, b.addObject("wall_1", "wall"));
  const int fl = b.addObject("floor_0", "floor");
  b.quad(Vec3(0, 0, 0.001f), Vec3(8, 0, 0.001f), Vec3(8, 3, 0.001f), Vec3(0, 3, 0.001f), floor_m, fl, 0.5f);
  b.box(Vec3(0.2f, 0.2f, 0), Vec3(1.8f, 2.2f, 0.5f), red, b.addObject("bed_0", "bed"));
  b.box(Vec3(5.5f, 1.0f, 0), Vec3(6.7f, 1.8f, 0.75f), wood, b.addObject("table_0", "table"));
  b.box(Vec3(5.0f, 1.2f, 0), Vec3(5.4f, 1.6f, 0.9f), wood, b.addObject("chair_0", "chair"));
  b.cylinder(Vec3(7.1f, 1.4f, 0), 0.2f, 0.9f, red, b.addObject("chair_1", "chair"), 12);
  assets::Region r0, r1;
  r0.label = "bedroom";
  r0.name = "bedroom_0";
  r0.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  r1.label = "dining room";
  r1.name = "dining_room_0";
  r1.polygon = {{4, 0}, {8, 0}, {8, 3}, {4, 3}};
  b.addRegion(r0);
  b.addRegion(r1);
  return b.build();
}

// Three rooms joined by 0.9 m doorways, walls 0.1 m thick and 2.5 m high (lintels at 2.05 m),
// a floor, a bed, a table and a sofa (or pieces of the categories given), and no regions: room A [0, 3.95] x [0, 2.95]
// and room B [4.05, 8] x [0, 2.95] side by side (door at y in [1, 1.9]), a long room C [0, 8] x [3.05, 5] along their
// north side (doors at x in [1.5, 2.4] and [5.5, 6.4]). The true rooms, inside the wall faces, are threeRoomTruth().
inline assets::Scene threeRoomFlat(const char* bed = "bed", const char* sofa = "sofa") {
  using assets::Vec3;
  assets::SceneBuilder b;
  const int wall_m = b.addMaterial("wall", Vec3(0.8f, 0.8f, 0.75f));
  const int floor_m = b.addMaterial("floor", Vec3(0.6f, 0.5f, 0.4f));
  const int wall = b.addObject("wall_0", "wall");
  auto box = [&](float x0, float y0, float x1, float y1, float z0, float z1, int object) {
    b.box(Vec3(x0, y0, z0), Vec3(x1, y1, z1), wall_m, object);
  };
  // Outer walls, then the inner ones with their doors (a gap under a lintel).
  box(-0.1f, -0.1f, 8.1f, 0, 0, 2.5f, wall);
  box(-0.1f, 5, 8.1f, 5.1f, 0, 2.5f, wall);
  box(-0.1f, 0, 0, 5, 0, 2.5f, wall);
  box(8, 0, 8.1f, 5, 0, 2.5f, wall);
  box(3.95f, 0, 4.05f, 1, 0, 2.5f, wall);
  box(3.95f, 1, 4.05f, 1.9f, 2.05f, 2.5f, wall);
  box(3.95f, 1.9f, 4.05f, 2.95f, 0, 2.5f, wall);
  const float y0 = 2.95f, y1 = 3.05f;
  box(0, y0, 1.5f, y1, 0, 2.5f, wall);
  box(1.5f, y0, 2.4f, y1, 2.05f, 2.5f, wall);
  box(2.4f, y0, 5.5f, y1, 0, 2.5f, wall);
  box(5.5f, y0, 6.4f, y1, 2.05f, 2.5f, wall);
  box(6.4f, y0, 8, y1, 0, 2.5f, wall);
  b.quad(Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 5, 0), Vec3(0, 5, 0), floor_m, b.addObject("floor_0", "floor"));
  b.box(Vec3(0.1f, 0.1f, 0), Vec3(1.7f, 2.1f, 0.5f), wall_m, b.addObject(std::string(bed) + "_0", bed));
  b.box(Vec3(5.5f, 1.0f, 0), Vec3(6.7f, 1.8f, 0.75f), wall_m, b.addObject("table_0", "table"));
  b.box(Vec3(3.0f, 4.1f, 0), Vec3(5.0f, 4.95f, 0.8f), wall_m, b.addObject(std::string(sofa) + "_0", sofa));
  return b.build();
}

inline std::vector<assets::Region> threeRoomTruth() {
  auto rect = [](const char* name, float x0, float y0, float x1, float y1) {
    assets::Region r;
    r.label = "unknown";
    r.name = name;
    r.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return r;
  };
  return {rect("A", 0, 0, 3.95f, 2.95f), rect("B", 4.05f, 0, 8, 2.95f), rect("C", 0, 3.05f, 8, 5)};
}

// A fresh directory under the build tree, removed first.
// A grey box seen from inside (normals inward) from the origin to `size`: the smallest room
// that renders.
inline assets::ScenePtr greyBoxRoom(const assets::Vec3& size) {
  assets::SceneBuilder b;
  b.box(assets::Vec3(0, 0, 0), size, b.addMaterial("w", assets::Vec3(0.5f, 0.5f, 0.5f)), b.addObject("box", "wall"),
        true);
  return std::make_shared<const assets::Scene>(b.build());
}

// An OBJ whose rooms are named as Sweet Home 3D's export names them (y-up): a 4x3 kitchen
// (room_Kitchen) and an L-shaped bedroom of 4x4 minus 2x2 = 12 m^2 in four triangles
// (Room-Schlafzimmer) at floor height 0, x in [0, 9]; a gallery (floor_Galerie) 3 m up; a wall
// that is no room.
inline const char* const kRoomNodesObj = R"(o room_Kitchen
v 0 0 0
v 4 0 0
v 4 0 -3
v 0 0 -3
f 1 2 3
f 1 3 4
o Room-Schlafzimmer
v 5 0 0
v 9 0 0
v 9 0 -2
v 7 0 -2
v 7 0 -4
v 5 0 -4
f 5 6 7
f 5 7 8
f 5 8 9
f 5 9 10
o floor_Galerie
v 0 3 0
v 3 3 0
v 3 3 -2
f 11 12 13
o wall_1
v 0 0 0
v 4 0 0
v 4 2.5 0
f 14 15 16
)";

inline std::filesystem::path scratchDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("emnav_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

}  // namespace emnav::testkit
