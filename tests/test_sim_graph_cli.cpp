// `emnav graph` end to end on a generated house: --scene writes the connectivity file, the
// sidecar, the report, the image and config.json; --stats prints the numbers a test
// recomputes from the written JSON (nodes, unobstructed pairs, mean edge over the poses,
// degree, components by union-find, rooms covered from the sidecar); bad input exits 1 with
// one line on stderr and writes nothing; a usage error exits 2.
#include "assets/core/atomic_file.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/connectivity.h"

#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numeric>
#include <set>
#include <sstream>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("emnav_test_graph_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

// Runs emnav with `args`; stdout and stderr into the given strings.
int run(const std::string& args, std::string* out, std::string* err, const fs::path& tmp) {
  const testkit::RunResult r = testkit::runEmnav(args, tmp);
  if (out) *out = r.out;
  if (err) *err = r.err;
  return r.code;
}

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(GraphCli, AHouseFoldersMeshIsNamedAfterItsFolder) {
  EXPECT_EQ(sim::scanNameOfMesh("/data/houses/house_007/house.glb"), "house_007");
  EXPECT_EQ(sim::scanNameOfMesh("houses/Maison Blanche/house.obj"), "Maison Blanche");
  EXPECT_EQ(sim::scanNameOfMesh("/data/scans/kitchen.obj"), "kitchen");
  EXPECT_EQ(sim::scanNameOfMesh("/data/scans/house_glb.glb"), "house_glb");
}

TEST(GraphCli, StatsMatchTheWrittenGraphAndBadInputWritesNothing) {
  const fs::path tmp = tempDir("work");
  fs::create_directories(tmp);
  const fs::path houses = tmp / "H", graphs = tmp / "G";
  ASSERT_EQ(run("gen-houses --count 1 --seed 4 --out " + houses.string(), nullptr, nullptr, tmp), 0);
  const fs::path glb = houses / "train_000" / "house.glb";
  std::string out, err;
  ASSERT_EQ(run("graph --scene " + glb.string() + " --scan h4 --out " + graphs.string(), &out, &err, tmp), 0) << err;
  for (const char* f : {"h4_connectivity.json", "h4_graph.json", "h4_report.json", "h4_graph.png", "config.json"})
    EXPECT_TRUE(fs::exists(graphs / f)) << f;
  EXPECT_NE(out.find("wrote " + (graphs / "h4_connectivity.json").string()), std::string::npos) << out;

  // Recompute the statistics from the JSON, independently of sim/.
  const auto conn = readJson(graphs / "h4_connectivity.json");
  const auto side = readJson(graphs / "h4_graph.json");
  const int n = int(conn.size());
  ASSERT_GT(n, 10);
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) {
    return parent[std::size_t(x)] == x ? x : parent[std::size_t(x)] = find(parent[std::size_t(x)]);
  };
  int edges = 0;
  double length = 0;
  auto pos = [&](int i) {
    const auto& p = conn[std::size_t(i)]["pose"];
    return std::array<double, 3>{p[3].get<double>(), p[7].get<double>(), p[11].get<double>()};
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (conn[std::size_t(i)]["unobstructed"][std::size_t(j)].get<bool>()) {
        ++edges;
        const auto a = pos(i), b = pos(j);
        length +=
            std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        parent[std::size_t(find(i))] = find(j);
      }
  std::set<int> roots, rooms;
  for (int i = 0; i < n; ++i) roots.insert(find(i));
  for (const auto& node : side["nodes"])
    if (node["room"].get<int>() >= 0) rooms.insert(node["room"].get<int>());
  const std::size_t total_rooms = side["rooms"].size();
  char expect[256];
  std::snprintf(expect, sizeof expect,
                "nodes %5d  edges %5d  mean edge %.2f m  mean degree %.2f  components %zu  rooms covered %zu/%zu", n,
                edges, length / edges, 2.0 * edges / n, roots.size(), rooms.size(), total_rooms);
  ASSERT_EQ(run("graph --stats " + (graphs / "h4_connectivity.json").string(), &out, &err, tmp), 0) << err;
  EXPECT_NE(out.find(expect), std::string::npos) << "got:      " << out << "expected: " << expect;
  EXPECT_EQ(roots.size(), 1u);
  EXPECT_EQ(rooms.size(), total_rooms);
  // A directory of graphs: the same line and a total.
  ASSERT_EQ(run("graph --stats " + graphs.string(), &out, &err, tmp), 0) << err;
  EXPECT_NE(out.find(expect), std::string::npos) << out;
  EXPECT_NE(out.find("total: 1 graphs, " + std::to_string(n) + " nodes, " + std::to_string(edges) + " edges"),
            std::string::npos)
      << out;

  // Bad input: exit 1, one line naming the file, nothing written.
  const fs::path bad = tmp / "bad.obj", nowhere = tmp / "nothing";
  writeFileAtomic(bad, "this is not a mesh\n");
  EXPECT_EQ(run("graph --scene " + bad.string() + " --out " + nowhere.string(), &out, &err, tmp), 1);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(nowhere));
  EXPECT_EQ(run("graph --stats " + (tmp / "missing_connectivity.json").string(), &out, &err, tmp), 1);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("missing_connectivity.json"), std::string::npos) << err;
  writeFileAtomic(tmp / "broken_connectivity.json", "[{\"image_id\": 3}]");
  EXPECT_EQ(run("graph --stats " + (tmp / "broken_connectivity.json").string(), &out, &err, tmp), 1);
  EXPECT_EQ(lines(err), 1) << err;
  // Usage errors: exit 2.
  EXPECT_EQ(run("graph", &out, &err, tmp), 2);
  EXPECT_EQ(run("graph --scene " + glb.string() + " --stats x", &out, &err, tmp), 2);
  EXPECT_EQ(run("graph --scene " + glb.string() + " --spacing -1", &out, &err, tmp), 2);
  // The flag's range is the field list's, as house.json's and Python's (test_sim_graph_settings).
  EXPECT_EQ(run("graph --scene " + glb.string() + " --spacing 0.2", &out, &err, tmp), 2);
  EXPECT_NE(err.find("must be in [0.5, 10], got 0.2"), std::string::npos) << err;
  EXPECT_EQ(run("graph --scene " + glb.string() + " --radius 2", &out, &err, tmp), 2);
  EXPECT_NE(err.find("must be in [0.05, 1], got 2"), std::string::npos) << err;
  fs::remove_all(tmp);
}

// house.json's graph_settings (what `emnav import` writes): `graph` builds with them, a flag
// wins over them, and a bad entry is a one-line error naming house.json with nothing written.
TEST(GraphCli, AHouseFoldersGraphSettingsApplyUnlessAFlagIsGiven) {
  const fs::path tmp = tempDir("settings");
  fs::create_directories(tmp);
  const fs::path houses = tmp / "H";
  ASSERT_EQ(run("gen-houses --count 1 --seed 4 --out " + houses.string(), nullptr, nullptr, tmp), 0);
  const fs::path dir = houses / "train_000", glb = dir / "house.glb";
  auto info = readJson(dir / "house.json");
  ASSERT_FALSE(info.contains("graph_settings"));  // generated houses keep the builder's defaults
  auto nodes = [&](const std::string& flags, const std::string& name, std::string* out) {
    std::string err;
    EXPECT_EQ(run("graph --scene " + glb.string() + " --out " + (tmp / name).string() + flags, out, &err, tmp), 0)
        << err;
    return int(readJson(tmp / name / "train_000_connectivity.json").size());
  };
  std::string out;
  const int plain = nodes("", "plain", &out);
  EXPECT_EQ(out.find("graph settings from"), std::string::npos) << out;
  EXPECT_FLOAT_EQ(readJson(tmp / "plain" / "config.json")["options"]["cover_ratio"].get<float>(), 0.7f);

  info["graph_settings"] = {{"cover_ratio", 0.44}};
  writeJsonAtomic(dir / "house.json", info);
  const int dense = nodes("", "dense", &out);
  EXPECT_NE(out.find("graph settings from " + (dir / "house.json").string() + ": cover_ratio 0.44"), std::string::npos)
      << out;
  EXPECT_FLOAT_EQ(readJson(tmp / "dense" / "config.json")["options"]["cover_ratio"].get<float>(), 0.44f);
  EXPECT_GT(dense, plain);  // every spot within 0.99 m of walking of a node instead of 1.58 m
  EXPECT_EQ(nodes(" --cover-ratio 0.7", "flag", &out), plain);
  EXPECT_FLOAT_EQ(readJson(tmp / "flag" / "config.json")["options"]["cover_ratio"].get<float>(), 0.7f);

  for (const nlohmann::json& bad : {nlohmann::json{{"cover_ratio", 5.0}}, nlohmann::json{{"coverratio", 0.5}},
                                    nlohmann::json{{"cover_ratio", "dense"}}}) {
    info["graph_settings"] = bad;
    writeJsonAtomic(dir / "house.json", info);
    std::string err;
    EXPECT_EQ(run("graph --scene " + glb.string() + " --out " + (tmp / "bad").string(), &out, &err, tmp), 1) << bad;
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_NE(err.find((dir / "house.json").string()), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(tmp / "bad"));
  }
  fs::remove_all(tmp);
}
