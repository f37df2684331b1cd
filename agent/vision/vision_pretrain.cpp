#include "agent/vision/vision_pretrain.h"

#include "assets/core/error.h"
#include "assets/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

namespace emnav::agent {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<std::size_t> nodesOf(const ViewSet& vs, const std::string& split) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < vs.nodes.size(); ++i)
    if (vs.isSplit(i, split)) out.push_back(i);
  return out;
}

struct Targets {
  torch::Tensor room;        // [B] long, -1 = no room
  torch::Tensor objects;     // [B, C] float
  torch::Tensor depth;       // [B, cells] float
  torch::Tensor view_rooms;  // [B, T] float
};

Targets targets(const ViewSet& vs, const std::vector<std::size_t>& ids, const std::vector<bool>& flip) {
  const auto b = std::int64_t(ids.size());
  const auto cats = std::int64_t(vs.labels.categories.size());
  const auto cells = std::int64_t(vs.depthCells());
  Targets t;
  t.room = torch::empty({b}, torch::kLong);
  t.objects = torch::zeros({b, std::max<std::int64_t>(1, cats)});
  t.depth = torch::empty({b, cells});
  const auto types = std::int64_t(vs.labels.room_types.size());
  t.view_rooms = torch::zeros({b, std::max<std::int64_t>(1, types)});
  auto seen = t.view_rooms.accessor<float, 2>();
  auto room = t.room.accessor<std::int64_t, 1>();
  auto obj = t.objects.accessor<float, 2>();
  auto dep = t.depth.accessor<float, 2>();
  for (std::int64_t i = 0; i < b; ++i) {
    const std::size_t id = ids[std::size_t(i)];
    room[i] = vs.nodes[id / 36].room;
    for (std::int64_t c = 0; c < cats; ++c) obj[i][c] = vs.objects[id * std::size_t(cats) + std::size_t(c)];
    for (std::int64_t r = 0; r < types; ++r) seen[i][r] = vs.view_rooms[id * std::size_t(types) + std::size_t(r)];
    const float* d = vs.depth.data() + id * std::size_t(cells);
    const bool f = !flip.empty() && flip[std::size_t(i)];
    for (int r = 0; r < vs.depth_rows; ++r)
      for (int c = 0; c < vs.depth_cols; ++c)
        dep[i][r * vs.depth_cols + c] = d[r * vs.depth_cols + (f ? vs.depth_cols - 1 - c : c)];
  }
  return t;
}

struct Losses {
  torch::Tensor total, room, objects, depth, view_rooms;
};

struct PosWeights {
  torch::Tensor objects, view_rooms;
};

Losses losses(const VisionOutput& out, const Targets& t, const VisionTrainConfig& cfg, const PosWeights& pos_weight) {
  Losses l;
  const torch::Tensor has_room = t.room.ge(0);
  if (has_room.any().item<bool>()) {
    const auto idx = has_room.nonzero().squeeze(1);
    l.room = torch::nn::functional::cross_entropy(out.room_logits.index_select(0, idx), t.room.index_select(0, idx));
  } else {
    l.room = torch::zeros({});
  }
  l.objects = torch::nn::functional::binary_cross_entropy_with_logits(
      out.object_logits, t.objects,
      torch::nn::functional::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(pos_weight.objects));
  l.view_rooms = torch::nn::functional::binary_cross_entropy_with_logits(
      out.view_room_logits, t.view_rooms,
      torch::nn::functional::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(pos_weight.view_rooms));
  l.depth = torch::nn::functional::l1_loss(out.depth, t.depth);
  l.total = cfg.room_weight * l.room + cfg.object_weight * l.objects + cfg.depth_weight * l.depth +
            cfg.view_room_weight * l.view_rooms;
  return l;
}

// Per view: brightness b and channel gains g_c, each uniform in [1 - j, 1 + j]; x * b * g_c,
// clamped to [0, 1]. Drawn from the pre-training rng so that runs repeat.
torch::Tensor jitterColours(const torch::Tensor& x, double j, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(float(1 - j), float(1 + j));
  const std::int64_t n = x.size(0);
  std::vector<float> gains(std::size_t(n) * 3);
  for (std::int64_t i = 0; i < n; ++i) {
    const float b = u(rng);
    for (int c = 0; c < 3; ++c) gains[std::size_t(i) * 3 + std::size_t(c)] = b * u(rng);
  }
  const torch::Tensor g = torch::from_blob(gains.data(), {n, 3, 1, 1}).clone();
  return (x * g).clamp_(0, 1);
}

// Per view: moved by whole pixels, at most `fraction` of its width and of its height each way,
// its edge pixels repeated into the gap, so that the net cannot lean on where in the frame a
// door or a bed's edge falls. The targets stay: the depth grid's cells are a quarter of the view
// wide, and the objects and rooms a view sees hardly change at these shifts.
torch::Tensor shiftViews(const torch::Tensor& x, double fraction, std::mt19937_64& rng) {
  const std::int64_t h = x.size(2), w = x.size(3);
  const auto kx = std::int64_t(std::lround(fraction * double(w))), ky = std::int64_t(std::lround(fraction * double(h)));
  if (kx == 0 && ky == 0) return x;
  namespace F = torch::nn::functional;
  const torch::Tensor padded = F::pad(x, F::PadFuncOptions({kx, kx, ky, ky}).mode(torch::kReplicate));
  std::uniform_int_distribution<std::int64_t> ux(0, 2 * kx), uy(0, 2 * ky);
  torch::Tensor out = torch::empty_like(x);
  for (std::int64_t i = 0; i < x.size(0); ++i) {
    const std::int64_t dx = ux(rng), dy = uy(rng);
    out[i].copy_(padded[i].narrow(1, dy, h).narrow(2, dx, w));
  }
  return out;
}

// Positive weights of a multi-label BCE from the train views' label prevalence p:
// sqrt((1 - p) / p), clamped to [1, 10], so that rare labels are not simply never predicted.
torch::Tensor positiveWeights(const std::vector<std::uint8_t>& labels, std::size_t width,
                              const std::vector<std::size_t>& train) {
  std::vector<float> weight(std::max<std::size_t>(1, width), 1.0f);
  for (std::size_t c = 0; c < width; ++c) {
    double pos = 0;
    for (std::size_t node : train)
      for (int v = 0; v < 36; ++v) pos += labels[(node * 36 + std::size_t(v)) * width + c];
    const double p = std::max(1e-3, pos / double(train.size() * 36));
    weight[c] = float(std::clamp(std::sqrt((1 - p) / p), 1.0, 10.0));
  }
  return torch::tensor(weight);
}

}  // namespace

torch::Tensor viewBatch(const ViewSet& vs, const std::vector<std::size_t>& ids, const std::vector<bool>& flip) {
  torch::Tensor bytes = torch::empty({std::int64_t(ids.size()), vs.height, vs.width, 3}, torch::kUInt8);
  std::uint8_t* dst = bytes.data_ptr<std::uint8_t>();
  for (std::size_t i = 0; i < ids.size(); ++i)
    std::memcpy(dst + i * vs.imageBytes(), vs.image(ids[i] / 36, int(ids[i] % 36)), vs.imageBytes());
  torch::Tensor x = VisionNetImpl::toInput(bytes);
  std::vector<std::int64_t> flipped;
  for (std::size_t i = 0; i < flip.size(); ++i)
    if (flip[i]) flipped.push_back(std::int64_t(i));
  if (!flipped.empty()) {
    const auto idx = torch::tensor(flipped, torch::kLong);
    x.index_copy_(0, idx, x.index_select(0, idx).flip({3}));
  }
  return x;
}

nlohmann::json pretrainVisionNet(VisionNet& net, const ViewSet& views, const VisionTrainConfig& cfg) {
  const ViewSet& vs = views;
  torch::set_num_threads(cfg.torch_threads);
  torch::AutoGradMode grad(true);  // a caller's NoGradGuard must not silently stop training
  const auto t_start = Clock::now();
  const std::vector<std::size_t> train = nodesOf(vs, "train");
  if (train.empty()) throw Error("vision pre-training", "no train house (houses.json has no split 'train')");
  std::mt19937_64 rng(cfg.seed);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(cfg.learning_rate));
  const int per_node = std::clamp(cfg.views_per_node, 1, 36);
  const std::size_t drawn = train.size() * std::size_t(per_node);
  const std::size_t per_epoch =
      cfg.max_views_per_epoch > 0 ? std::min(drawn, std::size_t(cfg.max_views_per_epoch)) : drawn;
  const std::size_t batches = (per_epoch + std::size_t(cfg.batch_size) - 1) / std::size_t(cfg.batch_size);
  nlohmann::json epochs = nlohmann::json::array();
  Progress bar("pre-train CNN", std::size_t(cfg.epochs) * batches, cfg.progress && isatty(2));
  const PosWeights pos_weight{positiveWeights(views.objects, views.labels.categories.size(), train),
                              positiveWeights(views.view_rooms, views.labels.room_types.size(), train)};
  const auto total_batches = std::int64_t(std::size_t(cfg.epochs) * batches);
  std::int64_t step = 0;
  std::vector<int> all_views(36);
  std::iota(all_views.begin(), all_views.end(), 0);
  for (int e = 0; e < cfg.epochs; ++e) {
    const auto t_epoch = Clock::now();
    net->train();
    std::vector<std::size_t> ids;
    ids.reserve(drawn);
    for (std::size_t node : train) {
      if (per_node < 36) std::shuffle(all_views.begin(), all_views.end(), rng);
      for (int k = 0; k < per_node; ++k) ids.push_back(node * 36 + std::size_t(all_views[std::size_t(k)]));
    }
    std::shuffle(ids.begin(), ids.end(), rng);
    ids.resize(per_epoch);
    double sum[5] = {0, 0, 0, 0, 0};
    std::size_t seen = 0;
    std::bernoulli_distribution coin(0.5);
    for (std::size_t b = 0; b < batches; ++b) {
      const std::size_t lo = b * std::size_t(cfg.batch_size),
                        hi = std::min(ids.size(), lo + std::size_t(cfg.batch_size));
      if (hi - lo < 2) continue;  // batch norm needs two samples
      std::vector<std::size_t> batch(ids.begin() + std::ptrdiff_t(lo), ids.begin() + std::ptrdiff_t(hi));
      std::vector<bool> flip(batch.size());
      for (std::size_t i = 0; i < flip.size(); ++i) flip[i] = coin(rng);
      torch::Tensor x = viewBatch(vs, batch, flip);
      if (cfg.color_jitter > 0) x = jitterColours(x, cfg.color_jitter, rng);
      if (cfg.shift_fraction > 0) x = shiftViews(x, cfg.shift_fraction, rng);
      const Targets t = targets(vs, batch, flip);
      static_cast<torch::optim::AdamOptions&>(opt.param_groups()[0].options())
          .lr(cfg.learningRateAt(step++, total_batches));
      opt.zero_grad();
      const Losses l = losses(net->forward(x), t, cfg, pos_weight);
      l.total.backward();
      opt.step();
      const double n = double(batch.size());
      sum[0] += l.total.item<double>() * n;
      sum[1] += l.room.item<double>() * n;
      sum[2] += l.objects.item<double>() * n;
      sum[3] += l.depth.item<double>() * n;
      sum[4] += l.view_rooms.item<double>() * n;
      seen += batch.size();
      char status[96];
      std::snprintf(status, sizeof status, "epoch %d/%d loss %.3f", e + 1, cfg.epochs, sum[0] / double(seen));
      bar.setStatus(status);
      bar.tick();
    }
    const double n = double(std::max<std::size_t>(1, seen));
    epochs.push_back({{"epoch", e + 1},
                      {"loss", sum[0] / n},
                      {"room", sum[1] / n},
                      {"objects", sum[2] / n},
                      {"depth", sum[3] / n},
                      {"view_rooms", sum[4] / n},
                      {"views", seen},
                      {"seconds", since(t_epoch)}});
  }
  bar.finish();
  net->eval();
  return {{"epochs", epochs},
          {"train_nodes", train.size()},
          {"train_views_per_epoch", per_epoch},
          {"seconds", since(t_start)}};
}

nlohmann::json evaluateVisionNet(VisionNet& net, const ViewSet& vs, const std::string& split, int batch_size) {
  const std::vector<std::size_t> nodes = nodesOf(vs, split);
  if (nodes.empty()) return {{"split", split}, {"views", 0}};
  torch::NoGradGuard no_grad;
  net->eval();
  std::vector<std::size_t> ids;
  for (std::size_t node : nodes)
    for (int v = 0; v < 36; ++v) ids.push_back(node * 36 + std::size_t(v));
  std::vector<torch::Tensor> room_logits, obj_logits, depth_pred, seen_logits;
  for (std::size_t lo = 0; lo < ids.size(); lo += std::size_t(batch_size)) {
    std::vector<std::size_t> batch(ids.begin() + std::ptrdiff_t(lo),
                                   ids.begin() + std::ptrdiff_t(std::min(ids.size(), lo + std::size_t(batch_size))));
    const VisionOutput out = net->forward(viewBatch(vs, batch));
    room_logits.push_back(out.room_logits);
    obj_logits.push_back(out.object_logits);
    depth_pred.push_back(out.depth);
    seen_logits.push_back(out.view_room_logits);
  }
  VisionOutput all;
  all.room_logits = torch::cat(room_logits);
  all.object_logits = torch::cat(obj_logits);
  all.depth = torch::cat(depth_pred);
  all.view_room_logits = torch::cat(seen_logits);
  return evaluateVisionOutputs(vs, split, all);
}

nlohmann::json evaluateVisionOutputs(const ViewSet& vs, const std::string& split, const VisionOutput& outputs) {
  const std::vector<std::size_t> nodes = nodesOf(vs, split), train = nodesOf(vs, "train");
  if (nodes.empty()) return {{"split", split}, {"views", 0}};
  if (outputs.room_logits.size(0) != std::int64_t(nodes.size() * 36))
    throw Error("vision evaluation", "outputs do not cover the views of split '" + split + "'");
  const std::size_t cats = vs.labels.categories.size(), cells = vs.depthCells();
  const int types = int(vs.labels.room_types.size());

  // Baselines from the train split's labels only.
  std::vector<double> room_count(std::size_t(std::max(1, types)), 0), prevalence(cats, 0), depth_mean(3 * cells, 0);
  double train_views = 0;
  for (std::size_t node : train) {
    if (vs.nodes[node].room >= 0) room_count[std::size_t(vs.nodes[node].room)] += 1;
    for (int v = 0; v < 36; ++v) {
      const std::size_t id = node * 36 + std::size_t(v);
      for (std::size_t c = 0; c < cats; ++c) prevalence[c] += vs.objects[id * cats + c];
      for (std::size_t k = 0; k < cells; ++k) depth_mean[std::size_t(v / 12) * cells + k] += vs.depth[id * cells + k];
    }
    train_views += 36;
  }
  for (auto& p : prevalence) p /= std::max(1.0, train_views);
  for (auto& d : depth_mean) d /= std::max(1.0, train_views / 3);
  const int majority = int(std::max_element(room_count.begin(), room_count.end()) - room_count.begin());

  std::vector<std::size_t> ids;
  for (std::size_t node : nodes)
    for (int v = 0; v < 36; ++v) ids.push_back(node * 36 + std::size_t(v));
  const torch::Tensor &room = outputs.room_logits, &obj = outputs.object_logits, &dep = outputs.depth;
  const Targets t = targets(vs, ids, {});

  // Room type, per view and per node (logits of the 36 views averaged).
  const auto pred_view = room.argmax(1);
  const auto pred_node = room.view({std::int64_t(nodes.size()), 36, -1}).mean(1).argmax(1);
  double views_with_room = 0, correct_view = 0, correct_majority = 0, nodes_with_room = 0, correct_node = 0;
  auto pv = pred_view.accessor<std::int64_t, 1>();
  auto pn = pred_node.accessor<std::int64_t, 1>();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int label = vs.nodes[nodes[i]].room;
    if (label < 0) continue;
    nodes_with_room += 1;
    correct_node += pn[std::int64_t(i)] == label;
    for (int v = 0; v < 36; ++v) {
      views_with_room += 1;
      correct_view += pv[std::int64_t(i * 36 + std::size_t(v))] == label;
      correct_majority += label == majority;
    }
  }
  auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };

  // Multi-label heads: micro precision / recall / F1 at probability 0.5 (logit 0).
  auto f1 = [&](const torch::Tensor& predicted, const torch::Tensor& truth) {
    const double tp = (predicted & truth).sum().item<double>();
    const double fp = (predicted & truth.logical_not()).sum().item<double>();
    const double fn = (predicted.logical_not() & truth).sum().item<double>();
    const double p = ratio(tp, tp + fp), r = ratio(tp, tp + fn);
    return nlohmann::json{{"precision", p}, {"recall", r}, {"f1", ratio(2 * p * r, p + r)}};
  };
  nlohmann::json objects;
  if (cats > 0) {
    const auto ones = torch::ones({std::int64_t(ids.size()), std::int64_t(cats)}, torch::kBool);
    std::vector<std::uint8_t> rule(cats);
    for (std::size_t c = 0; c < cats; ++c) rule[c] = prevalence[c] > 0.5;
    const auto majority_rule =
        torch::tensor(std::vector<std::int64_t>(rule.begin(), rule.end())).gt(0).unsqueeze(0).expand_as(ones);
    const auto truth = t.objects.narrow(1, 0, std::int64_t(cats)).gt(0.5);
    objects = {
        {"model", f1(obj.narrow(1, 0, std::int64_t(cats)).gt(0), truth)},
        {"all_categories", f1(ones, truth)},
        {"train_majority", f1(majority_rule.clone(), truth)},
        {"positives_per_view", t.objects.narrow(1, 0, std::int64_t(cats)).sum().item<double>() / double(ids.size())}};
  }

  // Room types seen, against the rule "the camera's true room alone" (an oracle for the own
  // room, blind to doors): per view the model must also tell its own room, which it gets
  // right in only about half the views (room accuracy above).
  nlohmann::json view_rooms;
  if (types > 0 && outputs.view_room_logits.defined()) {
    const auto truth = t.view_rooms.narrow(1, 0, types).gt(0.5);
    torch::Tensor own = torch::zeros({std::int64_t(ids.size()), std::int64_t(types)}, torch::kBool);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const int label = vs.nodes[ids[i] / 36].room;
      if (label >= 0) own[std::int64_t(i)][label] = true;
    }
    view_rooms = {{"model", f1(outputs.view_room_logits.narrow(1, 0, types).gt(0), truth)},
                  {"true_camera_room", f1(own, truth)},
                  {"positives_per_view", truth.sum().item<double>() / double(ids.size())}};
  }

  // Depth: mean absolute error of log depth (0.1 ~ 10 % relative error).
  torch::Tensor baseline = torch::empty_like(t.depth);
  {
    auto b = baseline.accessor<float, 2>();
    for (std::size_t i = 0; i < ids.size(); ++i)
      for (std::size_t k = 0; k < cells; ++k)
        b[std::int64_t(i)][std::int64_t(k)] = float(depth_mean[std::size_t((ids[i] % 36) / 12) * cells + k]);
  }
  const double depth_mae = (dep - t.depth).abs().mean().item<double>();
  const double depth_base = (baseline - t.depth).abs().mean().item<double>();

  return {{"split", split},
          {"nodes", nodes.size()},
          {"views", ids.size()},
          {"room",
           {{"accuracy", ratio(correct_view, views_with_room)},
            {"node_accuracy", ratio(correct_node, nodes_with_room)},
            {"chance", types > 0 ? 1.0 / types : 0.0},
            {"majority", ratio(correct_majority, views_with_room)},
            {"majority_class", types > 0 ? vs.labels.room_types[std::size_t(majority)] : ""},
            {"views", views_with_room}}},
          {"objects", objects},
          {"view_rooms", view_rooms},
          {"depth", {{"log_mae", depth_mae}, {"train_mean_log_mae", depth_base}}}};
}

}  // namespace emnav::agent
