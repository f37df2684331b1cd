// Makes the example scene shipped with emnav: two furnished rooms joined by a door, with a
// semantics sidecar (objects, categories, two regions). The committed files are its output:
//   build/scenes/example/emnav_make_example scenes/example/two_rooms.glb
// writes two_rooms.glb and two_rooms.glb.semantics.json.
//
// Layout (metres, z up): bedroom [0,4] x [0,4], living room [4.1,9] x [0,4], both 2.6 m
// high; the partition wall at x = 4..4.1 has a door at y = 1.5..2.4. The quickstart's camera
// (2, 2, 1.5) stands in the middle of the bedroom.
#include "assets/core/error.h"
#include "assets/exporter.h"
#include "assets/scene_builder.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace {

using emnav::assets::Region;
using emnav::assets::SceneBuilder;
using emnav::assets::Texture;
using emnav::assets::Vec2;
using emnav::assets::Vec3;

constexpr float kHeight = 2.6f;
constexpr float kWall = 0.1f;

// Oak planks: 4 boards across, darker seams, a little grain. 128x128 RGB, tiles every metre.
Texture woodPlanks() {
  Texture t;
  t.source = "procedural:wood_planks";
  t.width = t.height = 128;
  t.channels = 3;
  t.texels.resize(std::size_t(t.width) * t.height * 3);
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const int board = x / 32;
      const bool seam = x % 32 == 0 || (y + board * 45) % 128 == 0;
      const float grain = 0.5f + 0.5f * std::sin(0.9f * float(y) + 3.0f * std::sin(0.15f * float(x + 17 * board)));
      const float tone = seam ? 0.45f : 0.85f + 0.1f * grain + 0.04f * float(board % 2);
      const float rgb[3] = {200 * tone, 150 * tone, 100 * tone};
      for (int c = 0; c < 3; ++c)
        t.texels[std::size_t((y * t.width + x) * 3 + c)] = static_cast<unsigned char>(std::min(255.0f, rgb[c]));
    }
  return t;
}

class House {
 public:
  House() {
    floor_ = b_.addMaterial("oak_floor", Vec3(1, 1, 1), b_.addTexture(woodPlanks()));
    wall_ = b_.addMaterial("white_paint", Vec3(0.85f, 0.84f, 0.8f));
    ceiling_ = b_.addMaterial("ceiling_paint", Vec3(0.95f, 0.95f, 0.95f));
  }
  int material(const std::string& name, float r, float g, float bl) { return b_.addMaterial(name, Vec3(r, g, bl)); }
  // A new object "<category>_<n>".
  int object(const std::string& category) {
    const int n = counts_[category]++;
    return b_.addObject(category + "_" + std::to_string(n), category);
  }
  void box(float x0, float y0, float z0, float x1, float y1, float z1, int mat, int obj) {
    b_.box(Vec3(x0, y0, z0), Vec3(x1, y1, z1), mat, obj);
  }
  SceneBuilder& builder() { return b_; }
  int floorMat() const { return floor_; }
  int wallMat() const { return wall_; }
  int ceilingMat() const { return ceiling_; }

  void room(const std::string& label, float x0, float y0, float x1, float y1) {
    b_.quad(Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0), floor_, object("floor"), 1.0f);
    b_.quad(Vec3(x0, y0, kHeight), Vec3(x0, y1, kHeight), Vec3(x1, y1, kHeight), Vec3(x1, y0, kHeight), ceiling_,
            object("ceiling"));
    Region r;
    r.label = label;
    r.name = label + "_0";
    for (auto& c : r.name)
      if (c == ' ') c = '_';
    r.level = 0;
    r.floor_z = 0.0f;
    r.height = kHeight;
    r.polygon = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
    b_.addRegion(r);
  }

  // A table: top plus four legs.
  void table(const std::string& category, float x0, float y0, float x1, float y1, float h, int mat) {
    const int o = object(category);
    box(x0, y0, h - 0.04f, x1, y1, h, mat, o);
    const float l = 0.05f;
    for (float x : {x0 + 0.03f, x1 - 0.03f - l})
      for (float y : {y0 + 0.03f, y1 - 0.03f - l}) box(x, y, 0, x + l, y + l, h - 0.04f, mat, o);
  }
  // A chair facing +y (dir = 1) or -y (dir = -1): seat, back, legs.
  void chair(float cx, float cy, int dir, int mat) {
    const int o = object("chair");
    const float s = 0.22f;
    box(cx - s, cy - s, 0.42f, cx + s, cy + s, 0.47f, mat, o);
    const float by = dir > 0 ? cy - s : cy + s - 0.05f;
    box(cx - s, by, 0.47f, cx + s, by + 0.05f, 0.95f, mat, o);
    for (float x : {cx - s, cx + s - 0.04f})
      for (float y : {cy - s, cy + s - 0.04f}) box(x, y, 0, x + 0.04f, y + 0.04f, 0.42f, mat, o);
  }

  emnav::assets::Scene build() { return b_.build(); }

 private:
  SceneBuilder b_;
  std::map<std::string, int> counts_;
  int floor_, wall_, ceiling_;
};

emnav::assets::Scene makeTwoRooms() {
  House h;
  const float W = 9.0f, D = 4.0f;
  h.room("bedroom", 0, 0, 4.0f, D);
  h.room("living room", 4.0f + kWall, 0, W, D);

  // Outer walls (outside the rooms' polygons) and the partition with its door opening.
  const int wm = h.wallMat();
  h.box(-kWall, -kWall, 0, W + kWall, 0, kHeight, wm, h.object("wall"));
  h.box(-kWall, D, 0, W + kWall, D + kWall, kHeight, wm, h.object("wall"));
  h.box(-kWall, 0, 0, 0, D, kHeight, wm, h.object("wall"));
  h.box(W, 0, 0, W + kWall, D, kHeight, wm, h.object("wall"));
  const int partition = h.object("wall");
  h.box(4.0f, 0, 0, 4.0f + kWall, 1.5f, kHeight, wm, partition);
  h.box(4.0f, 2.4f, 0, 4.0f + kWall, D, kHeight, wm, partition);
  h.box(4.0f, 1.5f, 2.1f, 4.0f + kWall, 2.4f, kHeight, wm, partition);
  // The door stands open into the living room, hinged at y = 2.4.
  h.box(4.0f + kWall, 2.4f, 0, 4.0f + kWall + 0.85f, 2.44f, 2.05f, h.material("door_wood", 0.55f, 0.35f, 0.2f),
        h.object("door"));
  // Windows: panes set into the outer walls (light blue).
  const int glass = h.material("glass", 0.6f, 0.8f, 0.95f);
  h.box(1.2f, -0.02f, 0.9f, 2.8f, 0.0f, 2.1f, glass, h.object("window"));
  h.box(6.0f, -0.02f, 0.9f, 8.0f, 0.0f, 2.1f, glass, h.object("window"));

  // Bedroom: bed against the west wall, nightstand with lamp, wardrobe, rug.
  const int frame = h.material("bed_frame", 0.45f, 0.3f, 0.2f);
  const int linen = h.material("bed_linen", 0.3f, 0.45f, 0.75f);
  const int pillow_m = h.material("pillow", 0.95f, 0.95f, 0.9f);
  const int bed = h.object("bed");
  h.box(0.0f, 2.0f, 0.0f, 2.0f, 3.6f, 0.3f, frame, bed);
  h.box(0.05f, 2.05f, 0.3f, 1.95f, 3.55f, 0.5f, linen, bed);
  h.box(0.0f, 2.0f, 0.0f, 0.08f, 3.6f, 1.0f, frame, bed);  // headboard
  h.box(0.1f, 2.2f, 0.5f, 0.5f, 3.4f, 0.62f, pillow_m, h.object("pillow"));
  const int nightstand = h.material("nightstand", 0.5f, 0.35f, 0.25f);
  h.box(0.0f, 3.62f, 0.0f, 0.45f, 4.0f, 0.55f, nightstand, h.object("nightstand"));
  const int lamp = h.object("lamp");
  auto& b = h.builder();
  const int lamp_base = h.material("lamp_base", 0.2f, 0.2f, 0.2f);
  const int shade = h.material("lamp_shade", 0.95f, 0.85f, 0.5f);
  b.cylinder(Vec3(0.22f, 3.81f, 0.55f), 0.05f, 0.25f, lamp_base, lamp, 12);
  b.cylinder(Vec3(0.22f, 3.81f, 0.8f), 0.16f, 0.2f, shade, lamp, 16, 0.1f);
  const int wardrobe_m = h.material("wardrobe", 0.7f, 0.6f, 0.45f);
  h.box(3.35f, 2.8f, 0.0f, 4.0f, 4.0f, 2.1f, wardrobe_m, h.object("wardrobe"));
  h.box(2.2f, 2.0f, 0.0f, 3.2f, 3.4f, 0.01f, h.material("rug", 0.7f, 0.2f, 0.25f), h.object("rug"));

  // Living room: sofa facing a TV, coffee table, dining table with four chairs, plant,
  // bookshelf.
  const int fabric = h.material("sofa_fabric", 0.35f, 0.5f, 0.35f);
  const int sofa = h.object("sofa");
  h.box(4.6f, 3.1f, 0.0f, 6.8f, 3.95f, 0.45f, fabric, sofa);   // seat
  h.box(4.6f, 3.7f, 0.45f, 6.8f, 3.95f, 0.9f, fabric, sofa);   // back
  h.box(4.6f, 3.1f, 0.45f, 4.8f, 3.95f, 0.65f, fabric, sofa);  // arms
  h.box(6.6f, 3.1f, 0.45f, 6.8f, 3.95f, 0.65f, fabric, sofa);
  h.table("coffee_table", 5.2f, 2.2f, 6.2f, 2.75f, 0.42f, h.material("coffee_table", 0.3f, 0.2f, 0.15f));
  const int stand = h.material("tv_stand", 0.25f, 0.25f, 0.28f);
  h.box(5.0f, 0.1f, 0.0f, 6.4f, 0.5f, 0.5f, stand, h.object("tv_stand"));
  h.box(5.1f, 0.25f, 0.5f, 6.3f, 0.3f, 1.2f, h.material("tv_screen", 0.05f, 0.05f, 0.07f), h.object("tv"));
  const int oak = h.material("dining_oak", 0.65f, 0.45f, 0.25f);
  h.table("table", 7.3f, 1.0f, 8.5f, 2.0f, 0.75f, oak);
  const int chair_m = h.material("chair_paint", 0.8f, 0.3f, 0.1f);
  h.chair(7.6f, 0.7f, 1, chair_m);
  h.chair(8.2f, 0.7f, 1, chair_m);
  h.chair(7.6f, 2.3f, -1, chair_m);
  h.chair(8.2f, 2.3f, -1, chair_m);
  const int plant = h.object("plant");
  b.cylinder(Vec3(8.6f, 3.6f, 0.0f), 0.18f, 0.35f, h.material("terracotta", 0.75f, 0.4f, 0.25f), plant, 14, 0.22f);
  b.cylinder(Vec3(8.6f, 3.6f, 0.35f), 0.3f, 0.9f, h.material("leaves", 0.2f, 0.55f, 0.2f), plant, 14, 0.0f);
  const int shelf = h.object("bookshelf");
  const int shelf_m = h.material("bookshelf", 0.55f, 0.4f, 0.3f);
  h.box(8.65f, 0.2f, 0.0f, 9.0f, 0.25f, 1.8f, shelf_m, shelf);
  h.box(8.65f, 1.15f, 0.0f, 9.0f, 1.2f, 1.8f, shelf_m, shelf);
  for (float z : {0.0f, 0.6f, 1.2f, 1.76f}) h.box(8.65f, 0.25f, z, 9.0f, 1.15f, z + 0.04f, shelf_m, shelf);
  const int books = h.material("books", 0.2f, 0.3f, 0.6f);
  h.box(8.7f, 0.3f, 0.64f, 8.95f, 1.0f, 0.9f, books, h.object("books"));
  return h.build();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "scenes/example/two_rooms.glb";
  try {
    const auto scene = makeTwoRooms();
    emnav::assets::saveScene(scene, out);
    std::printf("%s: %zu triangles, %zu objects, %zu regions\n", out.c_str(), scene.triangleCount(),
                scene.objects.size(), scene.regions.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "emnav_make_example: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
