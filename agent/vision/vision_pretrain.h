// Pre-training of the view CNN on the rendered views of the *train* houses only (room type:
// softmax cross-entropy; visible object categories: multi-label BCE; coarse log depth: L1),
// and its evaluation on held-out houses next to trivial baselines.
#pragma once

#include "agent/formats/vision_config.h"
#include "agent/model/vision_net.h"
#include "agent/vision/vision_dataset.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace emnav::agent {

// Adam, shuffled minibatches (seeded), random horizontal flips (the depth grid flips with
// the image); the object BCE weighs positives by sqrt((1 - p) / p) of each category's train
// prevalence p (clamped to [1, 10]), as most categories are absent from most views. Each
// epoch sees cfg.views_per_node random views of every train node, at most
// cfg.max_views_per_epoch of them. Sets torch's thread count to cfg.torch_threads. Never reads a view of a non-train
// house (throws emnav::Error when there is no train house). Returns {"epochs": [{"epoch", "loss", "room", "objects",
// "depth", "views", "seconds"}], "train_nodes", "train_views_per_epoch", "seconds"}; the net
// is left in eval mode.
nlohmann::json pretrainVisionNet(VisionNet& net, const ViewSet& views, const VisionTrainConfig& cfg);

// Metrics of the net on every view of the nodes of `split` (e.g. "val_unseen"), next to
// baselines computed from the train split's labels: room-type accuracy (per view, and per
// node with the 36 views' logits averaged) vs. chance (1 / types) and the train majority
// class; object-category micro precision / recall / F1 at 0.5 vs. predicting every category
// and the train-majority rule; depth: mean absolute log-depth error vs. the train mean of each
// (elevation, cell). {"views": 0} when the split has no node.
nlohmann::json evaluateVisionNet(VisionNet& net, const ViewSet& views, const std::string& split, int batch_size = 256);
// The same metrics from outputs already computed (heads of every view of the split's nodes,
// in node then view order): buildFeatures runs the net once for features and evaluation.
nlohmann::json evaluateVisionOutputs(const ViewSet& views, const std::string& split, const VisionOutput& outputs);

// Views (node * 36 + view) to float NCHW input; `flip` mirrors the listed ones (same length).
torch::Tensor viewBatch(const ViewSet& views, const std::vector<std::size_t>& ids, const std::vector<bool>& flip = {});

}  // namespace emnav::agent
