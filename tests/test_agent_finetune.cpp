// --finetune-vision: the view-image file (round trip, numpy layout, damaged files), the
// environment's images and candidate views, and the model that owns the CNN: the features it
// uses are VisionNet::features of the views' images, a training step moves the CNN's
// parameters, checkpoints carry them; without the flag the model has no CNN at all.
#include "agent/formats/feature_file.h"
#include "agent/formats/tensor_file.h"
#include "agent/formats/view_images.h"
#include "agent/model/batch.h"
#include "agent/model/model.h"
#include "agent/model/vision_net.h"
#include "agent/train/actor.h"
#include "agent/train/checkpoint.h"
#include "agent/train/graph_environment.h"
#include "agent/train/learner.h"
#include "agent/train/trainer.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tests/support/nav_fixtures.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>

using namespace emnav;
using namespace emnav::agent;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 24, kH = 16, kD = 8;  // tiny views and CNN feature
constexpr std::size_t kViewBytes = std::size_t(kH) * kW * 3;

std::uint8_t pixel(int node, int view, std::size_t i) { return std::uint8_t((node * 97 + view * 31 + i * 7) % 251); }

sim::Task task(const std::string& id, sim::TaskKind kind, const std::string& start, float heading,
               std::vector<std::string> path, const std::string& text) {
  sim::Task t;
  t.kind = kind, t.id = id, t.scan = "house0", t.start = start, t.heading = heading;
  t.instruction = text;
  t.path = std::move(path);
  t.goal_region = {t.path.back()};
  return t;
}

struct Fixture {
  fs::path dir = fs::temp_directory_path() / ("emnav_finetune_" + std::to_string(::getpid()));
  std::shared_ptr<GraphTaskSet> set = std::make_shared<GraphTaskSet>();
  std::vector<ViewpointKey> keys;
  std::vector<std::uint8_t> image_data;
  fs::path vision_path = dir / "vision.pt";
  Vocabulary vocab;
  std::vector<Episode> episodes;

  Fixture() {
    fs::create_directories(dir);
    std::vector<float> features;
    for (int n = 0; n < 4; ++n) {
      keys.emplace_back("house0", std::string(1, char('A' + n)));
      for (int v = 0; v < kNumViews; ++v) {
        for (int i = 0; i < kD; ++i) features.push_back(float(n * 1000 + v * 10 + i));
        for (std::size_t i = 0; i < kViewBytes; ++i) image_data.push_back(pixel(n, v, i));
      }
    }
    writeFeatureFile(dir / "features.bin", kD, keys, features);
    writeViewImages(dir / "views.bin", kW, kH, keys, image_data, {{"renderer", "test"}});
    set->features = FeatureFile::open(dir / "features.bin");
    set->images = ViewImages::open(dir / "views.bin");
    set->graphs["house0"] = emnav::test::plusGraph();
    using K = sim::TaskKind;
    set->tasks = {task("1_0", K::kVLN, "A", 0, {"A", "B", "D"}, "walk forward then turn right"),
                  task("2_0", K::kVLN, "C", float(M_PI), {"C", "B", "A"}, "walk forward twice"),
                  task("3", K::kNDH, "D", float(M_PI / 2), {"D", "B", "C"}, "<NAV> where ? <ORA> go left"),
                  task("4", K::kNDH, "A", 0, {"A", "B", "C"}, "<NAV> where ? <ORA> straight on")};
    std::vector<std::vector<std::string>> texts;
    for (const auto& t : set->tasks) texts.push_back(tokenize(t.instruction));
    vocab = Vocabulary::build(texts, 1);
    episodes = episodesFromTasks(set->tasks, vocab, {{"house0", 0}}, 0);

    VisionNetConfig vc;
    vc.width = kW, vc.height = kH, vc.feature_dim = kD, vc.num_room_types = 2, vc.num_categories = 3;
    torch::manual_seed(5);
    VisionNet net(vc);
    saveVisionNet(net, vision_path);
  }
  ~Fixture() { fs::remove_all(dir); }

  ModelConfig model(bool finetune) const {
    ModelConfig c;
    c.vocab_size = vocab.size();
    c.feature_dim = kD + 4;
    c.embedding_dim = 16, c.encoder_hidden = 16, c.decoder_hidden = 32, c.attention_dim = 16;
    c.finetune_vision = finetune;
    if (finetune) c.vision_model = vision_path.string();
    return c;
  }
  TrainConfig train(bool finetune) const {
    TrainConfig c;
    c.model = model(finetune);
    c.learner.learning_rate = 1e-2;
    c.batch_size = 4;
    c.max_steps = 5;
    c.seed = 3;
    c.threads = 1;
    return c;
  }
  Trainer::EnvFactory factory() const {
    auto s = std::shared_ptr<const GraphTaskSet>(set);
    return [s] { return std::make_unique<GraphEnvironment>(s); };
  }
};

std::map<std::string, std::vector<float>> byName(const Trainer& t) {
  std::map<std::string, std::vector<float>> m;
  for (auto& [k, v] : t.parameters()) m[k] = v;
  return m;
}

void expectErrorNaming(const std::function<void()>& f, const std::string& name, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << what << ": accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << what << ": " << e.what();
  }
}

}  // namespace

TEST(AgentFinetune, ViewImagesRoundTripAndNumpyLayout) {
  Fixture f;
  const auto& vi = *f.set->images;
  EXPECT_EQ(vi.width(), kW);
  EXPECT_EQ(vi.height(), kH);
  ASSERT_EQ(vi.size(), 4u);
  EXPECT_EQ(vi.index(), f.keys);
  for (int n = 0; n < 4; ++n) {
    auto p = vi.views("house0", f.keys[n].second);
    EXPECT_EQ(std::memcmp(p.get(), f.image_data.data() + n * kNumViews * kViewBytes, kNumViews * kViewBytes), 0);
  }
  // The views outlive the ViewImages handle (they share the mapping).
  auto c = f.set->images->views("house0", "C");
  f.set->images.reset();
  EXPECT_EQ(c.get()[(7 * kH + 3) * kW * 3 + 5 * 3 + 2], pixel(2, 7, (3 * kW + 5) * 3 + 2));

  // What numpy does: 8-byte length, JSON, uint8 [N, 36, H, W, 3] at a 64-aligned offset.
  const std::string bytes = readFile(f.dir / "views.bin");
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  auto h = nlohmann::json::parse(bytes.substr(8, n));
  EXPECT_EQ(h.at("format"), "emnav-view-images");
  EXPECT_EQ(h.at("dtype"), "uint8");
  EXPECT_EQ(h.at("shape"), nlohmann::json({4, 36, kH, kW, 3}));
  EXPECT_EQ(h.at("index"), nlohmann::json::parse(R"([["house0","A"],["house0","B"],["house0","C"],["house0","D"]])"));
  EXPECT_EQ(h.at("extra").at("renderer"), "test");
  const std::size_t offset = h.at("offset");
  EXPECT_EQ(offset % 64, 0u);
  EXPECT_EQ(bytes.size(), offset + 4 * kNumViews * kViewBytes);
  // x[3, 20, 9, 11, 1] in C order.
  const std::size_t at = offset + (((std::size_t(3) * 36 + 20) * kH + 9) * kW + 11) * 3 + 1;
  EXPECT_EQ(std::uint8_t(bytes[at]), pixel(3, 20, (9 * kW + 11) * 3 + 1));
  EXPECT_EQ(bytes.substr(offset), std::string(f.image_data.begin(), f.image_data.end()));
}

TEST(AgentFinetune, BadViewImageFilesThrowNamingTheFile) {
  Fixture f;
  const std::string bytes = readFile(f.dir / "views.bin");
  writeFileAtomic(f.dir / "short.bin", bytes.substr(0, bytes.size() - 1));
  expectErrorNaming([&] { ViewImages::open(f.dir / "short.bin"); }, "short.bin", "truncated");
  writeFileAtomic(f.dir / "tiny.bin", "abc");
  expectErrorNaming([&] { ViewImages::open(f.dir / "tiny.bin"); }, "tiny.bin", "too short");
  std::string garbage = bytes;
  garbage[8] = '#';  // the JSON header no longer parses
  writeFileAtomic(f.dir / "garbage.bin", garbage);
  expectErrorNaming([&] { ViewImages::open(f.dir / "garbage.bin"); }, "garbage.bin", "bad header");
  expectErrorNaming([&] { ViewImages::open(f.dir / "features.bin"); }, "features.bin", "a feature file");
  expectErrorNaming([&] { FeatureFile::open(f.dir / "views.bin"); }, "views.bin", "view images as features");
  expectErrorNaming([&] { ViewImages::open(f.dir / "missing.bin"); }, "missing.bin", "missing");
  // Right container, wrong shape (4 channels).
  std::vector<std::uint8_t> rgba(kNumViews * kH * kW * 4);
  writeTensorFile(f.dir / "rgba.bin", "emnav-view-images", "uint8", {1, 36, std::size_t(kH), std::size_t(kW), 4},
                  {{"s", "v"}}, rgba.data(), rgba.size(), nlohmann::json::object());
  expectErrorNaming([&] { ViewImages::open(f.dir / "rgba.bin"); }, "rgba.bin", "4 channels");
  // Writer refuses data that does not match the keys; reader names the file for absent keys.
  expectErrorNaming([&] { writeViewImages(f.dir / "w.bin", kW, kH, f.keys, std::vector<std::uint8_t>(10)); }, "w.bin",
                    "wrong data size");
  EXPECT_FALSE(fs::exists(f.dir / "w.bin"));
  expectErrorNaming([&] { f.set->images->views("house0", "Z"); }, "views.bin", "absent viewpoint");
}

TEST(AgentFinetune, EnvironmentCarriesImagesAndCandidateViews) {
  Fixture f;
  GraphEnvironment env(f.set);
  auto o = env.reset(f.episodes[2]);  // NDH from D facing east (+x): B lies behind, west
  EXPECT_EQ(o.viewpoint, "D");
  EXPECT_EQ(o.images.get(), f.set->images->views("house0", "D").get());
  EXPECT_EQ(o.image_width, kW);
  EXPECT_EQ(o.image_height, kH);
  ASSERT_EQ(o.num_candidates, 2);
  ASSERT_EQ(o.candidate_views.size(), 2u);
  // Stop: the view ahead at the horizon (heading 90 deg = view 12 + 3); B lies west (270 deg).
  EXPECT_EQ(o.candidate_views[0], 15);
  EXPECT_EQ(o.candidate_views[1], 21);
  const int F = kD + 4;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < kD; ++i)
      EXPECT_EQ(o.candidates[k * F + i], o.views.get()[o.candidate_views[k] * F + i]) << k << " " << i;
  // Without images nothing is attached.
  auto plain = std::make_shared<GraphTaskSet>(*f.set);
  plain->images.reset();
  GraphEnvironment env2(plain);
  auto o2 = env2.reset(f.episodes[2]);
  EXPECT_EQ(o2.images, nullptr);
  EXPECT_EQ(o2.candidate_views, o.candidate_views);
}

TEST(AgentFinetune, CollateSendsEachViewpointOnce) {
  Fixture f;
  GraphEnvironment e1(f.set), e2(f.set), e3(f.set);
  auto a = e1.reset(f.episodes[0]), b = e2.reset(f.episodes[3]), d = e3.reset(f.episodes[2]);  // A, A, D
  auto batch = collateObservations({&a, nullptr, &b, &d}, kD + 4, true);
  ASSERT_EQ(batch.images.sizes().vec(), std::vector<int64_t>({2, 36, kH, kW, 3}));
  EXPECT_EQ(batch.images.dtype(), torch::kUInt8);
  EXPECT_TRUE(torch::equal(batch.image_rows, torch::tensor({0, 2, 0, 1}, torch::kLong)));
  auto bytes = f.set->images->views("house0", "D");
  EXPECT_EQ(std::memcmp(batch.images[1].data_ptr<std::uint8_t>(), bytes.get(), kNumViews * kViewBytes), 0);
  EXPECT_EQ(batch.candidate_views[1][0].item<int64_t>(), -1);
  EXPECT_EQ(batch.candidate_views[3][1].item<int64_t>(), 21);
  // The cached path does not touch images; the finetune path refuses observations without them.
  EXPECT_FALSE(collateObservations({&a}, kD + 4).images.defined());
  a.images.reset();
  EXPECT_THROW(collateObservations({&a}, kD + 4, true), std::invalid_argument);
}

TEST(AgentFinetune, ModelUsesTheCnnFeaturesOfEachView) {
  Fixture f;
  torch::manual_seed(1);
  RcmModel model(f.model(true));
  model->eval();
  auto reference = loadVisionNet(f.vision_path);
  GraphEnvironment e1(f.set), e2(f.set);
  auto a = e1.reset(f.episodes[0]), d = e2.reset(f.episodes[2]);
  auto batch = collateObservations({&d, &a, nullptr}, kD + 4, true);
  torch::NoGradGuard no_grad;
  auto in = model->viewInputs(batch);
  const int64_t K = batch.candidates.size(1);
  ASSERT_EQ(in.views.sizes().vec(), std::vector<int64_t>({3, 36, kD + 4}));
  ASSERT_EQ(in.candidates.sizes().vec(), std::vector<int64_t>({3, K, kD + 4}));
  const Observation* obs[2] = {&d, &a};
  for (int b = 0; b < 2; ++b) {
    auto bytes = torch::from_blob(const_cast<std::uint8_t*>(obs[b]->images.get()), {36, kH, kW, 3}, torch::kUInt8);
    auto expected = reference->features(VisionNetImpl::toInput(bytes));  // [36, D]
    EXPECT_GT(expected.abs().sum().item<double>(), 0) << "degenerate CNN output";
    // Each view separately, as the CNN would see it alone.
    for (int v : {0, 13, 35}) {
      auto one = reference->features(VisionNetImpl::toInput(bytes.narrow(0, v, 1)))[0];
      EXPECT_TRUE(torch::allclose(in.views[b][v].narrow(0, 0, kD), one, 1e-5, 1e-6)) << b << " view " << v;
    }
    EXPECT_TRUE(torch::allclose(in.views[b].narrow(1, 0, kD), expected, 1e-5, 1e-6));
    // Orientation values stay the environment's.
    EXPECT_TRUE(torch::equal(in.views[b].narrow(1, kD, 4), batch.views[b].narrow(1, kD, 4)));
    for (int k = 0; k < obs[b]->num_candidates; ++k) {
      EXPECT_TRUE(
          torch::allclose(in.candidates[b][k].narrow(0, 0, kD), expected[obs[b]->candidate_views[k]], 1e-5, 1e-6));
      EXPECT_TRUE(torch::equal(in.candidates[b][k].narrow(0, kD, 4), batch.candidates[b][k].narrow(0, kD, 4)));
    }
    for (int64_t k = obs[b]->num_candidates; k < K; ++k)  // padding stays zero
      EXPECT_EQ(in.candidates[b][k].abs().sum().item<float>(), 0);
  }
  // The finished sample stays all zeros, as on the cached path.
  EXPECT_EQ(in.views[2].abs().sum().item<float>(), 0);
  EXPECT_EQ(in.candidates[2].abs().sum().item<float>(), 0);
  // The cached path passes the batch through untouched.
  RcmModel cached(f.model(false));
  auto plain = cached->viewInputs(batch);
  EXPECT_TRUE(plain.views.is_same(batch.views));
  EXPECT_TRUE(plain.candidates.is_same(batch.candidates));
}

TEST(AgentFinetune, CnnParametersExistOnlyWithFinetune) {
  Fixture f;
  RcmModel cached(f.model(false));
  for (const auto& p : cached->named_parameters()) EXPECT_NE(p.key().rfind("vision.", 0), 0u) << p.key();
  EXPECT_FALSE(cached->vision());
  RcmModel tuned(f.model(true));
  auto reference = loadVisionNet(f.vision_path);
  auto mine = tuned->named_parameters();
  int n = 0;
  for (const auto& p : reference->named_parameters()) {
    ASSERT_TRUE(mine.contains("vision." + p.key())) << p.key();
    EXPECT_TRUE(torch::equal(mine["vision." + p.key()], p.value())) << p.key();  // the pre-trained weights
    ++n;
  }
  EXPECT_GT(n, 4);
  EXPECT_EQ(int64_t(mine.size()), int64_t(cached->named_parameters().size()) + n);
  // The CNN stays in inference mode even while the policy trains.
  tuned->train();
  EXPECT_TRUE(tuned->is_training());
  EXPECT_FALSE(tuned->vision()->is_training());
  for (const auto& m : tuned->vision()->modules()) EXPECT_FALSE(m->is_training());
}

TEST(AgentFinetune, BadVisionSettingsThrow) {
  Fixture f;
  auto c = f.model(true);
  c.vision_model.clear();
  EXPECT_THROW(RcmModel{c}, Error);
  c.vision_model = (f.dir / "none.pt").string();
  expectErrorNaming([&] { RcmModel m(c); }, "none.pt", "missing vision model");
  c = f.model(true);
  c.feature_dim = kD + 5;
  expectErrorNaming([&] { RcmModel m(c); }, "vision.pt", "feature size mismatch");
  // JSON round trip of the new fields, and the same check when read.
  auto j = toJson(f.model(true));
  EXPECT_EQ(modelConfigFromJson(j, "x").vision_model, f.vision_path.string());
  EXPECT_TRUE(modelConfigFromJson(j, "x").finetune_vision);
  j["vision_model"] = "";
  expectErrorNaming([&] { modelConfigFromJson(j, "run/config.json"); }, "run/config.json", "no vision model");
}

TEST(AgentFinetune, TrainingMovesTheCnnParameters) {
  Fixture f;
  Trainer tuned(f.train(true), f.episodes, f.factory());
  const auto before = byName(tuned);
  ASSERT_TRUE(before.count("vision.project.weight"));
  auto s = tuned.iterate();
  EXPECT_TRUE(std::isfinite(s.loss));
  const auto after = byName(tuned);
  for (const char* name : {"vision.trunk.0.weight", "vision.trunk.1.weight", "vision.trunk.9.weight",
                           "vision.project.weight", "vision.project.bias"}) {
    ASSERT_TRUE(before.count(name)) << name;
    EXPECT_NE(before.at(name), after.at(name)) << name << " did not move";
  }
  // The pre-training heads are not on the policy's path: no gradient, no update.
  EXPECT_EQ(before.at("vision.room_head.weight"), after.at("vision.room_head.weight"));

  // The learner's loss reaches the CNN's first layer.
  Learner learner(RcmModel(f.model(true)), f.train(true).learner);
  Actor actor(f.model(true), 1);
  std::vector<std::unique_ptr<Environment>> envs;
  std::vector<Environment*> ptrs;
  for (int i = 0; i < 4; ++i) envs.push_back(f.factory()()), ptrs.push_back(envs.back().get());
  auto trajectories = actor.run(ptrs, f.episodes, std::vector<ActMode>(4, ActMode::kTeacher), 5);
  learner.loss(trajectories).backward();
  auto grads = learner.model()->named_parameters();
  ASSERT_TRUE(grads["vision.trunk.0.weight"].grad().defined());
  EXPECT_GT(grads["vision.trunk.0.weight"].grad().abs().sum().item<double>(), 0);

  // With the cached features the same run has no CNN at all.
  Trainer cached(f.train(false), f.episodes, f.factory());
  cached.iterate();
  for (const auto& [k, v] : cached.parameters()) EXPECT_NE(k.rfind("vision.", 0), 0u) << k;
}

TEST(AgentFinetune, CheckpointedBackwardGivesTheFullGraphsGradients) {
  Fixture f;
  auto make = [&](bool checkpoint) {
    torch::manual_seed(11);
    auto lc = f.train(true).learner;
    lc.checkpoint_vision = checkpoint;
    return Learner(RcmModel(f.model(true)), lc);
  };
  Learner full = make(false), stepwise = make(true);
  Actor actor(f.model(true), 2);
  actor.pull(full.model());
  std::vector<std::unique_ptr<Environment>> envs;
  std::vector<Environment*> ptrs;
  for (int i = 0; i < 4; ++i) envs.push_back(f.factory()()), ptrs.push_back(envs.back().get());
  std::vector<ActMode> modes = {ActMode::kTeacher, ActMode::kSample, ActMode::kTeacher, ActMode::kSample};
  auto trajectories = actor.run(ptrs, f.episodes, modes, 5);
  full.optimizer().zero_grad();
  LearnStats a;
  full.loss(trajectories, &a).backward();
  LearnStats b = stepwise.backward(trajectories);
  EXPECT_EQ(a.loss, b.loss);
  auto pa = full.model()->named_parameters(), pb = stepwise.model()->named_parameters();
  int cnn = 0;
  for (const auto& p : pa) {
    const auto& ga = p.value().grad();
    const auto& gb = pb[p.key()].grad();
    ASSERT_EQ(ga.defined(), gb.defined()) << p.key();
    if (!ga.defined()) continue;
    EXPECT_TRUE(torch::allclose(ga, gb, 1e-4, 1e-7)) << p.key() << " max diff " << (ga - gb).abs().max().item<float>();
    if (p.key().rfind("vision.trunk", 0) == 0) cnn += ga.abs().sum().item<double>() > 0;
  }
  EXPECT_GT(cnn, 4);  // the CNN got gradient on both paths
}

TEST(AgentFinetune, CheckpointCarriesTheCnnAndResumesExactly) {
  Fixture f;
  const auto cfg = f.train(true);
  Trainer straight(cfg, f.episodes, f.factory());
  for (int i = 0; i < 3; ++i) straight.iterate();
  {
    Trainer first(cfg, f.episodes, f.factory());
    for (int i = 0; i < 2; ++i) first.iterate();
    first.save(f.dir / "ckpt.pt");
  }
  Trainer resumed(cfg, f.episodes, f.factory());
  resumed.load(f.dir / "ckpt.pt");
  EXPECT_EQ(resumed.iteration(), 2);
  const auto fresh = byName(Trainer(cfg, f.episodes, f.factory()));
  EXPECT_NE(byName(resumed).at("vision.trunk.0.weight"),
            fresh.at("vision.trunk.0.weight"));  // restored, not vision.pt's
  resumed.iterate();
  const auto a = byName(straight), b = byName(resumed);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [k, v] : a) {
    ASSERT_EQ(v.size(), b.at(k).size()) << k;
    for (std::size_t i = 0; i < v.size(); ++i) ASSERT_NEAR(v[i], b.at(k)[i], 1e-6) << k << "[" << i << "]";
  }
  // A finetune model refuses a checkpoint without the CNN.
  Trainer cached(f.train(false), f.episodes, f.factory());
  cached.save(f.dir / "cached.pt");
  expectErrorNaming(
      [&] {
        Trainer t(cfg, f.episodes, f.factory());
        t.loadParameters(f.dir / "cached.pt");
      },
      "cached.pt", "checkpoint without the CNN");
}

// Not a check: ms per training iteration, finetune vs cached, same process and inputs: the
// small preset (CNN feature 128 + 4, 64x48 views) on a 6x6 grid house, 64 shortest-path
// episodes (so a batch sees many distinct viewpoints), half teacher-forced.
// Run: test_agent_finetune --gtest_also_run_disabled_tests --gtest_filter='*Timing*'
//      (EMNAV_TIMING_BATCHES=8,32 to choose the batch sizes)
TEST(AgentFinetune, DISABLED_Timing) {
  const fs::path dir = fs::temp_directory_path() / ("emnav_finetune_timing_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  constexpr int kGrid = 6;
  std::vector<sim::NavNode> nodes(kGrid * kGrid);
  std::vector<std::pair<int, int>> edges;
  std::vector<ViewpointKey> keys;
  for (int i = 0; i < kGrid * kGrid; ++i) {
    nodes[i].id = "n" + std::to_string(i);
    nodes[i].position = sim::Vec3(2.0f * (i % kGrid), 2.0f * (i / kGrid), 1.5f);
    if (i % kGrid + 1 < kGrid) edges.emplace_back(i, i + 1);
    if (i + kGrid < kGrid * kGrid) edges.emplace_back(i, i + kGrid);
    keys.emplace_back("grid", nodes[i].id);
  }
  auto graph = std::make_shared<const sim::NavGraph>("grid", nodes, edges);
  VisionNetConfig vc;  // defaults: 64x48, feature 128
  torch::manual_seed(5);
  VisionNet net(vc);
  saveVisionNet(net, dir / "vision.pt");
  std::mt19937 rng(3);
  std::vector<std::uint8_t> images(keys.size() * kNumViews * vc.height * vc.width * 3);
  for (auto& b : images) b = std::uint8_t(rng());
  std::vector<float> features(keys.size() * kNumViews * vc.feature_dim);
  {
    torch::NoGradGuard no_grad;
    auto bytes =
        torch::from_blob(images.data(), {int64_t(keys.size()) * kNumViews, vc.height, vc.width, 3}, torch::kUInt8);
    auto f = net->features(VisionNetImpl::toInput(bytes)).contiguous();
    std::memcpy(features.data(), f.data_ptr<float>(), features.size() * sizeof(float));
  }
  writeFeatureFile(dir / "features.bin", vc.feature_dim, keys, features);
  writeViewImages(dir / "views.bin", vc.width, vc.height, keys, images);
  auto set = std::make_shared<GraphTaskSet>();
  set->features = FeatureFile::open(dir / "features.bin");
  set->images = ViewImages::open(dir / "views.bin");
  set->graphs["grid"] = graph;
  for (int i = 0; i < 64; ++i) {
    int a = int(rng() % nodes.size()), b = int(rng() % nodes.size());
    if (a == b) b = (b + 7) % int(nodes.size());
    sim::Task t = task(std::to_string(i) + "_0", i % 2 ? sim::TaskKind::kNDH : sim::TaskKind::kVLN, nodes[a].id,
                       float(M_PI / 2) * float(rng() % 4), graph->shortestPath(nodes[a].id, nodes[b].id),
                       "walk ahead and turn then stop near the door");
    t.scan = "grid";
    set->tasks.push_back(t);
  }
  std::vector<std::vector<std::string>> texts = {tokenize(set->tasks[0].instruction)};
  auto vocab = Vocabulary::build(texts, 1);
  auto episodes = episodesFromTasks(set->tasks, vocab, {{"grid", 0}}, 0);
  std::shared_ptr<const GraphTaskSet> cset = set;
  auto factory = [cset] { return std::make_unique<GraphEnvironment>(cset); };

  std::vector<int> batches = {8, 32};
  if (const char* e = std::getenv("EMNAV_TIMING_BATCHES")) {
    batches.clear();
    std::stringstream ss(e);
    for (std::string x; std::getline(ss, x, ',');) batches.push_back(std::stoi(x));
  }
  for (int batch : batches) {
    for (int variant : {0, 1, 2}) {  // cached, finetune, finetune + checkpoint_vision
      const bool finetune = variant > 0;
      TrainConfig cfg;
      cfg.model = ModelConfig::fromPreset("small");
      cfg.model.vocab_size = vocab.size();
      cfg.model.finetune_vision = finetune;
      cfg.learner.checkpoint_vision = variant == 2;
      if (finetune) cfg.model.vision_model = (dir / "vision.pt").string();
      cfg.batch_size = batch;
      cfg.max_steps = 15;
      cfg.threads = 1;
      Trainer t(cfg, episodes, factory);
      t.iterate();  // warm-up
      double actor = 0, learner = 0;
      int steps = 0;
      const int n = 3;
      auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < n; ++i) {
        auto s = t.iterate();
        actor += s.actor_seconds, learner += s.learner_seconds, steps += s.steps;
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / n;
      std::cout << "batch " << batch
                << (variant == 0   ? " cached"
                    : variant == 1 ? " finetune"
                                   : " finetune+checkpoint_vision")
                << ": " << ms << " ms/iter (actor " << 1000 * actor / n << ", learner " << 1000 * learner / n << "), "
                << double(steps) / n << " decisions/iter" << std::endl;
    }
  }
  fs::remove_all(dir);
}
