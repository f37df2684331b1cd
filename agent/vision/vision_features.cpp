#include "agent/vision/vision_features.h"

#include "agent/formats/feature_file.h"
#include "agent/formats/view_images.h"
#include "agent/model/vision_net.h"
#include "agent/vision/vision_dataset.h"
#include "agent/vision/vision_pretrain.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>

namespace emnav::agent {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What the outputs depend on: the config (less threads and the progress bar, which change
// nothing but speed), houses.json and every graph file used (connectivity + sidecar).
nlohmann::json fingerprint(const fs::path& houses_dir, const std::vector<VisionHouse>& houses,
                           const VisionTrainConfig& cfg, bool save_images) {
  nlohmann::json config = toJson(cfg);
  config.erase("threads");
  config.erase("torch_threads");
  config.erase("progress");
  nlohmann::json graphs = nlohmann::json::object();
  std::error_code ec;
  for (const auto& h : houses) {
    graphs[h.scan]["connectivity"] = fileHash(h.connectivity);
    const fs::path sidecar = h.connectivity.parent_path() / (h.scan + "_graph.json");
    if (fs::exists(sidecar, ec)) graphs[h.scan]["sidecar"] = fileHash(sidecar);
  }
  return {{"version", 1},
          {"config", config},
          {"save_images", save_images},
          {"houses_json", fileHash(houses_dir / "houses.json")},
          {"graphs", graphs}};
}

// Features of every view, in the view set's order: [nodes * 36 * feature_dim]; the heads'
// outputs of the views of `split`'s nodes go to `held_out` (one pass for both).
std::vector<float> computeFeatures(VisionNet& net, const ViewSet& vs, const std::string& split, VisionOutput& held_out,
                                   bool progress) {
  torch::NoGradGuard no_grad;
  net->eval();
  const int dim = net->config().feature_dim;
  const std::size_t total = vs.nodes.size() * 36;
  std::vector<float> out(total * std::size_t(dim));
  std::vector<torch::Tensor> room, objects, depth, seen;
  constexpr std::size_t kBatch = 36 * 8;
  Progress bar("features", vs.nodes.size(), progress && isatty(2));
  // Batches never span two houses, so that a house's batches (and its features, to the bit)
  // are the same whatever houses come before it (applyVisionModel on other folders).
  for (std::size_t lo = 0, house_end = 0; lo < total; lo = std::min(house_end, lo + kBatch)) {
    if (lo == house_end)
      while (house_end < total && vs.nodes[house_end / 36].house == vs.nodes[lo / 36].house) house_end += 36;
    std::vector<std::size_t> ids;
    std::vector<std::int64_t> keep;
    for (std::size_t i = lo; i < std::min(house_end, lo + kBatch); ++i) {
      if (vs.isSplit(i / 36, split)) keep.push_back(std::int64_t(ids.size()));
      ids.push_back(i);
    }
    const VisionOutput o = net->forward(viewBatch(vs, ids));
    const torch::Tensor f = o.features.contiguous();
    std::memcpy(out.data() + lo * std::size_t(dim), f.data_ptr<float>(), ids.size() * std::size_t(dim) * sizeof(float));
    if (!keep.empty()) {
      const auto idx = torch::tensor(keep, torch::kLong);
      room.push_back(o.room_logits.index_select(0, idx));
      objects.push_back(o.object_logits.index_select(0, idx));
      depth.push_back(o.depth.index_select(0, idx));
      seen.push_back(o.view_room_logits.index_select(0, idx));
    }
    bar.tick(ids.size() / 36);
  }
  if (!room.empty()) {
    held_out.room_logits = torch::cat(room);
    held_out.object_logits = torch::cat(objects);
    held_out.depth = torch::cat(depth);
    held_out.view_room_logits = torch::cat(seen);
  }
  return out;
}

// A previous complete result with the same fingerprint in OUT, if any.
bool reuse(const fs::path& out_dir, const nlohmann::json& fp, bool with_model, bool save_images,
           FeatureBuildResult& result) {
  std::error_code ec;
  const fs::path report_path = out_dir / "vision_report.json";
  if (!fs::exists(report_path, ec) || !fs::exists(out_dir / "features.bin", ec) ||
      (with_model && !fs::exists(out_dir / "vision.pt", ec)) || (save_images && !fs::exists(out_dir / "views.bin", ec)))
    return false;
  try {
    nlohmann::json old = readJson(report_path);
    if (!old.contains("fingerprint") || old["fingerprint"] != fp) return false;
    result.report = std::move(old);
    result.reused = true;
    return true;
  } catch (const Error&) {
    return false;  // an unreadable report is rebuilt like a stale one
  }
}

// Writes OUT atomically: features.bin (+ views.bin), vision.pt when `net` is given, and the
// report, completed here with the counts and file names.
void writeOutputs(const fs::path& out_dir, const ViewSet& vs, const std::vector<float>& features, int dim,
                  const nlohmann::json& extra, VisionNet* net, bool save_images, nlohmann::json& report) {
  std::vector<std::pair<std::string, std::string>> keys;
  keys.reserve(vs.nodes.size());
  for (const auto& n : vs.nodes) keys.emplace_back(vs.scans[std::size_t(n.house)], n.viewpoint);
  std::size_t views_per_split[3] = {0, 0, 0};
  for (std::size_t i = 0; i < vs.nodes.size(); ++i)
    views_per_split[vs.isSplit(i, "train") ? 0 : vs.isSplit(i, "val_unseen") ? 1 : 2] += 36;
  report["viewpoints"] = vs.nodes.size();
  report["views"] = {{"train", views_per_split[0]}, {"val_unseen", views_per_split[1]}, {"test", views_per_split[2]}};
  report["files"] = {{"features", "features.bin"}};
  if (net) report["files"]["model"] = "vision.pt";
  if (save_images) report["files"]["images"] = "views.bin";

  AtomicPath out(out_dir);
  fs::create_directories(out.tmp());
  writeFeatureFile(out.tmp() / "features.bin", dim, keys, features, extra);
  if (net) saveVisionNet(*net, out.tmp() / "vision.pt");
  if (save_images) writeViewImages(out.tmp() / "views.bin", vs.width, vs.height, keys, vs.rgb, extra);
  writeJsonAtomic(out.tmp() / "vision_report.json", report);
  out.commit();
}

// What decides an applied CNN's input besides its own config (field of view, label
// thresholds): the settings it was trained with, from the vision_report.json beside it.
VisionTrainConfig appliedConfig(const fs::path& model, const VisionNetConfig& net, const VisionTrainConfig& cfg_in) {
  VisionTrainConfig cfg = cfg_in;
  cfg.net = net;
  std::error_code ec;
  const fs::path report = model.parent_path() / "vision_report.json";
  if (!fs::is_regular_file(report, ec)) return cfg;
  const nlohmann::json j = readJson(report);
  if (!j.contains("config")) return cfg;
  const VisionTrainConfig trained = visionTrainConfigFromJson(j["config"], report.string() + ": config");
  cfg.vfov_degrees = trained.vfov_degrees;
  cfg.object_min_fraction = trained.object_min_fraction;
  cfg.room_view_min_fraction = trained.room_view_min_fraction;
  return cfg;
}

}  // namespace

FeatureBuildResult buildFeatures(const fs::path& houses_dir, const fs::path& graphs_dir, const fs::path& out_dir,
                                 const VisionTrainConfig& cfg_in, bool save_images) {
  const auto t_start = Clock::now();
  FeatureBuildResult result;
  result.model = out_dir / "vision.pt";
  result.features = out_dir / "features.bin";
  if (save_images) result.images = out_dir / "views.bin";

  std::vector<VisionHouse> houses = listVisionHouses(houses_dir, graphs_dir);
  const nlohmann::json fp = fingerprint(houses_dir, houses, cfg_in, save_images);
  if (reuse(out_dir, fp, /*with_model=*/true, save_images, result)) return result;

  VisionTrainConfig cfg = cfg_in;
  torch::set_num_threads(cfg.torch_threads);
  const auto t_load = Clock::now();
  loadScenes(houses, cfg.threads);
  const double load_s = since(t_load);
  const LabelSpace labels = labelSpace(houses);
  cfg.net.room_types = labels.room_types;
  cfg.net.categories = labels.categories;
  cfg.net.num_room_types = int(labels.room_types.size());
  cfg.net.num_categories = int(labels.categories.size());

  const auto t_render = Clock::now();
  const ViewSet vs = renderViewSet(houses, labels, cfg);
  const double render_s = since(t_render);

  torch::manual_seed(cfg.seed);
  VisionNet net(cfg.net);
  const nlohmann::json training = pretrainVisionNet(net, vs, cfg);
  const auto t_feat = Clock::now();
  VisionOutput held_out;
  const std::vector<float> features = computeFeatures(net, vs, "val_unseen", held_out, cfg.progress);
  const double feat_s = since(t_feat);
  if (!(cfg.view_room_weight > 0)) held_out.view_room_logits = torch::Tensor();  // an untrained head
  const auto t_eval = Clock::now();
  nlohmann::json eval = {{"val_unseen", held_out.room_logits.defined()
                                            ? evaluateVisionOutputs(vs, "val_unseen", held_out)
                                            : nlohmann::json{{"split", "val_unseen"}, {"views", 0}}}};
  const double eval_s = since(t_eval);

  const nlohmann::json extra = {{"producer", "emnav features"},
                                {"cnn", toJson(cfg.net)},
                                {"vfov_degrees", cfg.vfov_degrees},
                                {"model", "vision.pt"},
                                {"trained_on", "train split houses only"}};
  nlohmann::json report;
  report["fingerprint"] = fp;
  report["config"] = toJson(cfg);
  report["houses"] = houses.size();
  report["pretraining"] = training;
  report["evaluation"] = eval;
  report["seconds"] = {{"load_scenes", load_s}, {"render", render_s}, {"pretrain", training["seconds"]},
                       {"evaluate", eval_s},    {"features", feat_s}, {"total", since(t_start)}};
  writeOutputs(out_dir, vs, features, cfg.net.feature_dim, extra, &net, save_images, report);
  result.report = std::move(report);
  return result;
}

FeatureBuildResult applyVisionModel(const fs::path& houses_dir, const fs::path& graphs_dir,
                                    const fs::path& vision_model, const fs::path& out_dir,
                                    const VisionTrainConfig& cfg_in, bool save_images) {
  const auto t_start = Clock::now();
  const fs::path model = fs::absolute(vision_model).lexically_normal();
  FeatureBuildResult result;
  result.model = model;
  result.features = out_dir / "features.bin";
  if (save_images) result.images = out_dir / "views.bin";

  std::vector<VisionHouse> houses = listVisionHouses(houses_dir, graphs_dir);
  VisionNet net = loadVisionNet(model);  // throws naming the file
  const VisionTrainConfig cfg = appliedConfig(model, net->config(), cfg_in);
  const nlohmann::json vision = {{"file", model.string()}, {"fnv1a64", fileHash(model)}};
  nlohmann::json fp = fingerprint(houses_dir, houses, cfg, save_images);
  fp["vision"] = vision;
  if (reuse(out_dir, fp, /*with_model=*/false, save_images, result)) return result;

  torch::set_num_threads(cfg.torch_threads);
  const auto t_load = Clock::now();
  loadScenes(houses, cfg.threads);
  const double load_s = since(t_load);
  // The CNN's own label space: labels only matter for held-out metrics, none here.
  const LabelSpace labels{cfg.net.room_types, cfg.net.categories};
  const auto t_render = Clock::now();
  const ViewSet vs = renderViewSet(houses, labels, cfg);
  const double render_s = since(t_render);
  const auto t_feat = Clock::now();
  VisionOutput unused;
  const std::vector<float> features = computeFeatures(net, vs, /*split=*/"", unused, cfg.progress);
  const double feat_s = since(t_feat);

  const nlohmann::json extra = {{"producer", "emnav features --vision"},
                                {"cnn", toJson(cfg.net)},
                                {"vfov_degrees", cfg.vfov_degrees},
                                {"vision", vision}};
  nlohmann::json report;
  report["fingerprint"] = fp;
  report["config"] = toJson(cfg);
  report["vision"] = vision;
  report["houses"] = houses.size();
  report["pretraining"] = nullptr;  // none: the model is applied as trained
  report["seconds"] = {{"load_scenes", load_s}, {"render", render_s}, {"features", feat_s}, {"total", since(t_start)}};
  writeOutputs(out_dir, vs, features, cfg.net.feature_dim, extra, nullptr, save_images, report);
  result.report = std::move(report);
  return result;
}

}  // namespace emnav::agent
