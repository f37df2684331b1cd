// The homes generator (scenes/home_layout.h), 120 seeds with storeys drawn: rooms of a storey
// do not overlap and are wide enough, every room reachable through doors, openings and
// stairs, leaf rooms behind one door, en-suites and walk-in closets behind their bedroom,
// terraces and balconies outside with one door into a living room or a bedroom, stairs within
// building codes' rise and going; across the seeds every footprint family, open plans in a
// third of the houses or more, corridors that turn, en-suites, terraces, houses of 2 and 3
// storeys (30 % or more with more than one), straight, U, L, winder and spiral stairs. Built houses: the graph is
// one component over every room of every storey, terraces included (house.json's indoor rule
// "rooms"), and the open plan's rooms have no wall between them. Same seed, same plan.
#include "assets/core/error.h"
#include "scenes/house_generator.h"
#include "scenes/layouts.h"
#include "scenes/room_grid.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace emnav;
using scenes::RoomType;

namespace {

scenes::FloorPlan plan(std::uint64_t seed) {
  scenes::FloorPlanParams p;
  p.generator = "homes";
  p.floors = 0;  // drawn per house
  scenes::Rng rng(scenes::Rng::mix(seed));
  return scenes::generateFloorPlan(p, rng);
}

// The rooms each room's doors and openings lead to.
std::vector<std::set<int>> neighbours(const scenes::FloorPlan& p) {
  std::vector<std::set<int>> out(p.rooms.size());
  for (const auto& d : p.doors)
    out[std::size_t(d.room_a)].insert(d.room_b), out[std::size_t(d.room_b)].insert(d.room_a);
  return out;
}

// A built homes house (no colour renders) of `floors` storeys (0: drawn).
scenes::House homesHouse(std::uint64_t seed, int floors) {
  scenes::HouseParams hp;
  hp.seed = seed;
  hp.plan.generator = "homes";
  hp.plan.floors = floors;
  hp.render_colors = false;
  return scenes::generateHouse(hp);
}

bool isOpenPlanRoom(RoomType t) {
  return t == RoomType::kLivingRoom || t == RoomType::kKitchen || t == RoomType::kDiningRoom;
}

}  // namespace

TEST(HomeLayout, PlansFollowTheRulesAndShowWhatRealHomesHave) {
  constexpr int kSeeds = 120;
  std::map<std::string, int> shapes, stairs;
  std::map<int, int> storeys;
  int open_plans = 0, turning = 0, suites = 0, closets_behind = 0, terraces = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const scenes::FloorPlan p = plan(std::uint64_t(seed));
    ASSERT_EQ(p.generator, "homes");
    ++shapes[p.shape], ++storeys[p.levels];
    ASSERT_EQ(int(p.stairs.size()), p.levels - 1) << "seed " << seed;
    for (const auto& st : p.stairs) {
      ++stairs[st.shape];
      EXPECT_LE(st.riser, 0.19f) << "seed " << seed;
      EXPECT_GE(st.riser, 0.13f);
      EXPECT_NEAR(st.riser * float(st.risers), p.storeyHeight(), 1e-4f);
      EXPECT_NEAR(st.z1 - st.z0, p.storeyHeight(), 1e-4f);
      EXPECT_GE(st.tread, 0.26f);
      // Each tread one riser above the last; a landing counts as one.
      for (std::size_t k = 1; k < st.treads.size(); ++k)
        EXPECT_NEAR(st.treads[k].top - st.treads[k - 1].top, st.riser, 1e-4f) << "seed " << seed;
    }
    const auto nb = neighbours(p);
    // Cells do not overlap; rooms are wide enough for what they are.
    for (const auto& a : p.rooms) {
      const float narrowest = isOutdoorRoom(a.type) ? 1.5f : a.type == RoomType::kStairs ? 1.0f : 1.15f;
      EXPECT_GE(std::min(a.cell.width(), a.cell.height()), narrowest) << "seed " << seed << " " << a.name;
      for (const auto& b : p.rooms)
        if (a.index < b.index && a.level == b.level)
          EXPECT_FALSE(a.cell.overlaps(b.cell)) << "seed " << seed << " " << a.name << " " << b.name;
    }
    // Every room reachable from the first through doors and openings.
    std::vector<int> seen = {0};
    for (std::size_t k = 0; k < seen.size(); ++k)
      for (int o : nb[std::size_t(seen[k])])
        if (std::find(seen.begin(), seen.end(), o) == seen.end()) seen.push_back(o);
    EXPECT_EQ(seen.size(), p.rooms.size()) << "seed " << seed;
    bool open_plan = false, turn = false, suite = false, terrace = false;
    for (const auto& r : p.rooms) {
      const auto& n = nb[std::size_t(r.index)];
      if (scenes::isLeafRoom(r.type)) {
        EXPECT_EQ(n.size(), 1u) << "seed " << seed << " " << r.name;
        const RoomType into = p.rooms[std::size_t(*n.begin())].type;
        suite = suite || (r.type == RoomType::kBathroom && into == RoomType::kBedroom);
        closets_behind += r.type == RoomType::kCloset && into == RoomType::kBedroom;
      }
      if (isOutdoorRoom(r.type)) {
        terrace = true;
        ASSERT_EQ(n.size(), 1u) << "seed " << seed;
        EXPECT_EQ(p.rooms[std::size_t(*n.begin())].type,
                  r.type == RoomType::kTerrace ? RoomType::kLivingRoom : RoomType::kBedroom);
      }
    }
    for (const auto& d : p.doors) {
      if (!d.open) continue;
      const RoomType a = p.rooms[std::size_t(d.room_a)].type, b = p.rooms[std::size_t(d.room_b)].type;
      EXPECT_TRUE((isOpenPlanRoom(a) && isOpenPlanRoom(b)) || a == RoomType::kHallway || b == RoomType::kHallway)
          << "seed " << seed << ": an opening between " << scenes::roomLabel(a) << " and " << scenes::roomLabel(b);
      open_plan = open_plan || (isOpenPlanRoom(a) && isOpenPlanRoom(b));
      // A corridor's turn: two hallways, one along x and one along y, joined by an opening.
      const auto &ca = p.rooms[std::size_t(d.room_a)].cell, &cb = p.rooms[std::size_t(d.room_b)].cell;
      turn = turn || (a == RoomType::kHallway && b == RoomType::kHallway &&
                      (ca.width() > ca.height()) != (cb.width() > cb.height()));
    }
    open_plans += open_plan, turning += turn, suites += suite, terraces += terrace;
  }
  for (const char* s : {"rectangle", "L", "T", "U"}) EXPECT_GE(shapes[s], kSeeds / 10) << s;
  EXPECT_GE(open_plans * 3, kSeeds) << "open plans in at least a third of the houses";
  EXPECT_GE(turning * 3, kSeeds) << "corridors that turn";
  EXPECT_GE(suites * 5, kSeeds) << "en-suite bathrooms";
  EXPECT_GT(closets_behind, 0) << "walk-in closets";
  EXPECT_GE(terraces * 5, kSeeds * 2) << "terraces";
  EXPECT_GE((storeys[2] + storeys[3]) * 10, kSeeds * 3) << "more than one storey in 30 % or more";
  EXPECT_GT(storeys[3], 0);
  for (const char* shape : {"straight", "U", "L", "winder", "spiral"}) EXPECT_GT(stairs[shape], 0) << shape;
}

TEST(HomeLayout, SameSeedSamePlanAndBadParametersSaySo) {
  const scenes::FloorPlan a = plan(7), b = plan(7);
  ASSERT_EQ(a.rooms.size(), b.rooms.size());
  for (std::size_t i = 0; i < a.rooms.size(); ++i) {
    EXPECT_EQ(a.rooms[i].name, b.rooms[i].name);
    EXPECT_EQ(a.rooms[i].cell.x0, b.rooms[i].cell.x0);
    EXPECT_EQ(a.rooms[i].cell.y1, b.rooms[i].cell.y1);
  }
  scenes::FloorPlanParams p;
  p.generator = "palace";
  scenes::Rng rng(1);
  EXPECT_THROW(scenes::generateFloorPlan(p, rng), Error);
  p.generator = "homes", p.floors = 5;
  EXPECT_THROW(scenes::generateFloorPlan(p, rng), Error);
  p.generator = "classic", p.floors = 3;
  EXPECT_THROW(scenes::generateFloorPlan(p, rng), Error);
}

TEST(HomeLayout, BuiltHousesAreOneGraphOverEveryRoomTerracesIncluded) {
  int with_terrace = 0, storeys = 0;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    const scenes::House h = homesHouse(seed, int(seed % 3) + 1);  // 1, 2 and 3 storeys
    // house.json asks the graph for the house's rooms, outdoor ones too.
    const nlohmann::json info = scenes::houseInfo(h);
    ASSERT_EQ(info["graph_settings"]["indoor"], "rooms");
    ASSERT_EQ(info["graph_settings"]["passage_spots"], true);
    ASSERT_EQ(info["params"]["generator"], "homes");
    sim::GraphBuilderConfig cfg;
    cfg.scan = "homes";
    cfg.indoor = "rooms", cfg.passage_spots = true;
    sim::GraphBuildReport rep;
    const sim::NavGraph g = sim::buildNavGraph(h.scene, cfg, &rep);
    EXPECT_EQ(g.componentCount(), 1) << "seed " << seed;
    EXPECT_EQ(int(rep.levels.size()), h.plan.levels) << "seed " << seed;
    storeys += h.plan.levels;
    std::set<int> rooms;
    for (const auto& n : g.nodes()) rooms.insert(n.room);
    for (const auto& r : h.plan.rooms) {
      EXPECT_TRUE(rooms.count(r.index)) << "seed " << seed << ": no node in " << r.name;
      with_terrace += isOutdoorRoom(r.type) && rooms.count(r.index);
    }
    // No wall between the rooms of an open plan: a ray at eye height across the opening's
    // middle meets nothing within the two rooms.
    for (const auto& d : h.plan.doors) {
      if (!d.open) continue;
      const auto c = d.center();
      const float eye = float(d.level) * h.plan.storeyHeight() + 1.5f;
      const assets::Vec3 from =
          d.vertical ? assets::Vec3(c.x() - 0.6f, c.y(), eye) : assets::Vec3(c.x(), c.y() - 0.6f, eye);
      const assets::Vec3 to =
          d.vertical ? assets::Vec3(c.x() + 0.6f, c.y(), eye) : assets::Vec3(c.x(), c.y() + 0.6f, eye);
      int crossing = 0;
      for (std::size_t t = 0; t < h.scene.triangles.size(); ++t) {
        const int o = h.scene.triangle_object[t];
        if (o <= 0 || h.scene.categories[std::size_t(h.scene.objects[std::size_t(o - 1)].category)] != "wall") continue;
        // The wall's plane crossed between from and to, within its triangle's box.
        const auto& tri = h.scene.triangles[t];
        const auto &p0 = h.scene.positions[std::size_t(tri[0])], &p1 = h.scene.positions[std::size_t(tri[1])],
                   &p2 = h.scene.positions[std::size_t(tri[2])];
        const assets::Vec3 lo = p0.cwiseMin(p1).cwiseMin(p2), hi = p0.cwiseMax(p1).cwiseMax(p2);
        const assets::Vec3 mid = 0.5f * (from + to);
        if (d.vertical ? (lo.x() <= to.x() && hi.x() >= from.x() && std::abs(hi.x() - lo.x()) < 1e-4f &&
                          mid.y() >= lo.y() && mid.y() <= hi.y() && eye >= lo.z() && eye <= hi.z())
                       : (lo.y() <= to.y() && hi.y() >= from.y() && std::abs(hi.y() - lo.y()) < 1e-4f &&
                          mid.x() >= lo.x() && mid.x() <= hi.x() && eye >= lo.z() && eye <= hi.z()))
          ++crossing;
      }
      EXPECT_EQ(crossing, 0) << "seed " << seed << ": a wall across the opening at " << c.transpose();
    }
  }
  EXPECT_GT(with_terrace, 0) << "terraces walked on";
  EXPECT_EQ(storeys, 2 + 3 + 1 + 2 + 3 + 1 + 2 + 3) << "every storey of the 8 houses built";
}

// Every stair shape climbed: a two-storey house with each (the first seeds that draw it) is one
// graph over both storeys.
TEST(HomeLayout, EveryStairShapeIsClimbed) {
  std::set<std::string> climbed;
  for (std::uint64_t seed = 100; seed < 160 && climbed.size() < 5; ++seed) {
    const scenes::House h = homesHouse(seed, 2);
    const std::string shape = h.plan.stairs.at(0).shape;
    if (climbed.count(shape)) continue;
    sim::GraphBuilderConfig cfg;
    cfg.scan = "stair_" + shape;
    cfg.indoor = "rooms", cfg.passage_spots = true;
    sim::GraphBuildReport rep;
    const sim::NavGraph g = sim::buildNavGraph(h.scene, cfg, &rep);
    ASSERT_EQ(rep.levels.size(), 2u) << shape << " seed " << seed;
    EXPECT_EQ(g.componentCount(), 1) << shape << " seed " << seed;
    climbed.insert(shape);
  }
  EXPECT_EQ(climbed, (std::set<std::string>{"L", "U", "spiral", "straight", "winder"}));
}

// Where a flight arrives through an opening wider than its arrival (the U's and the spiral's,
// open along the well's corridor side), a balustrade 1 m high guards the rest of the opening on
// the slab's edge, and none stands where the flight arrives; the flight is still climbed
// (EveryStairShapeIsClimbed). A straight flight arrives through an opening its own width: none.
TEST(HomeLayout, TheDropBesideAnArrivalIsGuarded) {
  std::set<std::string> seen;
  for (std::uint64_t seed = 100; seed < 160 && seen.size() < 3; ++seed) {
    const scenes::House h = homesHouse(seed, 2);
    const scenes::Stair& st = h.plan.stairs.at(0);
    if (seen.count(st.shape) || (st.shape != "U" && st.shape != "spiral" && st.shape != "straight")) continue;
    seen.insert(st.shape);
    const assets::Scene& sc = h.scene;
    std::vector<const assets::Object*> rails;
    for (const auto& o : sc.objects)
      if (sc.categories[std::size_t(o.category)] == "railing" && o.name.rfind("railing_stairs", 0) == 0)
        rails.push_back(&o);
    if (st.shape == "straight") {
      EXPECT_TRUE(rails.empty()) << "seed " << seed;
      continue;
    }
    ASSERT_EQ(rails.size(), 1u) << st.shape << " seed " << seed;
    const scenes::Door& d = h.plan.doors.at(std::size_t(st.top_door));
    ASSERT_FALSE(d.vertical);
    // The arrival's extent along the opening.
    float a0 = 1e9f, a1 = -1e9f;
    if (!st.arrival_poly.empty()) {
      for (const auto& p : st.arrival_poly)
        if (std::abs(p.y() - d.line) < 1e-3f) a0 = std::min(a0, p.x()), a1 = std::max(a1, p.x());
    } else {
      a0 = st.arrival.x0, a1 = st.arrival.x1;
    }
    ASSERT_LT(a0, a1);
    // Every railing triangle on the opening's line, 1 m above the upper floor, beside the arrival.
    for (std::size_t t = 0; t < sc.triangles.size(); ++t) {
      if (sc.triangle_object[t] != rails[0]->id) continue;
      assets::Aabb box;
      for (int k = 0; k < 3; ++k) box.extend(sc.positions[std::size_t(sc.triangles[t][k])]);
      EXPECT_NEAR(0.5f * (box.min.y() + box.max.y()), d.line, 0.03f);
      EXPECT_GE(box.min.z(), st.z1 - 1e-4f);
      EXPECT_LE(box.max.z(), st.z1 + 1.0f + 1e-4f);
      EXPECT_GE(box.min.x(), d.lo - 1e-4f);
      EXPECT_LE(box.max.x(), d.hi + 1e-4f);
      EXPECT_TRUE(box.max.x() <= a0 + 1e-4f || box.min.x() >= a1 - 1e-4f) << st.shape << ": a railing at the arrival";
    }
    EXPECT_GT(rails[0]->bounds.max.x() - rails[0]->bounds.min.x(), 0.5f) << st.shape;
    EXPECT_NEAR(rails[0]->bounds.max.z() - rails[0]->bounds.min.z(), 1.0f, 1e-3f);
  }
  EXPECT_EQ(seen, (std::set<std::string>{"U", "spiral", "straight"}));
}

// A room walked through to reach another (more than one door: a bedroom before its en-suite or
// balcony, a hallway) keeps the plan's 0.8 m route between its doors: on the built furniture's
// triangles (their plan bounds, rugs aside), a disc of radius 0.39 m joins every door of it.
TEST(HomeLayout, FurnitureLeavesARouteThroughRoomsWalkedThrough) {
  int rooms_checked = 0, rooms_without_route = 0;
  for (std::uint64_t seed = 200; seed < 240; ++seed) {
    const scenes::House h = homesHouse(seed, 0);
    EXPECT_FLOAT_EQ(h.plan.route_width, 0.8f);
    for (const auto& r : h.plan.rooms) {
      if (r.doors.size() < 2 || r.type == RoomType::kStairs) continue;
      std::vector<scenes::Rect> obstacles;
      for (std::size_t i = 0; i < h.furniture.size(); ++i) {
        if (h.furniture[i].room != r.index || h.furniture[i].category == "rug") continue;
        const auto& b = h.scene.objects.at(std::size_t(h.furniture_object[i] - 1)).bounds;
        obstacles.push_back({b.min.x(), b.min.y(), b.max.x(), b.max.y()});
      }
      // The doors a 0.78 m disc joins in the room as built, or, with `empty`, with no furniture.
      auto missing = [&](bool empty) {
        const scenes::RoomGrid g = scenes::roomGrid(r.interior, empty ? std::vector<scenes::Rect>{} : obstacles, 0.39f);
        const auto& first = h.plan.doors[std::size_t(r.doors[0])];
        const auto seen = scenes::floodFrom(g, scenes::doorSeed(h.plan, first, r.index));
        std::vector<int> out;
        for (int di : r.doors) {
          int i = 0, j = 0;
          const bool in = g.cellOf(scenes::doorSeed(h.plan, h.plan.doors[std::size_t(di)], r.index), i, j);
          if (seen.empty() || !in || !seen[std::size_t(j) * g.nx + i]) out.push_back(di);
        }
        return out;
      };
      // A door beside a corner, or a narrow opening, leaves no such route even in the empty
      // room: there the placement keeps the 0.6 m one (FloorPlan::route_width).
      if (!missing(true).empty()) {
        ++rooms_without_route;
        continue;
      }
      EXPECT_EQ(missing(false), std::vector<int>{})
          << "seed " << seed << " " << r.name << ": doors without a 0.78 m route";
      ++rooms_checked;
    }
  }
  EXPECT_GT(rooms_checked, 100) << "rooms walked through, over 40 houses";
  EXPECT_LT(rooms_without_route * 10, rooms_checked) << "rooms whose empty floor has no 0.78 m route";
}
