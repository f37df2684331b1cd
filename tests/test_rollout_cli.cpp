// `emnav rollout` end to end on a tiny house built in code (testkit::twoRoomScene saved as
// GLB, a 5-node graph written in the connectivity format, an R2R file): the files of every
// step exist with the declared sizes, the map's start/goal markers sit at the nodes' pixels,
// episode.json metrics equal `emnav eval`, continuous mode marks the collision of a move
// through a wall, bad predictions write nothing, and the HTML works in headless chromium.
#include "assets/core/atomic_file.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "render/image_io.h"
#include "sim/nav/connectivity.h"
#include "sim/rollout/topdown_map.h"
#include "support/asset_fixtures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>

namespace emnav {
namespace {

namespace fs = std::filesystem;
using testkit::runEmnav;

// vp0 (1,2.6) - vp1 (3,2.6) - vp2 (5,2.6) - vp3 (7,2.6) along the open side of the wall at
// x = 4 (which spans y 0..2), vp4 (3,1) below vp1; the edge vp4 - vp2 crosses that wall
// (the graph claims it, physics refuses it: continuous mode collides there).
struct Fixture {
  fs::path root, houses, tasks;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.root = testkit::scratchDir("rollout_cli");
    x.houses = x.root / "houses";
    const fs::path h = x.houses / "h1";
    fs::create_directories(h);
    assets::saveScene(testkit::twoRoomScene(), h / "house.glb");
    const float xy[5][2] = {{1.0f, 2.6f}, {3.0f, 2.6f}, {5.0f, 2.6f}, {7.0f, 2.6f}, {3.0f, 1.0f}};
    std::vector<sim::NavNode> nodes;
    for (int i = 0; i < 5; ++i) {
      sim::NavNode n;
      n.id = "vp" + std::to_string(i);
      n.position = sim::Vec3(xy[i][0], xy[i][1], 1.5f);
      n.pose = sim::cameraPose(n.position);
      n.floor = 0;
      n.room = xy[i][0] < 4 ? 0 : 1;
      nodes.push_back(n);
    }
    sim::NavGraph g("h1", nodes, {{0, 1}, {1, 2}, {2, 3}, {1, 4}, {4, 2}});
    sim::GraphSidecar side;
    side.scene = "house.glb";
    side.rooms = {{0, "bedroom_0", "bedroom", 0}, {1, "dining_room_0", "dining room", 0}};
    sim::writeGraph(g, h, side);
    x.tasks = x.root / "R2R_test.json";
    const nlohmann::json r2r =
        nlohmann::json::array({{{"distance", 6.0},
                                {"scan", "h1"},
                                {"path_id", 1},
                                {"path", {"vp0", "vp1", "vp2", "vp3"}},
                                {"heading", M_PI / 2},
                                {"instructions", {"Walk past the bed into the dining room.", "Go to the far chair."}}},
                               {{"distance", 3.8},
                                {"scan", "h1"},
                                {"path_id", 2},
                                {"path", {"vp4", "vp2", "vp3"}},
                                {"heading", 0.0},
                                {"instructions", {"Cut through to the dining table and stop by the chair."}}}});
    writeJsonAtomic(x.tasks, r2r);
    return x;
  }();
  return f;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string rolloutArgs(const fs::path& out, const std::string& policy, const std::string& extra = "") {
  const Fixture& f = fixture();
  return "rollout --houses " + q(f.houses) + " --tasks " + q(f.tasks) + " " + policy + " --size 64x48 --map-size 200 " +
         extra + " --out " + q(out);
}

TEST(RolloutCli, StepFilesExistWithTheDeclaredSizes) {
  const Fixture& f = fixture();
  const fs::path out = f.root / "shortest";
  const auto r = runEmnav(rolloutArgs(out, "--baseline shortest"), f.root);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"index.html", "metrics.json", "config.json"}) EXPECT_TRUE(fs::exists(out / name)) << name;
  const nlohmann::json metrics = readJson(out / "metrics.json");
  ASSERT_EQ(metrics["per_episode"].size(), 3u);  // 1_0, 1_1, 2_0
  for (const auto& m : metrics["per_episode"]) {
    const fs::path ep = out / "episodes" / m["instr_id"].get<std::string>();
    const nlohmann::json e = readJson(ep / "episode.json");
    ASSERT_FALSE(e["steps"].empty());
    // The shortest baseline turns to face each next viewpoint, then moves: at least one
    // entry per path viewpoint, and the last step stops at the goal.
    EXPECT_GE(e["steps"].size(), e["reference_path"].size());
    EXPECT_EQ(e["steps"].back()["action"], "stop");
    EXPECT_EQ(e["steps"].back()["viewpoint"], e["reference_path"].back());
    for (const auto& s : e["steps"]) {
      const auto img = render::readPngRGB(ep / s["image"].get<std::string>());
      EXPECT_EQ(img.width, 64 + 48);
      EXPECT_EQ(img.height, 48);
      const auto pano = render::readPngRGB(ep / s["panorama"].get<std::string>());
      EXPECT_EQ(pano.width, 12 * 32);
      EXPECT_EQ(pano.height, 24);
      if (s["action"] == "forward") {
        ASSERT_GE(s["chosen"].get<int>(), 1);
        EXPECT_EQ(s["candidates"][s["chosen"].get<int>() - 1]["viewpoint"], s["next_viewpoint"]);
      }
    }
    EXPECT_TRUE(fs::exists(ep / "rollout.gif"));
    EXPECT_TRUE(fs::exists(ep / "index.html"));
    const auto map = render::readPngRGB(ep / "map.png");
    EXPECT_EQ(map.width, 200);
    EXPECT_EQ(map.height, 200);
  }
  // The rendered view is not empty: the scene is lit in front of the camera.
  const auto first = render::readPngRGB(out / "episodes" / "1_0" / "step_000.png");
  long sum = 0;
  for (int y = 20; y < 40; ++y)
    for (int x = 10; x < 54; ++x) sum += first.at(x, y, 1);
  EXPECT_GT(sum / (20 * 44), 20);
}

TEST(RolloutCli, MapMarkersAreAtTheNodesPixels) {
  const Fixture& f = fixture();
  const fs::path out = f.root / "markers";
  {
    const auto rr_ = runEmnav(rolloutArgs(out, "--baseline stop", "--ids 1_0"), f.root);
    ASSERT_EQ(rr_.code, 0) << rr_.err;
  }
  // The same map the rollout drew: same scene (read back from the GLB), graph and size.
  const auto scene = assets::loadScene(f.houses / "h1" / "house.glb");
  const auto g =
      std::make_shared<const sim::NavGraph>(sim::readConnectivity(sim::connectivityPath(f.houses / "h1", "h1")));
  const sim::TopDownMap map(scene, g, 200, 200);
  const auto img = render::readPngRGB(out / "episodes" / "1_0" / "map.png");
  for (auto [vp, colour] : {std::pair{"vp0", sim::map_colors::kStart}, std::pair{"vp3", sim::map_colors::kGoal}}) {
    const auto& n = g->node(g->index(vp));
    const render::Vec2 p = map.transform().toPixel(n.position.x(), n.position.y());
    EXPECT_NEAR((map.transform().toWorld(p) - render::Vec2(n.position.x(), n.position.y())).norm(), 0.0f, 1e-4f);
    const auto* px = img.pixel(int(p.x()), int(p.y()));
    EXPECT_EQ((render::Rgb{px[0], px[1], px[2]}), colour) << vp << " at " << p.transpose();
  }
}

TEST(RolloutCli, EpisodeMetricsEqualEval) {
  const Fixture& f = fixture();
  for (const std::string baseline : {"random", "shortest"}) {
    const fs::path out = f.root / ("metrics_" + baseline), eval = f.root / ("eval_" + baseline + ".json");
    {
      const auto rr_ = runEmnav(rolloutArgs(out, "--baseline " + baseline + " --seed 5"), f.root);
      ASSERT_EQ(rr_.code, 0) << rr_.err;
    }
    const auto e = runEmnav("eval --tasks " + q(f.tasks) + " --graphs " + q(f.houses / "h1") + " --baseline " +
                                baseline + " --seed 5 --out " + q(eval),
                            f.root);
    ASSERT_EQ(e.code, 0) << e.err;
    const nlohmann::json ev = readJson(eval);
    ASSERT_EQ(ev["per_episode"].size(), 3u);
    for (const auto& m : ev["per_episode"]) {
      const nlohmann::json ep = readJson(out / "episodes" / m["instr_id"].get<std::string>() / "episode.json");
      for (const auto& [k, v] : m.items()) {
        ASSERT_TRUE(ep["metrics"].contains(k)) << k;
        if (v.is_number())
          EXPECT_DOUBLE_EQ(ep["metrics"][k].get<double>(), v.get<double>()) << baseline << " " << k;
        else
          EXPECT_EQ(ep["metrics"][k], v) << k;
      }
      EXPECT_EQ(int(ep["steps"].size()) - 1, m["steps"].get<int>()) << "one step image per trajectory entry";
    }
  }
  // Hand check on the shortest path of 1_0: 3 edges of 2 m, success, SPL 1.
  const nlohmann::json ep = readJson(f.root / "metrics_shortest" / "episodes" / "1_0" / "episode.json");
  EXPECT_NEAR(ep["metrics"]["pl"].get<double>(), 6.0, 1e-5);
  EXPECT_EQ(ep["metrics"]["sr"].get<double>(), 1.0);
  EXPECT_NEAR(ep["metrics"]["spl"].get<double>(), 1.0, 1e-6);
}

TEST(RolloutCli, DeterministicForASeed) {
  const Fixture& f = fixture();
  const fs::path a = f.root / "det_a", b = f.root / "det_b";
  {
    const auto rr_ = runEmnav(rolloutArgs(a, "--baseline random --seed 9", "--threads 2"), f.root);
    ASSERT_EQ(rr_.code, 0) << rr_.err;
  }
  {
    const auto rr_ = runEmnav(rolloutArgs(b, "--baseline random --seed 9", "--threads 1"), f.root);
    ASSERT_EQ(rr_.code, 0) << rr_.err;
  }
  for (const char* ep : {"1_0", "1_1", "2_0"}) {
    EXPECT_EQ(readFile(a / "episodes" / ep / "episode.json"), readFile(b / "episodes" / ep / "episode.json")) << ep;
    EXPECT_EQ(readFile(a / "episodes" / ep / "rollout.gif"), readFile(b / "episodes" / ep / "rollout.gif")) << ep;
  }
}

TEST(RolloutCli, ContinuousMarksTheCollisionThroughTheWall) {
  const Fixture& f = fixture();
  const fs::path out = f.root / "continuous";
  const auto r = runEmnav(rolloutArgs(out, "--baseline shortest", "--continuous --outputs rgb,depth,semantic"), f.root);
  ASSERT_EQ(r.code, 0) << r.err;
  // 2_0 walks vp4 (3,1) -> vp2 (5,2.6): straight through the wall at x = 4 (y < 2).
  const nlohmann::json e = readJson(out / "episodes" / "2_0" / "episode.json");
  bool collided = false;
  for (const auto& s : e["steps"]) {
    if (s["action"] == "forward" && s["viewpoint"] == "vp4") {
      collided = s["collided"].get<bool>();
      // The body (radius 0.25) never passes through the wall (x 3.95..4.05, y < 2): below its
      // end it stays on the near side.
      for (const auto& p : s["swept"])
        if (p[1].get<double>() < 1.7) {
          EXPECT_LT(p[0].get<double>(), 3.95 - 0.2) << p.dump();
        }
    }
    EXPECT_TRUE(fs::exists(out / "episodes" / "2_0" / s["depth"].get<std::string>()));
    EXPECT_TRUE(fs::exists(out / "episodes" / "2_0" / s["semantic"].get<std::string>()));
  }
  EXPECT_TRUE(collided);
  // 1_0 goes through the open part: no collision, and the swept path ends near each next node.
  const nlohmann::json free = readJson(out / "episodes" / "1_0" / "episode.json");
  for (const auto& s : free["steps"])
    if (s["action"] == "forward") {
      EXPECT_FALSE(s["collided"].get<bool>()) << s["viewpoint"];
      ASSERT_FALSE(s["swept"].empty());
    }
  // The collision is drawn (black) on the final map.
  const auto img = render::readPngRGB(out / "episodes" / "2_0" / "map.png");
  int black = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) black += img.at(x, y, 0) < 20 && img.at(x, y, 1) < 20 && img.at(x, y, 2) < 20;
  EXPECT_GT(black, 10);
}

void expectNothingWritten(const fs::path& out) {
  EXPECT_FALSE(fs::exists(out)) << out;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(out.filename().string()), std::string::npos)
        << "left behind: " << e.path();
}

TEST(RolloutCli, BadPredictionsWriteNothing) {
  const Fixture& f = fixture();
  const fs::path dir = f.root / "bad";
  fs::create_directories(dir);
  const fs::path unknown_vp = dir / "unknown_vp.json", unknown_ep = dir / "unknown_ep.json";
  writeJsonAtomic(unknown_vp,
                  nlohmann::json::array({{{"instr_id", "1_0"}, {"trajectory", {{"vp0", 0, 0}, {"nowhere", 0, 0}}}}}));
  writeJsonAtomic(unknown_ep, nlohmann::json::array({{{"instr_id", "1_0"}, {"trajectory", {{"vp0", 0, 0}}}},
                                                     {{"instr_id", "77_0"}, {"trajectory", {{"vp0", 0, 0}}}}}));
  for (const auto& [file, needle] : {std::pair{unknown_vp, "nowhere"}, std::pair{unknown_ep, "77_0"}}) {
    const fs::path out = dir / ("out_" + file.stem().string());
    const auto r = runEmnav(rolloutArgs(out, "--predictions " + q(file)), dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file.filename().string()), std::string::npos) << r.err;
    expectNothingWritten(out);
  }
  // A good predictions file for a subset rolls out just that subset.
  const fs::path good = dir / "good.json", out = dir / "out_good";
  writeJsonAtomic(good, nlohmann::json::array({{{"instr_id", "2_0"}, {"trajectory", {{"vp4", 0, 0}, {"vp1", 0, 0}}}}}));
  const auto r = runEmnav(rolloutArgs(out, "--predictions " + q(good)), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json m = readJson(out / "metrics.json");
  ASSERT_EQ(m["per_episode"].size(), 1u);
  EXPECT_EQ(m["per_episode"][0]["instr_id"], "2_0");
  // --run on a folder that is not a training run: a one-line error, nothing written.
  const fs::path run_out = dir / "out_run";
  const auto rr = runEmnav(rolloutArgs(run_out, "--run some_run"), dir);
  EXPECT_EQ(rr.code, 1);
  EXPECT_NE(rr.err.find("some_run"), std::string::npos) << rr.err;  // no config.json (or: no agent in this build)
  expectNothingWritten(run_out);
}

// --- the pages in a real browser -----------------------------------------------------------

std::string chromium() {
  for (const char* c : {"chromium", "chromium-browser"}) {
    const std::string cmd = std::string("command -v ") + c + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return c;
  }
  return "";
}

std::string dumpDom(const std::string& browser, const fs::path& page, const fs::path& dir) {
  const fs::path profile = dir / "chromium-profile", dom = dir / (page.parent_path().filename().string() + "_dom.html");
  fs::create_directories(profile);
  const std::string cmd = "timeout 60 " + browser +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                          "--disable-background-networking --disable-component-update --disable-sync "
                          "--user-data-dir=" +
                          q(profile) + " --dump-dom 'file://" + fs::absolute(page).string() + "' >" + q(dom) +
                          " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return "";
  return readFile(dom);
}

TEST(RolloutHtml, ChromiumShowsTheTableAndAnEpisodePage) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium is not installed (tools/install-deps.sh --test installs it)";
  const Fixture& f = fixture();
  const fs::path out = f.root / "html";
  {
    const auto rr_ = runEmnav(rolloutArgs(out, "--baseline shortest"), f.root);
    ASSERT_EQ(rr_.code, 0) << rr_.err;
  }
  const std::string index = dumpDom(browser, out / "index.html", f.root);
  ASSERT_FALSE(index.empty()) << "chromium --dump-dom failed";
  EXPECT_NE(index.find("data-ready=\"1\""), std::string::npos) << "the table's script ran";
  for (const char* id : {"1_0", "1_1", "2_0"})
    EXPECT_NE(index.find(std::string("episodes/") + id + "/index.html\">" + id + "</a>"), std::string::npos) << id;
  const std::string page = dumpDom(browser, out / "episodes" / "1_0" / "index.html", f.root);
  ASSERT_FALSE(page.empty());
  EXPECT_NE(page.find("Walk past the bed into the dining room."), std::string::npos);
  EXPECT_NE(page.find("type=\"range\""), std::string::npos);
  // The slider's script filled in the step caption; every step image is on the page.
  EXPECT_NE(page.find("step 0 / "), std::string::npos);
  const nlohmann::json e = readJson(out / "episodes" / "1_0" / "episode.json");
  for (const auto& s : e["steps"])
    EXPECT_NE(page.find("src=\"" + s["image"].get<std::string>() + "\""), std::string::npos) << s["image"];
}

}  // namespace
}  // namespace emnav
