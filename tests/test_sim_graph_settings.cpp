// The graph builder's settings come from one field list (sim/nav/graph_builder.h,
// physics_world.h): the JSON keys of the sidecar and of house.json's graph_settings, the flags
// of `emnav graph` and the Python keywords, each value's range written once. Here the reader
// and the builder enforce the ranges (the flags: test_sim_graph_cli; Python: test_emnav_scenes).
#include "sim/nav/graph_builder.h"
#include "sim/nav/house_graph_settings.h"
#include "tests/support/error_of.h"

#include "assets/core/atomic_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

using namespace emnav;
using namespace emnav::sim;
using emnav::test::errorOf;
namespace fs = std::filesystem;

TEST(GraphSettings, TheDefaultsPassTheirOwnChecksAndRoundTripThroughJson) {
  const GraphBuilderConfig d;
  EXPECT_NO_THROW(checkFields(d, "defaults"));
  GraphBuilderConfig back;
  back.spacing = 9.0f, back.body.radius = 0.9f;
  readFields(d.toJson(), "sidecar", back);
  EXPECT_EQ(back.toJson(), d.toJson());
  // The sidecar's keys, as graphs written before the field list have them.
  const nlohmann::json j = d.toJson();
  for (const char* key : {"spacing", "cover_ratio", "max_edge", "sample_spacing", "neighbors", "seed", "min_level_area",
                          "min_island_area", "door_nodes", "passage_spots", "collinear_deg", "indoor", "passable",
                          "furniture_boxes", "scan"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"radius", "height", "camera_height", "max_step", "max_slope_deg", "sample_step", "stair_lift",
                          "stair_radius", "stair_height", "foot_reach"})
    EXPECT_TRUE(j.at("agent").contains(key)) << key;
  EXPECT_EQ(j.size(), 16u);
  EXPECT_EQ(j.at("agent").size(), 10u);
}

TEST(GraphSettings, TheReaderAndTheBuilderEnforceEachRange) {
  auto read = [](const nlohmann::json& j) {
    return [j] {
      GraphBuilderConfig c;
      readFields(j, "settings.json", c);
    };
  };
  EXPECT_EQ(errorOf(read({{"spacing", 0.2}})), "settings.json: 'spacing' must be in [0.5, 10], got 0.2");
  EXPECT_EQ(errorOf(read({{"cover_ratio", 5}})), "settings.json: 'cover_ratio' must be in [0.2, 2], got 5");
  EXPECT_EQ(errorOf(read({{"indoor", "roof"}})),
            "settings.json: 'indoor' must be one of auto, ceiling, building, rooms, any, got 'roof'");
  EXPECT_EQ(errorOf(read({{"agent", {{"radius", 2.0}}}})),
            "settings.json: agent: 'radius' must be in [0.05, 1], got 2");
  EXPECT_EQ(errorOf(read({{"agent", {{"radios", 0.2}}}})), "settings.json: agent: unknown entry 'radios'");
  EXPECT_EQ(errorOf(read({{"sample_spacing", 0}})), "settings.json: 'sample_spacing' must be in (0, 1], got 0");
  EXPECT_EQ(errorOf(read({{"spacing", 0.5}, {"agent", {{"radius", 0.2}}}})), "(no error)");
  // A config filled in code is checked by the builder, before it reads the scene.
  GraphBuilderConfig c;
  c.collinear_deg = 45.0f;
  EXPECT_EQ(errorOf([&] { buildNavGraph(assets::Scene{}, c); }),
            "graph builder: 'collinear_deg' must be in [90, 180], got 45");
}

TEST(GraphSettings, AHouseJsonSetsAnyFieldOfTheListIncludingTheBody) {
  const fs::path dir = fs::temp_directory_path() / ("emnav_graph_settings_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  writeJsonAtomic(dir / "house.json", {{"graph_settings", {{"cover_ratio", 0.44}, {"agent", {{"radius", 0.2}}}}}});
  GraphBuilderConfig c;
  const auto applied = applyHouseGraphSettings(dir / "house.glb", c);
  EXPECT_EQ(applied, (std::vector<std::string>{"agent.radius 0.2", "cover_ratio 0.44"}));
  EXPECT_FLOAT_EQ(c.cover_ratio, 0.44f);
  EXPECT_FLOAT_EQ(c.body.radius, 0.2f);
  writeJsonAtomic(dir / "house.json", {{"graph_settings", {{"agent", {{"max_step", 0.9}}}}}});
  GraphBuilderConfig unchanged;
  EXPECT_EQ(errorOf([&] { applyHouseGraphSettings(dir / "house.glb", unchanged); }),
            (dir / "house.json").string() + ": graph_settings: agent: 'max_step' must be in [0, 0.5], got 0.9");
  EXPECT_EQ(unchanged.toJson(), GraphBuilderConfig{}.toJson());
  EXPECT_TRUE(applyHouseGraphSettings(dir / "scene.obj", unchanged).empty()) << "only a house folder's house.glb";
  fs::remove_all(dir);
}
