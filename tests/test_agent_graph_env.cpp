// The real environment adapter on a hand-built nav graph, and the feature file format:
// candidates in MatterSim order, the teacher follows the reference path, rewards are the
// analytic distance reductions, orientations are relative to the heading.
#include "agent/formats/feature_file.h"
#include "agent/train/graph_environment.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tests/support/nav_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

using namespace emnav;
using namespace emnav::agent;
namespace fs = std::filesystem;

namespace {

constexpr int kD = 3;
float featureValue(int node, int view, int i) { return float(node * 1000 + view * 10 + i); }

struct Fixture {
  fs::path dir = fs::temp_directory_path() / ("emnav_graph_env_" + std::to_string(::getpid()));
  std::shared_ptr<GraphTaskSet> set = std::make_shared<GraphTaskSet>();
  Fixture() {
    fs::create_directories(dir);
    std::vector<std::pair<std::string, std::string>> keys;
    std::vector<float> data;
    for (int n = 0; n < 4; ++n) {
      keys.emplace_back("house0", std::string(1, char('A' + n)));
      for (int v = 0; v < kNumViews; ++v)
        for (int i = 0; i < kD; ++i) data.push_back(featureValue(n, v, i));
    }
    writeFeatureFile(dir / "features.bin", kD, keys, data, {{"cnn", "test"}});
    set->features = FeatureFile::open(dir / "features.bin");
    set->graphs["house0"] = emnav::test::plusGraph();
    sim::Task vln;
    vln.kind = sim::TaskKind::kVLN;
    vln.id = "1_0", vln.scan = "house0", vln.start = "A", vln.heading = 0;
    vln.instruction = "Walk forward, then turn right.";
    vln.path = {"A", "B", "D"};
    vln.goal_region = {"D"};
    sim::Task ndh = vln;
    ndh.kind = sim::TaskKind::kNDH;
    ndh.id = "7", ndh.start = "D", ndh.heading = float(M_PI / 2);
    ndh.instruction = "<TAR> bed <NAV> where now ? <ORA> go left";
    ndh.path = {"D", "B", "C"};
    ndh.goal_region = {"C"};
    set->tasks = {vln, ndh};
  }
  ~Fixture() { fs::remove_all(dir); }
};

}  // namespace

TEST(AgentGraphEnv, FeatureFileRoundTripAndNumpyLayout) {
  Fixture f;
  const auto& ff = *f.set->features;
  EXPECT_EQ(ff.dim(), kD);
  EXPECT_EQ(ff.size(), 4u);
  EXPECT_EQ(ff.extra().at("cnn"), "test");
  const float* c = ff.find("house0", "C");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c[5 * kD + 2], featureValue(2, 5, 2));
  EXPECT_EQ(ff.find("house0", "Z"), nullptr);
  EXPECT_THROW(ff.views("house1", "A"), Error);
  // What numpy does: 8-byte length, JSON, data at a 64-aligned offset.
  const std::string bytes = readFile(f.dir / "features.bin");
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  auto h = nlohmann::json::parse(bytes.substr(8, n));
  const std::size_t offset = h.at("offset");
  EXPECT_EQ(offset % 64, 0u);
  EXPECT_EQ(h.at("shape"), nlohmann::json({4, 36, kD}));
  EXPECT_EQ(bytes.size(), offset + 4 * 36 * kD * 4);
  float v = 0;
  std::memcpy(&v, bytes.data() + offset + ((3 * 36 + 7) * kD + 1) * 4, 4);
  EXPECT_EQ(v, featureValue(3, 7, 1));
  // Damaged files are refused with the file's name.
  writeFileAtomic(f.dir / "short.bin", bytes.substr(0, bytes.size() - 4));
  try {
    FeatureFile::open(f.dir / "short.bin");
    FAIL() << "truncated file accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("short.bin"), std::string::npos);
  }
}

TEST(AgentGraphEnv, VlnEpisodeCandidatesTeacherRewards) {
  Fixture f;
  GraphEnvironment env(f.set);
  Episode e;
  e.key = 0;
  auto o = env.reset(e);
  const int F = kD + 4;
  EXPECT_EQ(o.feature_dim, F);
  ASSERT_EQ(o.num_candidates, 2);  // stop, B
  EXPECT_EQ(o.teacher_action, 1);
  EXPECT_EQ(o.viewpoint, "A");
  // View 15 (horizon, heading 90 deg) at heading 0: relative heading +90 deg.
  const float* v15 = o.views.get() + 15 * F;
  EXPECT_EQ(v15[0], featureValue(0, 15, 0));
  EXPECT_NEAR(v15[kD], 1.0f, 1e-6);      // sin
  EXPECT_NEAR(v15[kD + 1], 0.0f, 1e-6);  // cos
  // View 3 (looking down 30 deg): elevation -30 deg.
  EXPECT_NEAR(o.views.get()[3 * F + kD + 2], -0.5f, 1e-6);

  auto r = env.step(1);  // A -> B: 4 m -> 2 m from D
  EXPECT_FALSE(r.done);
  EXPECT_NEAR(r.reward, 2.0f, 1e-5);
  o = r.observation;
  ASSERT_EQ(o.num_candidates, 4);  // stop, C (ahead), D (right), A (behind)
  EXPECT_EQ(o.teacher_action, 2);
  const float* d = o.candidates.data() + 2 * F;
  EXPECT_EQ(d[0], featureValue(1, 15, 0));  // the view towards D (heading 90 deg)
  EXPECT_NEAR(d[kD], 1.0f, 1e-6);
  const float* a = o.candidates.data() + 3 * F;
  EXPECT_EQ(a[0], featureValue(1, 18, 0));  // behind: heading 180 deg = view 18
  EXPECT_NEAR(a[kD + 1], -1.0f, 1e-6);

  r = env.step(2);  // B -> D
  EXPECT_NEAR(r.reward, 2.0f, 1e-5);
  EXPECT_EQ(r.observation.teacher_action, 0);  // at the end of the path: stop
  EXPECT_NEAR(r.observation.heading, float(M_PI / 2), 1e-6);
  r = env.step(0);
  EXPECT_TRUE(r.done);
  EXPECT_EQ(r.reward, 1.0f);
  EXPECT_EQ(env.visited(), (std::vector<int>{0, 1, 3}));
  EXPECT_THROW(env.step(7), Error);
}

TEST(AgentGraphEnv, OffPathTeacherAndNdhRegionReward) {
  Fixture f;
  f.set->success_distance = 1.0;
  GraphEnvironment env(f.set);
  Episode e;
  e.key = 1;  // NDH: D -> C, goal region {C}
  auto o = env.reset(e);
  ASSERT_EQ(o.num_candidates, 2);
  auto r = env.step(1);               // D -> B
  EXPECT_NEAR(r.reward, 2.0f, 1e-5);  // geodesic 4 m -> 2 m
  // At B heading west (from D): C is to the right, A to the left; teacher goes to C.
  o = r.observation;
  int to_c = -1, to_a = -1;
  for (int k = 1; k < o.num_candidates; ++k) {
    const float* c = o.candidates.data() + k * (kD + 4);
    if (c[0] == featureValue(1, 12, 0)) to_c = k;  // heading 0 = view 12
    if (c[0] == featureValue(1, 18, 0)) to_a = k;
  }
  ASSERT_GE(to_c, 1);
  ASSERT_GE(to_a, 1);
  EXPECT_EQ(o.teacher_action, to_c);
  r = env.step(to_a);  // wander off the path to A
  EXPECT_NEAR(r.reward, -2.0f, 1e-5);
  EXPECT_EQ(r.observation.teacher_action, 1);  // back to B, the shortest way to C
  r = env.step(0);                             // stop 4 m from the region: no bonus
  EXPECT_EQ(r.reward, 0.0f);
}

// --ndh-reward location: the reward and the stop bonus follow the reference path's end (B)
// instead of the goal room (C); walking on into the room is then a loss.
TEST(AgentGraphEnv, NdhRewardByLocationFollowsThePathsEnd) {
  for (const bool location : {false, true}) {
    Fixture f;
    f.set->success_distance = 1.0;
    f.set->ndh_reward_location = location;
    f.set->tasks[1].path = {"D", "B"};  // the supervision stops short of the goal room {C}
    GraphEnvironment env(f.set);
    Episode e;
    e.key = 1;
    env.reset(e);
    auto r = env.step(1);  // D -> B: 4 -> 2 m from C, 2 -> 0 m from B
    EXPECT_NEAR(r.reward, 2.0f, 1e-5);
    int to_c = -1;
    for (int k = 1; k < r.observation.num_candidates; ++k)
      if (r.observation.candidates[std::size_t(k * (kD + 4))] == featureValue(1, 12, 0)) to_c = k;
    ASSERT_GE(to_c, 1);
    r = env.step(to_c);  // B -> C
    EXPECT_NEAR(r.reward, location ? -2.0f : 2.0f, 1e-5) << location;
    r = env.step(0);  // stop at C: in the room, 2 m from B
    EXPECT_EQ(r.reward, location ? 0.0f : 1.0f) << location;
  }
  // The VLN episode is unchanged by the NDH setting.
  Fixture f;
  f.set->ndh_reward_location = true;
  GraphEnvironment env(f.set);
  Episode e;
  e.key = 0;
  env.reset(e);
  EXPECT_NEAR(env.step(1).reward, 2.0f, 1e-5);
}

TEST(AgentGraphEnv, EpisodesFromTasks) {
  Fixture f;
  Vocabulary vocab({"walk", "forward", "<TAR>", "bed", "go"});
  auto eps = episodesFromTasks(f.set->tasks, vocab, {{"house0", 3}}, 4);
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].task, Task::kVln);
  EXPECT_EQ(eps[1].task, Task::kNdh);
  EXPECT_EQ(eps[0].house, 3);
  EXPECT_EQ(eps[0].tokens,
            (std::vector<int>{vocab.id("walk"), vocab.id("forward"), Vocabulary::kUnk, Vocabulary::kUnk}));
  EXPECT_EQ(eps[1].tokens[0], vocab.id("<TAR>"));
  EXPECT_EQ(eps[1].tokens[1], vocab.id("bed"));
  EXPECT_THROW(episodesFromTasks(f.set->tasks, vocab, {{"other", 0}}, 0), Error);
}
