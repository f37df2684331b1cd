// Plain configuration of the view CNN and of its pre-training (no torch: tools/ reads it).
#pragma once

#include "agent/formats/lr_schedule.h"
#include "assets/core/config_fields.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace emnav::agent {

struct VisionNetConfig {
  int width = 64, height = 48;  // input view size (pixels); views are rendered at this size
  int feature_dim = 128;        // what the agent sees per view (plus 4 orientation values)
  int num_room_types = 0;       // pre-training heads; room_types / categories name them
  int num_categories = 0;
  int depth_rows = 3, depth_cols = 4;  // coarse depth grid
  std::vector<std::string> room_types, categories;
};

struct VisionTrainConfig {
  VisionNetConfig net;
  // 15 epochs with colour jitter 0.25, against 6 without, on 48 train houses: val_unseen room
  // accuracy per view 0.314 -> 0.427, object F1 0.20 -> 0.39, depth log MAE 0.46 -> 0.32
  // (15 epochs without jitter: 0.351, 0.27, 0.42).
  int epochs = 15;
  int batch_size = 64;
  double learning_rate = 2e-3;
  // Adam's rate falls linearly over the run to this fraction of learning_rate (1 = constant),
  // so that the last epochs settle instead of swinging at the starting rate.
  double lr_final_fraction = 1.0;
  // The rate of pre-training batch `step` of `steps` (lr_schedule.h).
  double learningRateAt(std::int64_t step, std::int64_t steps) const {
    return linearDecay(learning_rate, lr_final_fraction, step, steps - 1);
  }
  double vfov_degrees = 60;  // of each of the 36 views (MatterSim's default)
  std::uint64_t seed = 1;
  int threads = 2;  // render threads (houses in parallel)
  // Torch (OpenMP) threads. 1 by default: libgomp spin-waits at every barrier, so when the 2
  // cores are shared with other work 2 threads ran an epoch in 24-64 s against 9.3 s for 1
  // (24 houses, measured). On an idle machine, or with OMP_WAIT_POLICY=passive, 2 can pay.
  int torch_threads = 1;
  bool progress = true;
  // Pre-training sees this many of each train node's 36 views per epoch (fresh random ones
  // every epoch); 36 = all. Features are always computed for all 36.
  int views_per_node = 8;
  // ... but at most this many views an epoch (0: no bound), drawn at random from those, so that
  // pre-training costs the same on larger houses: the homes generator's 60 train houses have
  // 1.8x the classic's viewpoints (4951 against 2689) and took 166 s against 91. The classic
  // demo's 21,512 views an epoch are under the bound, and its pre-training is as it was.
  int max_views_per_epoch = 24000;
  // Colour augmentation: each pre-training view's brightness and each of its channels are
  // scaled by a random factor in [1 - j, 1 + j], so that the net cannot tell rooms apart by a
  // house's palette alone (palettes are drawn per house, so they do not carry over to unseen
  // houses). 0 = off. 0.5 recognised unseen rooms better (per node 0.644 against 0.488) but
  // the agent trained on those features did worse (docs/results/agent-notebook.md "Tuning, round 4").
  double color_jitter = 0.25;
  // Geometric augmentation beside the mirror image every other view gets: each view moved by up
  // to this fraction of its width and height (vision_pretrain.cpp shiftViews). 0 = off.
  double shift_fraction = 0.0;
  double object_min_fraction = 0.01;     // a category is "visible" from this share of the pixels
  double room_view_min_fraction = 0.05;  // a room type is "seen" from this share of the pixels
  // Pre-training loss mix. view_room: the room types a view sees (vision_dataset.h). Off by
  // default: at weight 1 on 60 houses the agent's val_seen NDH progress rose (best 4.45 m
  // against 3.80) but val_unseen did not (best 2.88 and 2.83 m over two seeds, against 3.10
  // and 2.60), nor did val_unseen VLN SR (0.325 / 0.353 against 0.381 / 0.347).
  double depth_weight = 1.0, object_weight = 1.0, room_weight = 1.0, view_room_weight = 0.0;
};

// The fields of each config, once (config_fields.h): JSON key, and the `emnav features` flag
// where it has one.
template <class V>
void visitFields(V& v, VisionNetConfig& c) {
  v("width", c.width, Flag("--width", "view width (pixels)").range(16, 1024));
  v("height", c.height, Flag("--height", "view height (pixels)").range(16, 1024));
  v("feature_dim", c.feature_dim, Flag("--feature-dim", "feature size per view").positive());
  v("num_room_types", c.num_room_types, Flag::jsonOnly().nonNegative());
  v("num_categories", c.num_categories, Flag::jsonOnly().nonNegative());
  v("depth_rows", c.depth_rows, Flag::jsonOnly().positive());
  v("depth_cols", c.depth_cols, Flag::jsonOnly().positive());
  v("room_types", c.room_types);
  v("categories", c.categories);
}

template <class V>
void visitFields(V& v, VisionTrainConfig& c) {
  v.object("net", c.net);
  v("epochs", c.epochs, Flag("--epochs", "pre-training epochs").nonNegative());
  v("views_per_node", c.views_per_node,
    Flag("--views-per-node", "random views of each train node per epoch (36 = all)").range(1, 36));
  v("max_views_per_epoch", c.max_views_per_epoch,
    Flag("--max-views-per-epoch", "at most this many of those views per epoch, drawn at random (0 = all)")
        .nonNegative());
  v("color_jitter", c.color_jitter,
    Flag("--color-jitter", "pre-training colour augmentation: brightness and channel gains in [1-J, 1+J] (0 = off)")
        .range(0.0, 0.95));
  v("shift_fraction", c.shift_fraction,
    Flag("--shift", "pre-training geometric augmentation: views moved by up to this fraction of their size (0 = off)")
        .range(0.0, 0.25));
  v("view_room_weight", c.view_room_weight,
    Flag("--view-room-weight",
         "pre-training weight of the room types each view sees, through doors too (0 = off; "
         "docs/results/agent-notebook.md)")
        .nonNegative());
  v("batch_size", c.batch_size, Flag("--batch-size", "pre-training minibatch").positive());
  v("learning_rate", c.learning_rate, Flag("--lr", "Adam learning rate").positive());
  v("lr_final_fraction", c.lr_final_fraction,
    Flag("--lr-final", "learning rate at the last batch, as a fraction of --lr (1 = constant)").range(1e-6, 1.0));
  v("seed", c.seed, Flag("--seed", "random seed (initialisation, sampling)"));
  v("threads", c.threads, Flag("--threads", "render threads (houses in parallel)").positive());
  v("torch_threads", c.torch_threads,
    Flag("--torch-threads",
         "CNN threads; 1 is fastest when the cores are shared (OpenMP spin-waits), 2 can pay on "
         "an idle machine or with OMP_WAIT_POLICY=passive")
        .positive());
  v("vfov_degrees", c.vfov_degrees, Flag::jsonOnly().above(1.0).below(179.0));
  v("progress", c.progress);
  v("object_min_fraction", c.object_min_fraction, Flag::jsonOnly().above(0.0).below(1.0));
  v("room_view_min_fraction", c.room_view_min_fraction, Flag::jsonOnly().above(0.0).below(1.0));
  v("depth_weight", c.depth_weight, Flag::jsonOnly().nonNegative());
  v("object_weight", c.object_weight, Flag::jsonOnly().nonNegative());
  v("room_weight", c.room_weight, Flag::jsonOnly().nonNegative());
}

nlohmann::json toJson(const VisionNetConfig& c);
nlohmann::json toJson(const VisionTrainConfig& c);
// Missing keys keep defaults; unknown keys or bad values throw emnav::Error naming `where`.
VisionNetConfig visionNetConfigFromJson(const nlohmann::json& j, const std::string& where);
VisionTrainConfig visionTrainConfigFromJson(const nlohmann::json& j, const std::string& where);
// The net's reader by type, for VisionTrainConfig's field list (JsonReader::object).
inline void fromJson(const nlohmann::json& j, const std::string& where, VisionNetConfig& c) {
  c = visionNetConfigFromJson(j, where);
}

}  // namespace emnav::agent
