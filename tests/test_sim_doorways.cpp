// Doorways as buildings have them, each on a scene built for it: two rooms either side of a
// 0.2 m wall with one door of nominal width W (frame included). The imported homes' body
// (house.json graph_settings, sim/nav/house_graph_settings.h: radius 0.23 m, a 0.46 m wide
// capsule, the mean adult shoulder breadth) passes a 0.60 m door with its 4 cm frame and its
// 4 cm leaf open against the jamb (0.48 m clear), over a threshold, a rug or beside skirting,
// and a door whose parts are named doors (passable); it does not pass a 0.45 m gap. The graph
// builder finds such a doorway however the jittered grid falls (passage spots, graph_stages.h).
#include "assets/scene_builder.h"
#include "sim/nav/graph_builder.h"
#include "sim/nav/house_graph_settings.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

using namespace emnav;
using assets::Vec3;

namespace {

struct DoorwayScene {
  float width = 0.60f;          // nominal, frame included
  bool frame = true;            // 4 cm jambs and a head inside the opening
  bool leaf = true;             // 4 cm leaf, open 90 degrees into room B against the jamb
  bool closed = false;          // ... or shut in the opening
  const char* parts = "frame";  // the frame's and leaf's category ("door": passable)
  bool threshold = false;       // a 2 cm sill across the opening
  bool rug = false;             // a 1 cm rug across the doorway
  bool skirting = false;        // 1.5 cm x 8 cm skirting on the wall faces and in the reveals

  assets::Scene build() const {
    assets::SceneBuilder b;
    const int m = b.addMaterial("grey", Vec3(0.7f, 0.7f, 0.7f));
    const int walls = b.addObject("walls", "wall");
    auto box = [&](float x0, float y0, float z0, float x1, float y1, float z1, int obj) {
      b.box(Vec3(x0, y0, z0), Vec3(x1, y1, z1), m, obj);
    };
    box(0, 0, -0.2f, 6, 3, 0, b.addObject("floor", "floor"));
    box(0, 0, 2.5f, 6, 3, 2.7f, b.addObject("ceiling", "ceiling"));
    box(-0.1f, -0.1f, 0, 6.1f, 0, 2.5f, walls);
    box(-0.1f, 3, 0, 6.1f, 3.1f, 2.5f, walls);
    box(-0.1f, 0, 0, 0, 3, 2.5f, walls);
    box(6, 0, 0, 6.1f, 3, 2.5f, walls);
    // The partition x in [2.9, 3.1] with the opening y in [y0, y1] under a lintel at 2.1 m.
    const float y0 = 1.5f - width / 2, y1 = 1.5f + width / 2;
    box(2.9f, 0, 0, 3.1f, y0, 2.5f, walls);
    box(2.9f, y1, 0, 3.1f, 3, 2.5f, walls);
    box(2.9f, y0, 2.1f, 3.1f, y1, 2.5f, walls);
    const int part = b.addObject("door_parts", parts);
    if (frame) {
      box(2.89f, y0, 0, 3.11f, y0 + 0.04f, 2.1f, part);
      box(2.89f, y1 - 0.04f, 0, 3.11f, y1, 2.1f, part);
      box(2.89f, y0, 2.06f, 3.11f, y1, 2.1f, part);
    }
    if (leaf && closed) box(2.98f, y0 + 0.04f, 0.01f, 3.02f, y1 - 0.04f, 2.05f, part);
    if (leaf && !closed) box(3.11f, y0 + 0.04f, 0.01f, 3.11f + (width - 0.08f), y0 + 0.08f, 2.05f, part);
    if (threshold) box(2.9f, y0, 0, 3.1f, y1, 0.02f, b.addObject("sill", "wall"));
    if (rug) box(2.2f, 0.9f, 0, 3.8f, 2.1f, 0.01f, b.addObject("rug", "rug"));
    if (skirting) {
      const int sk = b.addObject("skirting", "wall");
      for (float x : {2.885f, 3.1f}) {
        box(x, 0, 0, x + 0.015f, y0, 0.08f, sk);
        box(x, y1, 0, x + 0.015f, 3, 0.08f, sk);
      }
      const float j = frame ? 0.04f : 0.0f;  // in the reveals, up to the frame
      box(2.9f, y0 + j, 0, 3.1f, y0 + j + 0.015f, 0.08f, sk);
      box(2.9f, y1 - j - 0.015f, 0, 3.1f, y1 - j, 0.08f, sk);
    }
    for (auto [name, x0, x1] : {std::tuple{"A", 0.0f, 2.9f}, std::tuple{"B", 3.1f, 6.0f}}) {
      assets::Region r;
      r.name = name;
      r.label = "bedroom";
      r.polygon = {{x0, 0}, {x1, 0}, {x1, 3}, {x0, 3}};
      b.addRegion(r);
    }
    return b.build();
  }
};

// The imported homes' settings (what `emnav import` writes into house.json).
sim::GraphBuilderConfig importedSettings() {
  sim::GraphBuilderConfig cfg;
  sim::fromJson(sim::importedHouseGraphSettings(), "imported", cfg);
  cfg.scan = "door";
  return cfg;
}

// Whether one component holds nodes in both rooms, over several seeds (the grid's jitter).
int connectedSeeds(const DoorwayScene& d, sim::GraphBuilderConfig cfg, int seeds = 8) {
  const assets::Scene scene = d.build();
  int joined = 0;
  for (int s = 1; s <= seeds; ++s) {
    cfg.seed = unsigned(s);
    sim::GraphBuildReport rep;
    const sim::NavGraph g = sim::buildNavGraph(scene, cfg, &rep);
    bool a = false, b = false;
    for (int i = 0; i < g.size(); ++i) {
      a |= g.node(i).position.x() < 2.9f;
      b |= g.node(i).position.x() > 3.1f;
    }
    EXPECT_TRUE(a && b) << "seed " << s << ": nodes in both rooms";
    joined += rep.components == 1;
  }
  return joined;
}

}  // namespace

TEST(Doorways, TheImportedBodyIsAShoulderWideCapsule) {
  const sim::GraphBuilderConfig cfg = importedSettings();
  EXPECT_FLOAT_EQ(cfg.body.radius, 0.23f);
  EXPECT_TRUE(cfg.passage_spots);
  EXPECT_FLOAT_EQ(sim::GraphBuilderConfig{}.body.radius, 0.25f) << "generated houses keep theirs";
  EXPECT_FALSE(sim::GraphBuilderConfig{}.passage_spots);
}

TEST(Doorways, ASixtyCentimetreDoorWithFrameAndOpenLeafPasses) {
  EXPECT_EQ(connectedSeeds(DoorwayScene{}, importedSettings()), 8);
  // The same door shut for the generated houses' 0.50 m body: the rule is the body's width.
  EXPECT_EQ(connectedSeeds(DoorwayScene{}, sim::GraphBuilderConfig{}, 1), 0);
}

TEST(Doorways, AFortyFiveCentimetreGapDoesNot) {
  DoorwayScene gap;
  gap.width = 0.45f, gap.frame = false, gap.leaf = false;
  EXPECT_EQ(connectedSeeds(gap, importedSettings()), 0);
  gap.width = 0.50f;  // 4 cm of slack: found on every seed
  EXPECT_EQ(connectedSeeds(gap, importedSettings()), 8);
}

TEST(Doorways, ThresholdsRugsAndSkirtingDoNotBlockIt) {
  DoorwayScene sill;
  sill.threshold = true;
  EXPECT_EQ(connectedSeeds(sill, importedSettings()), 8);
  DoorwayScene rug;
  rug.rug = true;
  EXPECT_EQ(connectedSeeds(rug, importedSettings()), 8);
  DoorwayScene skirting;
  skirting.skirting = true, skirting.leaf = false;
  EXPECT_EQ(connectedSeeds(skirting, importedSettings()), 8);
  DoorwayScene all = skirting;
  all.threshold = all.rug = true;
  EXPECT_EQ(connectedSeeds(all, importedSettings()), 8);
}

TEST(Doorways, NamedDoorPartsArePassableEvenAClosedLeaf) {
  DoorwayScene named;
  named.parts = "door", named.closed = true;
  sim::GraphBuilderConfig wide = importedSettings();
  wide.body.radius = 0.25f;
  EXPECT_EQ(connectedSeeds(named, wide), 8) << "the wall's 0.60 m opening, body 0.50 m";
}
