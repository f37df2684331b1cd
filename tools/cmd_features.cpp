// `emnav features`: render the 36 views of every nav-graph viewpoint, pre-train the view CNN
// on the train houses and write the agent's view features (agent/vision/vision_features.h); with
// --vision, apply a CNN trained before to other houses instead.
#include "agent/formats/feature_export.h"
#include "agent/formats/feature_file.h"
#include "agent/vision/vision_features.h"
#include "assets/core/error.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/config_flags.h"

#include <cstdio>
#include <filesystem>

namespace emnav::tools {
namespace {

struct FeaturesOptions {
  std::string houses, graphs, out, vision;
  std::string export_format, features;  // --export: convert a feature file instead
  int pad_to = 0;
  agent::VisionTrainConfig cfg;
  bool save_images = false;
  bool no_progress = false;
};

double num(const nlohmann::json& j, const char* a, const char* b = nullptr, const char* c = nullptr) {
  const nlohmann::json* p = &j;
  for (const char* k : {a, b, c}) {
    if (!k) break;
    if (!p->is_object() || !p->contains(k)) return 0.0;
    p = &p->at(k);
  }
  return p->is_number() ? p->get<double>() : 0.0;
}

void printSummary(const agent::FeatureBuildResult& r) {
  const nlohmann::json& rep = r.report;
  std::printf("%s: %d houses, %d viewpoints x 36 views\n", r.reused ? "reused" : "built", int(num(rep, "houses")),
              int(num(rep, "viewpoints")));
  if (rep.contains("pretraining") && rep["pretraining"].contains("epochs"))
    for (const auto& e : rep["pretraining"]["epochs"])
      std::printf("  epoch %d: loss %.4f (room %.4f, objects %.4f, depth %.4f, rooms seen %.4f) %.1f s\n",
                  e["epoch"].get<int>(), e["loss"].get<double>(), e["room"].get<double>(), e["objects"].get<double>(),
                  e["depth"].get<double>(), e.value("view_rooms", 0.0), e["seconds"].get<double>());
  const nlohmann::json& v =
      rep.contains("evaluation") ? rep["evaluation"].value("val_unseen", nlohmann::json()) : nlohmann::json();
  if (num(v, "views") > 0) {
    std::printf("held-out val_unseen (%d views):\n", int(num(v, "views")));
    std::printf("  room type accuracy %.3f per view, %.3f per node (chance %.3f, train majority %.3f)\n",
                num(v, "room", "accuracy"), num(v, "room", "node_accuracy"), num(v, "room", "chance"),
                num(v, "room", "majority"));
    std::printf("  object categories micro F1 %.3f (P %.3f R %.3f; all categories %.3f, train majority %.3f)\n",
                num(v, "objects", "model", "f1"), num(v, "objects", "model", "precision"),
                num(v, "objects", "model", "recall"), num(v, "objects", "all_categories", "f1"),
                num(v, "objects", "train_majority", "f1"));
    if (v.contains("view_rooms") && !v["view_rooms"].empty())
      std::printf("  room types seen micro F1 %.3f (P %.3f R %.3f; the true camera room alone %.3f)\n",
                  num(v, "view_rooms", "model", "f1"), num(v, "view_rooms", "model", "precision"),
                  num(v, "view_rooms", "model", "recall"), num(v, "view_rooms", "true_camera_room", "f1"));
    std::printf("  depth log MAE %.3f (train mean per elevation and cell %.3f)\n", num(v, "depth", "log_mae"),
                num(v, "depth", "train_mean_log_mae"));
  } else if (rep.contains("vision")) {
    std::printf("applied %s (fnv1a64 %s): no pre-training, no held-out evaluation\n",
                rep["vision"].value("file", "").c_str(), rep["vision"].value("fnv1a64", "").c_str());
  } else {
    std::printf("no val_unseen house: no held-out evaluation\n");
  }
  if (!r.reused && rep.contains("vision"))
    std::printf("time: load %.1f s, render %.1f s, features %.1f s, total %.1f s\n", num(rep, "seconds", "load_scenes"),
                num(rep, "seconds", "render"), num(rep, "seconds", "features"), num(rep, "seconds", "total"));
  else if (!r.reused)
    std::printf("time: load %.1f s, render %.1f s, pre-train %.1f s, evaluate %.1f s, features %.1f s, total %.1f s\n",
                num(rep, "seconds", "load_scenes"), num(rep, "seconds", "render"), num(rep, "seconds", "pretrain"),
                num(rep, "seconds", "evaluate"), num(rep, "seconds", "features"), num(rep, "seconds", "total"));
  std::printf("features: %s\nmodel:    %s\n", r.features.string().c_str(), r.model.string().c_str());
  if (!r.images.empty()) std::printf("images:   %s\n", r.images.string().c_str());
}

void runFeatures(FeaturesOptions o) {
  o.cfg.threads = resolveThreads(o.cfg.threads);
  o.cfg.progress = !o.no_progress;
  // Same checks as a config file gets (names the option family on bad values).
  o.cfg = agent::visionTrainConfigFromJson(agent::toJson(o.cfg), "emnav features options");
  const agent::FeatureBuildResult r =
      o.vision.empty() ? agent::buildFeatures(o.houses, o.graphs, o.out, o.cfg, o.save_images)
                       : agent::applyVisionModel(o.houses, o.graphs, o.vision, o.out, o.cfg, o.save_images);
  nlohmann::json opts = {{"houses", o.houses},
                         {"graphs", o.graphs},
                         {"out", o.out},
                         {"vision_model", o.vision.empty() ? nlohmann::json(nullptr) : r.report["vision"]},
                         {"save_images", o.save_images},
                         {"vision", agent::toJson(o.cfg)}};
  writeConfig(o.out, "features", opts);
  printSummary(r);
  std::printf("report:   %s\n", (std::filesystem::path(o.out) / "vision_report.json").string().c_str());
}

// --export: a feature file in a layout other VLN code reads (agent/formats/feature_export.h).
void runExport(const FeaturesOptions& o) {
  const auto features = agent::FeatureFile::open(o.features);
  const agent::ExportSummary s =
      agent::exportFeatures(*features, agent::parseFeatureExport(o.export_format), o.out, o.pad_to);
  std::printf("wrote %s: %zu viewpoints x 36 views x %d floats (%s), %.1f MB\n", o.out.c_str(), s.viewpoints, s.dim,
              o.export_format.c_str(), double(s.bytes) / 1e6);
}

}  // namespace

void addFeaturesCommand(CLI::App& app) {
  auto o = std::make_shared<FeaturesOptions>();
  CLI::App* cmd =
      app.add_subcommand("features",
                         "Render the 36 views of every viewpoint, pre-train the view CNN on the train houses "
                         "(room type, visible objects, coarse depth; optionally the room types each view sees) and "
                         "write OUT/features.bin, OUT/vision.pt, "
                         "OUT/vision_report.json (reused when inputs and options are unchanged)");
  auto* houses = cmd->add_option("--houses", o->houses, "`emnav gen-houses` output (houses.json with the splits)");
  auto* graphs =
      cmd->add_option("--graphs", o->graphs, "folder of <scan>_connectivity.json (e.g. `emnav gen-tasks` OUT/graphs)");
  cmd->add_option("--out", o->out, "output folder (replaced); with --export, the file written")->required();
  addFlags(*cmd, o->cfg);
  cmd->add_option("--vision", o->vision,
                  "apply this trained CNN (a previous run's OUT/vision.pt) to the houses instead of pre-training "
                  "one: no vision.pt written, its path and hash recorded; view size and features from the model");
  cmd->add_flag("--save-images", o->save_images, "also write the views as OUT/views.bin (for --finetune-vision)");
  cmd->add_flag("--no-progress", o->no_progress, "no progress bars");
  auto* exp = cmd->add_option("--export", o->export_format,
                              "instead: convert --features into r2r-tsv (MatterSim's precompute_img_features.py "
                              "TSV) or hdf5 (a [36, D] dataset per {scan}_{viewpoint}), written to --out")
                  ->check(CLI::IsMember(agent::featureExportNames()));
  auto* from = cmd->add_option("--features", o->features, "--export: the feature file (OUT/features.bin)");
  cmd->add_option("--pad-to", o->pad_to, "--export: zero-pad each view's vector to this width (e.g. 2048; 0 = D)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  exp->needs(from)->excludes(houses)->excludes(graphs);
  from->needs(exp);
  cmd->callback([o, exp] {
    if (exp->count() > 0) return runExport(*o);
    if (o->houses.empty() || o->graphs.empty()) throw CLI::RequiredError("--houses and --graphs (or --export)");
    runFeatures(*o);
  });
}

}  // namespace emnav::tools
