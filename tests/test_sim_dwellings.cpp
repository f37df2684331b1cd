// Dwellings (sim/nav/dwellings.h) on scenes built for the rule: two flats, each a kitchen and
// a bedroom behind a private hall, whose entrance doors open onto one stairwell; the stairwell
// is common space and each flat a dwelling. A house with one kitchen is one dwelling however
// many halls it has; two halves no door joins stay two dwellings. unitStats counts each
// dwelling's nodes and the largest share of them in one component.
#include "sim/nav/dwellings.h"

#include "sim/nav/graph_audit.h"

#include "assets/scene_builder.h"
#include "assets/semantics.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace emnav;
using assets::Vec3;

namespace {

struct Plan {
  assets::SceneBuilder b;
  int m = b.addMaterial("grey", Vec3(0.6f, 0.6f, 0.6f));
  void room(const std::string& name, const std::string& label, float x0, float x1) {
    assets::Region r;
    r.name = name, r.label = label;
    r.polygon = {{x0, 0}, {x1, 0}, {x1, 4}, {x0, 4}};
    b.addRegion(r);
  }
  // A door in the wall at x (0.1 m thick), 0.9 m wide.
  void door(float x) { b.box(Vec3(x - 0.05f, 1.5f, 0), Vec3(x + 0.05f, 2.4f, 2.0f), m, b.addObject("door", "door")); }
};

// kitchen | hall | bedroom ... as rooms in a row along x, 3 m each, doors between the given pairs.
assets::Scene row(const std::vector<std::pair<std::string, std::string>>& rooms, const std::vector<int>& doors_after) {
  Plan p;
  p.b.box(Vec3(0, 0, -0.2f), Vec3(3.0f * float(rooms.size()), 4, 0), p.m, p.b.addObject("floor", "floor"));
  for (std::size_t i = 0; i < rooms.size(); ++i)
    p.room(rooms[i].first, rooms[i].second, 3.0f * float(i) + 0.05f, 3.0f * float(i + 1) - 0.05f);
  for (int i : doors_after) p.door(3.0f * float(i + 1));
  return p.b.build();
}

std::vector<std::string> names(const assets::Scene& s, const std::vector<int>& rooms) {
  std::vector<std::string> out;
  for (int r : rooms) out.push_back(s.regions[std::size_t(r)].name);
  return out;
}

}  // namespace

TEST(Dwellings, FlatsOffACommonStairwell) {
  // bed A | kitchen A | hall A | stairwell | hall B | kitchen B | bed B, every wall a door.
  const assets::Scene s = row({{"bedA", "bedroom"},
                               {"kitA", "kitchen"},
                               {"hallA", "hallway"},
                               {"stairwell", "hallway"},
                               {"hallB", "hallway"},
                               {"kitB", "kitchen"},
                               {"bedB", "bedroom"}},
                              {0, 1, 2, 3, 4, 5});
  const auto doors = sim::roomDoors(s);
  EXPECT_EQ(doors[3], (std::vector<int>{2, 4})) << "the stairwell's doors";
  const auto d = sim::findDwellings(s);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(names(s, d[0]), (std::vector<std::string>{"bedA", "kitA", "hallA"}));
  EXPECT_EQ(names(s, d[1]), (std::vector<std::string>{"hallB", "kitB", "bedB"}));
}

TEST(Dwellings, OneKitchenIsOneHomeAndHalvesNoDoorJoinsStayApart) {
  const assets::Scene house =
      row({{"bed", "bedroom"}, {"hall", "hallway"}, {"kitchen", "kitchen"}, {"hall2", "hallway"}, {"bath", "bathroom"}},
          {0, 1, 2, 3});
  EXPECT_EQ(sim::findDwellings(house).size(), 1u);
  EXPECT_EQ(sim::findDwellings(house)[0].size(), 5u);
  // Semi-detached: kitchen A | living A || living B | kitchen B, no door through the party wall.
  const assets::Scene semi =
      row({{"kitA", "kitchen"}, {"livA", "living room"}, {"livB", "living room"}, {"kitB", "kitchen"}}, {0, 2});
  const auto d = sim::findDwellings(semi);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(names(semi, d[0]), (std::vector<std::string>{"kitA", "livA"}));
  EXPECT_EQ(names(semi, d[1]), (std::vector<std::string>{"livB", "kitB"}));

  // Per dwelling: A's two nodes joined, B's split: shares 1 and 0.5.
  std::vector<sim::NavNode> nodes;
  for (int room : {0, 1, 2, 3}) {
    sim::NavNode n;
    n.id = "n" + std::to_string(room);
    n.position = Vec3(3.0f * float(room) + 1.5f, 2, 1.5f);
    n.room = room;
    nodes.push_back(n);
  }
  const sim::NavGraph g("semi", nodes, {{0, 1}});
  const auto u = sim::unitStats(semi, g, d);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0]["nodes"], 2);
  EXPECT_DOUBLE_EQ(u[0]["largest_share"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(u[1]["largest_share"].get<double>(), 0.5);
  EXPECT_EQ(u[1]["rooms"], nlohmann::json({"livB", "kitB"}));

  // The audit says why B's rooms are apart from A's: no door of the file leads there (reached
  // from outside only), for both of B's islands.
  const auto a = sim::auditGraph(semi, g);
  ASSERT_EQ(a.components.size(), 3u);
  for (std::size_t c = 1; c < 3; ++c) {
    const bool b_only = a.components[c].rooms == std::vector<int>{2} || a.components[c].rooms == std::vector<int>{3};
    EXPECT_TRUE(b_only);
  }
  int outside = 0;
  for (std::size_t c = 1; c < 3; ++c)
    outside += a.components[c].reason.find("reached from outside only") != std::string::npos;
  EXPECT_EQ(outside, 2);
}

// Maisonettes of a terrace entered each from outside, their kitchens unnamed (a kitchenette in
// the living room): the groups of rooms doors join are the dwellings, each a room to live or
// sleep in and one to wash in; a garage entered from the drive is in none. With one such group
// the building is one dwelling of every room, its garage too.
TEST(Dwellings, WithoutKitchensTheGroupsDoorsJoinAreTheHomes) {
  const assets::Scene terrace = row(
      {{"livA", "living room"}, {"bathA", "bathroom"}, {"bedB", "bedroom"}, {"wcB", "toilet"}, {"garage", "garage"}},
      {0, 2});
  const auto d = sim::findDwellings(terrace);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(names(terrace, d[0]), (std::vector<std::string>{"livA", "bathA"}));
  EXPECT_EQ(names(terrace, d[1]), (std::vector<std::string>{"bedB", "wcB"}));
  const assets::Scene house = row({{"liv", "living room"}, {"bath", "bathroom"}, {"garage", "garage"}}, {0});
  ASSERT_EQ(sim::findDwellings(house).size(), 1u);
  EXPECT_EQ(sim::findDwellings(house)[0].size(), 3u);
}

// A stair joins the rooms it arrives in, at its foot and its top: one against a party wall
// does not join the next house's room, which its box grown by 0.4 m would reach.
TEST(Dwellings, AStairJoinsTheRoomsItArrivesInNotTheNeighboursThroughTheWall) {
  Plan p;
  p.b.box(Vec3(0, 0, -0.2f), Vec3(6, 4, 0), p.m, p.b.addObject("floor", "floor"));
  p.room("A", "hallway", 0.05f, 2.95f);
  p.room("B", "living room", 3.05f, 5.95f);
  assets::Region up;
  up.name = "A upstairs", up.label = "landing", up.floor_z = 2.7f;
  up.polygon = {{0.05f, 0}, {2.95f, 0}, {2.95f, 4}, {0.05f, 4}};
  p.b.addRegion(up);
  // 15 risers of 0.18 m along +y, the flight 0.9 m wide against the party wall at x = 3.
  const int stair = p.b.addObject("stair", "stairs");
  for (int k = 1; k < 15; ++k)
    p.b.box(Vec3(2.05f, 0.2f + 0.25f * float(k - 1), 0), Vec3(2.95f, 0.2f + 0.25f * float(k), 0.18f * float(k)), p.m,
            stair);
  const assets::Scene s = p.b.build();
  const auto doors = sim::roomDoors(s);
  EXPECT_EQ(doors[0], (std::vector<int>{2})) << "the hall and its landing";
  EXPECT_TRUE(doors[1].empty()) << "not the next house's living room";
}

// Where the file groups its rooms (IfcZone) into homes, the groups are the dwellings, doors or
// no doors between them; a zone that is no home (a plant room) and rooms in no zone are in none.
TEST(Dwellings, TheFilesZonesAreTheDwellings) {
  assets::Scene s = row({{"livA", "living room"},
                         {"bathA", "bathroom"},
                         {"hall", "hallway"},
                         {"bedB", "bedroom"},
                         {"wcB", "toilet"},
                         {"plant", "storage"}},
                        {0, 1, 2, 3, 4});
  for (auto [r, zone] : {std::pair{0, "A"}, {1, "A"}, {3, "B"}, {4, "B"}, {5, "services"}})
    s.regions[std::size_t(r)].zone = zone;
  const auto d = sim::findDwellings(s);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(names(s, d[0]), (std::vector<std::string>{"livA", "bathA"}));
  EXPECT_EQ(names(s, d[1]), (std::vector<std::string>{"bedB", "wcB"}));
  // The zones travel with the house's semantics sidecar.
  const auto back = assets::readRegions(assets::semanticsToJson(s)["regions"], "sidecar");
  EXPECT_EQ(back[0].zone, "A");
  EXPECT_EQ(back[2].zone, "");
  // One home zone: the rules without zones (here: one group of rooms, one dwelling of all).
  s.regions[3].zone = s.regions[4].zone = "";
  EXPECT_EQ(sim::findDwellings(s).size(), 1u);
}
