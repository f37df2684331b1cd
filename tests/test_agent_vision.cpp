// The view CNN pipeline on three small generated houses (two train, one val_unseen) at tiny
// view sizes: labels against independent renders, pre-training, the feature file, the
// model archive, reuse and bad input.
#include "agent/formats/feature_file.h"
#include "agent/formats/view_images.h"
#include "agent/model/vision_net.h"
#include "agent/vision/vision_dataset.h"
#include "agent/vision/vision_features.h"
#include "agent/vision/vision_pretrain.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "render/panorama.h"
#include "render/renderer.h"
#include "scenes/house_generator.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/graph_builder.h"
#include "support/asset_fixtures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

namespace emnav {
namespace {

namespace fs = std::filesystem;
using agent::ViewSet;

agent::VisionTrainConfig tinyConfig() {
  agent::VisionTrainConfig c;
  c.net.width = 32;
  c.net.height = 24;
  c.net.feature_dim = 16;
  c.epochs = 3;
  c.batch_size = 32;
  c.learning_rate = 3e-3;
  c.views_per_node = 12;
  c.color_jitter = 0;  // three tiny epochs: the loss tests below want the plain signal
  c.threads = 2;       // render threads; torch_threads stays 1 (tests run side by side in CI)
  c.progress = false;
  return c;
}

// Three houses written as `emnav gen-houses` + `emnav gen-tasks` would: DIR/houses.json,
// DIR/house_k/house.glb (+ sidecar), DIR/graphs/house_k_connectivity.json (+ _graph.json).
class VisionFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(testkit::scratchDir("agent_vision"));
    const char* splits[] = {"train", "train", "val_unseen"};
    nlohmann::json index = {{"houses", nlohmann::json::array()}};
    for (int k = 0; k < 3; ++k) {
      scenes::HouseParams p;
      p.seed = scenes::houseSeed(7, k);
      p.plan.min_rooms = p.plan.max_rooms = 5;
      p.render_colors = false;
      const scenes::House h = scenes::generateHouse(p);
      const std::string scan = "house_" + std::to_string(k);
      scenes::writeHouse(h, *dir_ / scan);
      sim::GraphBuilderConfig gc;
      gc.scan = scan;
      gc.spacing = 3.0f;
      const sim::NavGraph g = sim::buildNavGraph(h.scene, gc);
      sim::writeGraph(g, *dir_ / "graphs", sim::makeSidecar(h.scene, gc));
      index["houses"].push_back({{"name", scan}, {"split", splits[k]}, {"dir", scan}});
    }
    testkit::writeText(*dir_ / "houses.json", index.dump());
    houses_ = new std::vector<agent::VisionHouse>(agent::listVisionHouses(*dir_, *dir_ / "graphs"));
    agent::loadScenes(*houses_, 2);
    labels_ = new agent::LabelSpace(agent::labelSpace(*houses_));
    agent::VisionTrainConfig vc;
    vc.net.width = 32;
    vc.net.height = 24;
    vc.progress = false;
    views_ = new ViewSet(agent::renderViewSet(*houses_, *labels_, vc, /*keep_scenes=*/true));
  }
  static void TearDownTestSuite() {
    delete views_;
    delete labels_;
    delete houses_;
    fs::remove_all(*dir_);
    delete dir_;
  }
  // A net pre-trained with cfg from torch seed 1: its features of four views.
  static torch::Tensor pretrainedFeatures(const agent::VisionTrainConfig& cfg) {
    torch::manual_seed(1);
    agent::VisionNet net(cfg.net);
    agent::pretrainVisionNet(net, *views_, cfg);
    torch::NoGradGuard ng;
    return net->features(agent::viewBatch(*views_, {0, 1, 2, 40})).clone();
  }
  static fs::path* dir_;
  static std::vector<agent::VisionHouse>* houses_;
  static agent::LabelSpace* labels_;
  static ViewSet* views_;
};
fs::path* VisionFixture::dir_ = nullptr;
std::vector<agent::VisionHouse>* VisionFixture::houses_ = nullptr;
agent::LabelSpace* VisionFixture::labels_ = nullptr;
ViewSet* VisionFixture::views_ = nullptr;

TEST(VisionLabels, CoarseLogDepthIsTheMeanLogPerCell) {
  render::ImageF d(8, 4, 1, 0.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) d.at(x, y) = x < 4 ? 1.0f : (y < 2 ? float(M_E) : 0.0f);  // 0 = no hit
  d.at(0, 0) = float(M_E * M_E);  // one pixel of the top-left cell at log 2
  const auto g = agent::coarseLogDepth(d, 2, 2);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_NEAR(g[0], 2.0 / 8.0, 1e-5);                   // 7 pixels at log 1 m = 0, one at 2
  EXPECT_NEAR(g[1], 1.0, 1e-5);                         // e metres
  EXPECT_NEAR(g[2], 0.0, 1e-5);                         // 1 metre
  EXPECT_NEAR(g[3], std::log(agent::kFarDepth), 1e-5);  // no hit counts as far
}

TEST_F(VisionFixture, RoomLabelIsTheRegionUnderTheCamera) {
  const ViewSet& vs = *views_;
  ASSERT_EQ(vs.scans.size(), 3u);
  std::size_t with_room = 0;
  for (const auto& n : vs.nodes) {
    const auto& h = (*houses_)[std::size_t(n.house)];
    const sim::NavNode& node = h.graph->node(h.graph->index(n.viewpoint));
    // Independently: the region whose polygon holds the floor point under the camera.
    int expected = -1;
    for (std::size_t r = 0; r < h.scene->regions.size(); ++r)
      if (h.scene->regions[r].contains(node.floorPoint())) expected = int(r);
    if (node.room >= 0) {
      EXPECT_EQ(n.region, node.room);  // the graph's own room wins (door nodes sit on a boundary)
    } else {
      EXPECT_EQ(n.region, expected);
    }
    if (n.region >= 0) {
      ++with_room;
      ASSERT_GE(n.room, 0);
      EXPECT_EQ(vs.labels.room_types[std::size_t(n.room)], h.scene->regions[std::size_t(n.region)].label);
    } else {
      EXPECT_EQ(n.room, -1);
    }
  }
  EXPECT_GT(with_room, vs.nodes.size() / 2);
  // Label names: sorted, and no structure among the categories.
  EXPECT_TRUE(std::is_sorted(vs.labels.room_types.begin(), vs.labels.room_types.end()));
  for (const auto& c : vs.labels.categories) {
    EXPECT_NE(c, "wall");
    EXPECT_NE(c, "floor");
    EXPECT_NE(c, "ceiling");
  }
}

TEST_F(VisionFixture, ViewsAndCategoriesMatchAnIndependentRender) {
  const ViewSet& vs = *views_;
  const std::size_t cats = vs.labels.categories.size();
  ASSERT_GT(cats, 3u);
  render::Intrinsics k;
  k.width = 32;
  k.height = 24;
  std::size_t positives = 0, checked = 0;
  for (std::size_t i = 0; i < vs.nodes.size(); i += 5) {
    const auto& n = vs.nodes[i];
    const auto& h = (*houses_)[std::size_t(n.house)];
    auto r = render::makeRenderer(h.scene, {"embree", 1});
    const auto poses = render::panoramaPoses(h.graph->node(h.graph->index(n.viewpoint)).position);
    for (int v : {0, 13, 18, 30}) {
      render::Frame f;
      r->render(poses[std::size_t(v)], k, {}, f);
      // The stored view is this render (MatterSim order: view 13 is elevation 0, heading 30 deg).
      ASSERT_EQ(0, std::memcmp(vs.image(i, v), f.rgb.data.data(), vs.imageBytes())) << "node " << i << " view " << v;
      std::map<std::string, int> pixels;
      for (int c : f.category.data)
        if (c > 0) ++pixels[h.scene->categories[std::size_t(c)]];
      for (std::size_t c = 0; c < cats; ++c) {
        const int p = pixels.count(vs.labels.categories[c]) ? pixels[vs.labels.categories[c]] : 0;
        const bool expected = p >= 0.01 * 32 * 24;
        EXPECT_EQ(bool(vs.objects[(i * 36 + std::size_t(v)) * cats + c]), expected)
            << vs.labels.categories[c] << " node " << i << " view " << v << " pixels " << p;
        positives += expected;
        ++checked;
      }
      const auto d = agent::coarseLogDepth(f.depth, 3, 4);
      for (std::size_t c = 0; c < 12; ++c) EXPECT_FLOAT_EQ(vs.depth[(i * 36 + std::size_t(v)) * 12 + c], d[c]);
    }
  }
  EXPECT_GT(positives, 0u);
  EXPECT_LT(positives, checked / 2);
}

// Rooms seen: the room types covering >= 5 % of a view's pixels in an independent render's
// region image. Doors let views see other rooms; a camera in a room sees its own room in
// most of its views.
TEST_F(VisionFixture, RoomsSeenAreTheRegionsOfAnIndependentRender) {
  const ViewSet& vs = *views_;
  const std::size_t types = vs.labels.room_types.size();
  ASSERT_EQ(vs.view_rooms.size(), vs.nodes.size() * 36 * types);
  render::Intrinsics k;
  k.width = 32;
  k.height = 24;
  std::size_t other_room_views = 0, own_room_views = 0, in_room_views = 0;
  for (std::size_t i = 0; i < vs.nodes.size(); i += 3) {
    const auto& n = vs.nodes[i];
    const auto& h = (*houses_)[std::size_t(n.house)];
    auto r = render::makeRenderer(h.scene, {"embree", 1});
    const auto poses = render::panoramaPoses(h.graph->node(h.graph->index(n.viewpoint)).position);
    for (int v = 12; v < 24; ++v) {  // the horizon views
      render::Frame f;
      r->render(poses[std::size_t(v)], k, {}, f);
      std::map<std::string, int> pixels;
      for (int reg : f.region.data)
        if (reg >= 0) ++pixels[h.scene->regions[std::size_t(reg)].label];
      bool other = false;
      for (std::size_t t = 0; t < types; ++t) {
        const std::string& label = vs.labels.room_types[t];
        const bool expected = pixels.count(label) && pixels[label] >= 0.05 * 32 * 24;
        const bool stored = vs.view_rooms[(i * 36 + std::size_t(v)) * types + t];
        EXPECT_EQ(stored, expected) << label << " node " << i << " view " << v;
        if (stored && int(t) != n.room) other = true;
      }
      if (n.room >= 0) {
        ++in_room_views;
        own_room_views += vs.view_rooms[(i * 36 + std::size_t(v)) * types + std::size_t(n.room)];
      }
      other_room_views += other;
    }
  }
  EXPECT_GT(other_room_views, 0u);
  EXPECT_GT(own_room_views, in_room_views / 2);
}

TEST_F(VisionFixture, PretrainingLowersTheLossOnTrainHousesOnly) {
  agent::VisionTrainConfig cfg = tinyConfig();
  cfg.net.room_types = labels_->room_types;
  cfg.net.categories = labels_->categories;
  cfg.net.num_room_types = int(labels_->room_types.size());
  cfg.net.num_categories = int(labels_->categories.size());
  cfg.view_room_weight = 1.0;  // off by default; this test checks that the head learns
  cfg.epochs = 5;              // the fixture's few hundred views: enough steps to learn
  torch::manual_seed(1);
  agent::VisionNet net(cfg.net);
  const auto rep = agent::pretrainVisionNet(net, *views_, cfg);
  const auto& e = rep["epochs"];
  ASSERT_EQ(e.size(), 5u);
  EXPECT_LT(e[4]["loss"].get<double>(), 0.8 * e[0]["loss"].get<double>());
  EXPECT_LT(e[4]["depth"].get<double>(), e[0]["depth"].get<double>());
  EXPECT_LT(e[4]["view_rooms"].get<double>(), e[0]["view_rooms"].get<double>());
  // Training views only count train houses' nodes x views_per_node.
  std::size_t train_nodes = 0;
  for (std::size_t i = 0; i < views_->nodes.size(); ++i) train_nodes += views_->isSplit(i, "train");
  EXPECT_EQ(rep["train_nodes"].get<std::size_t>(), train_nodes);
  EXPECT_EQ(e[0]["views"].get<std::size_t>(), train_nodes * 12);
  const auto ev = agent::evaluateVisionNet(net, *views_, "val_unseen");
  EXPECT_EQ(ev["views"].get<std::size_t>(), (views_->nodes.size() - train_nodes) * 36);
  EXPECT_NEAR(ev["room"]["chance"].get<double>(), 1.0 / double(labels_->room_types.size()), 1e-12);
  // The rule "the true camera room alone" finds the own room in most views but misses the rooms
  // seen through doors, so its recall is high but below 1.
  const double own_recall = ev["view_rooms"]["true_camera_room"]["recall"].get<double>();
  EXPECT_GT(own_recall, 0.4);
  EXPECT_LT(own_recall, 1.0);
  EXPECT_GT(ev["view_rooms"]["positives_per_view"].get<double>(), 1.0);
  // The depth head learns something general after three epochs: better than no prediction.
  EXPECT_LT(ev["depth"]["log_mae"].get<double>(), 1.0);
}

// Colour jitter and shifted views are part of pre-training (they change what the net learns)
// and are seeded (the same config trains the same net).
TEST_F(VisionFixture, AugmentationsChangeTrainingRepeatably) {
  agent::VisionTrainConfig cfg = tinyConfig();
  cfg.epochs = 1;
  cfg.net.num_room_types = int(labels_->room_types.size());
  cfg.net.num_categories = int(labels_->categories.size());
  auto train = [&](double jitter, double shift) {
    cfg.color_jitter = jitter;
    cfg.shift_fraction = shift;
    return pretrainedFeatures(cfg);
  };
  const torch::Tensor plain = train(0, 0), jittered = train(0.25, 0), again = train(0.25, 0);
  EXPECT_TRUE(torch::equal(jittered, again));
  EXPECT_GT((jittered - plain).abs().max().item<float>(), 1e-4);
  const torch::Tensor shifted = train(0, 0.1), shifted_again = train(0, 0.1);
  EXPECT_TRUE(torch::equal(shifted, shifted_again));
  EXPECT_GT((shifted - plain).abs().max().item<float>(), 1e-4);
}

// The pre-training rate falls linearly from --lr at the first batch to --lr x --lr-final at the
// last, and the decay is part of what the net learns (the same seed, another net).
TEST_F(VisionFixture, LearningRateDecaysOverThePreTrainingBatches) {
  agent::VisionTrainConfig cfg = tinyConfig();
  cfg.learning_rate = 2e-3;
  EXPECT_DOUBLE_EQ(cfg.learningRateAt(7, 11), 2e-3);  // 1 = constant
  cfg.lr_final_fraction = 0.1;
  EXPECT_DOUBLE_EQ(cfg.learningRateAt(0, 11), 2e-3);
  EXPECT_NEAR(cfg.learningRateAt(5, 11), 2e-3 * 0.55, 1e-15);
  EXPECT_NEAR(cfg.learningRateAt(10, 11), 2e-4, 1e-15);
  cfg.epochs = 2;
  cfg.net.num_room_types = int(labels_->room_types.size());
  cfg.net.num_categories = int(labels_->categories.size());
  auto train = [&](double final_fraction) {
    cfg.lr_final_fraction = final_fraction;
    return pretrainedFeatures(cfg);
  };
  const torch::Tensor constant = train(1.0), decayed = train(0.05), again = train(0.05);
  EXPECT_TRUE(torch::equal(decayed, again));
  EXPECT_GT((decayed - constant).abs().max().item<float>(), 1e-4);
}

TEST_F(VisionFixture, BuildFeaturesWritesEveryViewpointAndReuses) {
  const fs::path out = *dir_ / "features";
  const agent::VisionTrainConfig cfg = tinyConfig();
  const auto r = agent::buildFeatures(*dir_, *dir_ / "graphs", out, cfg);
  EXPECT_FALSE(r.reused);
  EXPECT_EQ(r.features, out / "features.bin");
  ASSERT_TRUE(fs::exists(out / "vision_report.json"));
  auto ff = agent::FeatureFile::open(r.features);
  ASSERT_EQ(ff->size(), views_->nodes.size());
  EXPECT_EQ(ff->dim(), 16);
  EXPECT_EQ(fs::file_size(r.features) % 4, 0u);
  // The model round-trips: features recomputed from the loaded archive equal the file's.
  agent::VisionNet net = agent::loadVisionNet(r.model);
  EXPECT_EQ(net->config().room_types, labels_->room_types);
  for (std::size_t i : {std::size_t(0), views_->nodes.size() - 1}) {
    torch::NoGradGuard no_grad;
    const auto& n = views_->nodes[i];
    const float* row = ff->find(views_->scans[std::size_t(n.house)], n.viewpoint);
    ASSERT_NE(row, nullptr);
    std::vector<std::size_t> ids;
    for (int v = 0; v < 36; ++v) ids.push_back(i * 36 + std::size_t(v));
    const torch::Tensor f = net->features(agent::viewBatch(*views_, ids)).contiguous();
    ASSERT_EQ(f.numel(), 36 * 16);
    const torch::Tensor stored = torch::from_blob(const_cast<float*>(row), {36, 16}).clone();
    EXPECT_LT((f - stored).abs().max().item<float>(), 1e-5f);
    EXPECT_GT(stored.abs().sum().item<float>(), 0.0f);
    // Views differ from one another (not a constant feature).
    EXPECT_GT((stored[0] - stored[18]).abs().sum().item<float>(), 0.0f);
  }
  // Save / load / save again: identical features.
  const fs::path again = *dir_ / "again.pt";
  agent::saveVisionNet(net, again);
  agent::VisionNet net2 = agent::loadVisionNet(again);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor x = agent::viewBatch(*views_, {0, 1, 2, 40});
    EXPECT_TRUE(torch::equal(net->features(x), net2->features(x)));
  }

  // Second call: same inputs and config -> reused, nothing rewritten.
  const auto t = fs::last_write_time(r.features);
  const auto r2 = agent::buildFeatures(*dir_, *dir_ / "graphs", out, cfg);
  EXPECT_TRUE(r2.reused);
  EXPECT_EQ(fs::last_write_time(r2.features), t);
  EXPECT_EQ(r2.report["viewpoints"], r.report["viewpoints"]);
  // Another seed is another result; with the view images for --finetune-vision.
  agent::VisionTrainConfig other = cfg;
  other.seed = 2;
  other.epochs = 1;
  const auto r3 = agent::buildFeatures(*dir_, *dir_ / "graphs", out, other, /*save_images=*/true);
  EXPECT_FALSE(r3.reused);
  ASSERT_EQ(r3.images, out / "views.bin");
  auto vi = agent::ViewImages::open(r3.images);
  ASSERT_EQ(vi->size(), views_->nodes.size());
  EXPECT_EQ(vi->width(), 32);
  EXPECT_EQ(vi->height(), 24);
  const std::size_t last = views_->nodes.size() - 1;
  const auto bytes = vi->views(views_->scans[std::size_t(views_->nodes[last].house)], views_->nodes[last].viewpoint);
  EXPECT_EQ(0, std::memcmp(bytes.get(), views_->image(last, 0), 36 * views_->imageBytes()));
  EXPECT_FALSE(agent::buildFeatures(*dir_, *dir_ / "graphs", out, other).reused);  // images not asked: other config
}

// `emnav features --vision`: a trained CNN applied to a houses folder of its own (here
// house_2 alone, in split test): no training, and the house's features are the original run's.
TEST_F(VisionFixture, AppliedModelGivesTheOriginalRunsFeaturesOfAHouse) {
  const fs::path src = *dir_ / "features_src", foreign = *dir_ / "foreign";
  const auto original = agent::buildFeatures(*dir_, *dir_ / "graphs", src, tinyConfig());
  fs::create_directories(foreign);
  const nlohmann::json house = {{"name", "house_2"}, {"split", "test"}, {"dir", (*dir_ / "house_2").string()}};
  testkit::writeText(foreign / "houses.json", nlohmann::json{{"houses", nlohmann::json::array({house})}}.dump());
  agent::VisionTrainConfig other = tinyConfig();
  other.net.width = 64, other.net.feature_dim = 8, other.epochs = 0;  // the model's own settings win
  const fs::path out = foreign / "features";
  const auto r = agent::applyVisionModel(foreign, *dir_ / "graphs", original.model, out, other);
  EXPECT_FALSE(r.reused);
  EXPECT_FALSE(fs::exists(out / "vision.pt"));
  auto a = agent::FeatureFile::open(original.features), b = agent::FeatureFile::open(r.features);
  ASSERT_EQ(b->dim(), 16);
  std::size_t house_2 = 0;
  for (const auto& n : views_->nodes) house_2 += views_->scans[std::size_t(n.house)] == "house_2";
  ASSERT_GT(house_2, 0u);
  ASSERT_EQ(b->size(), house_2);
  float max_diff = 0;
  for (const auto& [scan, vp] : b->index()) {
    EXPECT_EQ(scan, "house_2");
    const float *x = a->find(scan, vp), *y = b->find(scan, vp);
    ASSERT_NE(x, nullptr) << vp;
    for (int k = 0; k < 36 * 16; ++k) max_diff = std::max(max_diff, std::fabs(x[k] - y[k]));
  }
  std::printf("applied CNN: max |feature difference| %.3g over %zu viewpoints\n", max_diff, house_2);
  EXPECT_EQ(max_diff, 0.0f);
  // Which CNN made them: recorded in the file's header and the report.
  const std::string hash = agent::fileHash(original.model);
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(b->extra()["vision"]["fnv1a64"], hash);
  EXPECT_EQ(b->extra()["vision"]["file"], fs::absolute(original.model).lexically_normal().string());
  EXPECT_EQ(r.report["vision"]["fnv1a64"], hash);
  EXPECT_EQ(r.report["views"]["test"], house_2 * 36);
  EXPECT_TRUE(agent::applyVisionModel(foreign, *dir_ / "graphs", original.model, out, other).reused);
  // A missing model: named, nothing written.
  const fs::path out2 = foreign / "features2";
  try {
    agent::applyVisionModel(foreign, *dir_ / "graphs", foreign / "nope.pt", out2, other);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.pt"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out2));
  // The command line: the same features; a missing model is one line, exit 1.
  const std::string args = "features --no-progress --houses '" + foreign.string() + "' --graphs '" +
                           (*dir_ / "graphs").string() + "' --out '" + out2.string() + "' --vision ";
  auto bad = testkit::runEmnav(args + "'" + (foreign / "nope.pt").string() + "'", foreign / "cli");
  EXPECT_EQ(bad.code, 1) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_NE(bad.err.find("nope.pt"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out2));
  auto ok = testkit::runEmnav(args + "'" + original.model.string() + "'", foreign / "cli");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find(hash), std::string::npos) << ok.out;
  const auto cli = agent::FeatureFile::open(out2 / "features.bin");
  ASSERT_EQ(cli->size(), b->size());
  EXPECT_EQ(0, std::memcmp(cli->find("house_2", b->index()[0].second), b->find("house_2", b->index()[0].second),
                           36 * 16 * sizeof(float)));
  EXPECT_EQ(readJson(out2 / "config.json")["options"]["vision_model"]["fnv1a64"], hash);
}

TEST_F(VisionFixture, BadInputNamesTheFile) {
  const fs::path empty = testkit::scratchDir("agent_vision_empty");
  try {
    agent::buildFeatures(empty, *dir_ / "graphs", empty / "out", tinyConfig());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((empty / "houses.json").string()), std::string::npos) << e.what();
  }
  // A graph folder without house_1's file.
  const fs::path graphs = empty / "graphs";
  fs::create_directories(graphs);
  for (const char* f : {"house_0_connectivity.json", "house_2_connectivity.json"})
    fs::copy_file(*dir_ / "graphs" / f, graphs / f);
  try {
    agent::buildFeatures(*dir_, graphs, empty / "out", tinyConfig());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("house_1_connectivity.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(empty / "out"));
  // A corrupt model file.
  testkit::writeText(empty / "bad.pt", "not a model");
  try {
    agent::loadVisionNet(empty / "bad.pt");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pt"), std::string::npos) << e.what();
  }
  fs::remove_all(empty);
}

TEST(VisionCli, BadInputExitsOneWithOneLine) {
  const fs::path d = testkit::scratchDir("agent_vision_cli");
  const auto r = testkit::runEmnav("features --houses '" + (d / "nope").string() + "' --graphs '" + (d / "g").string() +
                                       "' --out '" + (d / "out").string() + "' --no-progress",
                                   d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("houses.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto u = testkit::runEmnav("features --houses x", d);
  EXPECT_EQ(u.code, 2);
  const auto h = testkit::runEmnav("features --help", d);
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--views-per-node"), std::string::npos);
  EXPECT_NE(h.out.find("64"), std::string::npos);  // defaults shown
  fs::remove_all(d);
}

}  // namespace
}  // namespace emnav
