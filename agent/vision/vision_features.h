// From houses to the agent's view features (`emnav features`, and a stage of `emnav demo`):
// render the 36 views of every nav-graph viewpoint, pre-train the view CNN on the *train*
// houses only (room type of the camera's region, object categories visible in the view,
// coarse depth; all from the renderer), then write one feature row per (scan, viewpoint)
// for every house to a FeatureFile (feature_file.h). Plain header: tools/ includes it.
#pragma once

#include "agent/formats/vision_config.h"
#include "assets/core/file_hash.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace emnav::agent {

struct FeatureBuildResult {
  std::filesystem::path model;     // OUT/vision.pt (vision_net.h archive)
  std::filesystem::path features;  // OUT/features.bin (feature_file.h)
  std::filesystem::path images;    // OUT/views.bin (view_images.h) when save_images, else empty
  nlohmann::json report;           // also OUT/vision_report.json: losses, accuracies on train
                                   // and held-out views, timings, counts
  bool reused = false;             // OUT already held outputs made with the same inputs/config
};

// houses_dir: `emnav gen-houses` output (houses.json gives splits); graphs_dir: a folder of
// <scan>_connectivity.json (e.g. `emnav gen-tasks`' OUT/graphs). OUT is written atomically;
// when it already holds a complete result for the same houses, graphs and config it is reused.
// Throws emnav::Error naming the file on bad input.
FeatureBuildResult buildFeatures(const std::filesystem::path& houses_dir, const std::filesystem::path& graphs_dir,
                                 const std::filesystem::path& out_dir, const VisionTrainConfig& cfg,
                                 bool save_images = false);

// `emnav features --vision FILE`: the view CNN a previous buildFeatures trained (its
// vision.pt), applied unchanged to the houses of houses_dir, whatever their splits: no
// pre-training, so the agent trained on that run's features reads these as it read its own. A
// house's rows equal those the original run wrote for the same house (same renders, same
// weights). View size, feature size and label spaces come from the archive; the field of view
// and label thresholds from the vision_report.json beside it when there is one, else from cfg.
// OUT/features.bin's header ("extra": "vision") and OUT/vision_report.json ("vision") record
// the model's absolute path and its FNV-1a 64 hash; OUT holds no vision.pt (result.model is
// the model applied). Reused, written and checked as buildFeatures.
FeatureBuildResult applyVisionModel(const std::filesystem::path& houses_dir, const std::filesystem::path& graphs_dir,
                                    const std::filesystem::path& vision_model, const std::filesystem::path& out_dir,
                                    const VisionTrainConfig& cfg, bool save_images = false);

// How features name the CNN that made them (training_run.cpp checks it against the run's CNN).
using emnav::fileHash;

}  // namespace emnav::agent
