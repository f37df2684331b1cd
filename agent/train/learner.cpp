#include "agent/train/learner.h"

#include "agent/model/batch.h"
#include "agent/train/adam_update.h"
#include "agent/train/vtrace.h"
#include "agent/train/worker_threads.h"
#include "assets/core/check.h"

#include <algorithm>

namespace emnav::agent {

Learner::Learner(RcmModel model, const LearnerConfig& config) : model_(std::move(model)), config_(config) {
  optimizer_ =
      std::make_unique<torch::optim::Adam>(model_->parameters(), torch::optim::AdamOptions(config.learning_rate));
}

void Learner::setIteration(std::int64_t iteration) {
  const double lr = config_.learningRateAt(iteration);
  for (auto& group : optimizer_->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

torch::Tensor Learner::loss(const std::vector<Trajectory>& batch, LearnStats* stats, const EncodedInstructions* text) {
  return lossWith(
      batch, stats, [this](const ObservationBatch& ob) { return model_->viewInputs(ob); }, text);
}

EncodedInstructions Learner::encode(const std::vector<const Episode*>& episodes) {
  model_->train();
  const auto text = collateText(episodes);
  return model_->encode(text.tokens, text.lengths, text.tasks);
}

torch::Tensor Learner::lossWith(const std::vector<Trajectory>& batch, LearnStats* stats, const ViewInputFn& view_inputs,
                                const EncodedInstructions* text) {
  model_->train();
  const int B = int(batch.size());
  const int F = model_->config().feature_dim;
  int T = 0;
  std::vector<const Episode*> eps;
  for (const auto& tr : batch) {
    T = std::max<int>(T, int(tr.steps.size()));
    eps.push_back(&tr.episode);
  }
  const TextBatch text_batch = collateText(eps);
  const EncodedInstructions enc =
      text ? *text : model_->encode(text_batch.tokens, text_batch.lengths, text_batch.tasks);
  EMNAV_CHECK(enc.summary.size(0) == B, "Learner::loss: the encoded text is not the batch's");

  // Every step of every trajectory at once, row t * B + b; a finished episode's rows are
  // collated as "only stop allowed" and weigh nothing.
  const std::size_t N = std::size_t(T) * B;
  std::vector<const Observation*> ptrs(N, nullptr);
  std::vector<int64_t> act(N, 0), demo(N, 0);
  std::vector<float> tw(N, 0), sw(N, 0), dw(N, 0), vw(N, 0), rt(N, 0), mu(N, 0);
  double n_bc = 0, n_sbc = 0, n_pg = 0;
  for (int t = 0; t < T; ++t)
    for (int b = 0; b < B; ++b) {
      if (t >= int(batch[b].steps.size())) continue;
      const std::size_t i = std::size_t(t) * B + b;
      const auto& s = batch[b].steps[t];
      ptrs[i] = &s.observation;
      act[i] = s.action;
      demo[i] = std::max(0, s.observation.teacher_action);
      vw[i] = 1;
      if (batch[b].mode == ActMode::kTeacher) {
        tw[i] = 1, ++n_bc;
      } else {
        sw[i] = 1, ++n_pg;
        if (s.observation.teacher_action >= 0) dw[i] = 1, ++n_sbc;
        mu[i] = s.behaviour_logp;
      }
    }
  // Discounted returns of the shaped rewards, the sampled rows' Monte Carlo targets.
  for (int b = 0; b < B; ++b) {
    if (batch[b].mode == ActMode::kTeacher) continue;
    double g = 0;
    for (int t = int(batch[b].steps.size()) - 1; t >= 0; --t)
      rt[std::size_t(t) * B + b] = float(g = batch[b].steps[t].reward + config_.gamma * g);
  }
  auto grid = [T, B](auto& v, torch::Dtype type) { return torch::from_blob(v.data(), {T, B}, type).clone(); };
  const auto actions = grid(act, torch::kLong), teacher_w = grid(tw, torch::kFloat), sample_w = grid(sw, torch::kFloat),
             valid = grid(vw, torch::kFloat);
  auto ob = collateObservations(ptrs, F, model_->config().finetune_vision);
  auto in = view_inputs(ob);
  const int64_t K = ob.mask.size(1);
  auto out = model_->unroll(enc, in.views.unflatten(0, {T, B}), in.candidates.unflatten(0, {T, B}),
                            ob.mask.view({T, B, K}), actions);
  auto logp_a = out.log_probs.gather(2, actions.unsqueeze(2)).squeeze(2);  // [T, B]

  torch::Tensor bc = -(teacher_w * logp_a).sum(), sbc = torch::zeros({}), pg = torch::zeros({}),
                value = torch::zeros({}), env = torch::zeros({}), entropy = torch::zeros({});
  double n_env = 0, env_correct = 0, rho_sum = 0;
  if (n_pg > 0) {
    if (config_.sampled_bc_weight != 0)
      sbc =
          -(grid(dw, torch::kFloat) * out.log_probs.gather(2, grid(demo, torch::kLong).unsqueeze(2)).squeeze(2)).sum();
    const auto behaviour = grid(mu, torch::kFloat);
    if (config_.vtrace) {
      // An episode's end is terminal (bootstrap 0), as the Monte Carlo returns treat it.
      const auto log_rho = (logp_a.detach() - behaviour).contiguous();
      const auto v_detached = out.value.detach().contiguous();
      const auto lr = log_rho.accessor<float, 2>(), vd = v_detached.accessor<float, 2>();
      std::vector<float> adv(N, 0.0f), target(N, 0.0f);
      for (int b = 0; b < B; ++b) {
        if (batch[b].mode == ActMode::kTeacher) continue;
        const int len = int(batch[b].steps.size());
        std::vector<float> r(len), v(len), l(len);
        for (int t = 0; t < len; ++t) r[t] = batch[b].steps[t].reward, v[t] = vd[t][b], l[t] = lr[t][b];
        const VTraceTargets vt =
            vtrace(r, v, l, 0.0f, float(config_.gamma), float(config_.max_importance), float(config_.trace_clip));
        for (int t = 0; t < len; ++t) {
          adv[std::size_t(t) * B + b] = vt.pg_advantages[t], target[std::size_t(t) * B + b] = vt.vs[t];
          rho_sum += vt.rhos[t];
        }
      }
      pg = -(sample_w * grid(adv, torch::kFloat) * logp_a).sum();
      value = (sample_w * (out.value - grid(target, torch::kFloat)).pow(2)).sum();
    } else {
      const auto ret = grid(rt, torch::kFloat);
      auto adv = ret - out.value.detach();
      auto rho = torch::exp(logp_a.detach() - behaviour).clamp_max(config_.max_importance);
      pg = -(sample_w * rho * adv * logp_a).sum();
      rho_sum = (sample_w * rho).sum().item<double>();
      value = (sample_w * (out.value - ret).pow(2)).sum();
    }
    auto p = out.log_probs.exp();
    auto safe_logp = out.log_probs.masked_fill(ob.mask.view({T, B, K}).logical_not(), 0.0);
    entropy = (sample_w * -(p * safe_logp).sum(2)).sum();
  }
  if (out.env_logits.defined()) {
    const auto logits = out.env_logits.flatten(0, 1);
    const auto houses = text_batch.houses.repeat({T});  // row t * B + b is episode b's house
    auto ce = torch::nn::functional::cross_entropy(
        logits, houses, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone));
    const auto v = valid.flatten();
    env = (v * ce).sum();
    env_correct = (v * (logits.argmax(1) == houses).to(torch::kFloat)).sum().item<double>();
    n_env = n_bc + n_pg;
  }
  bc = bc / std::max(1.0, n_bc);
  pg = pg / std::max(1.0, n_pg);
  sbc = sbc / std::max(1.0, n_sbc);
  value = value / std::max(1.0, n_pg);
  entropy = entropy / std::max(1.0, n_pg);
  env = env / std::max(1.0, n_env);
  auto total = config_.bc_weight * bc + config_.sampled_bc_weight * sbc +
               config_.rl_weight * (pg + config_.value_weight * value) - config_.entropy_weight * entropy +
               config_.env_weight * env;
  if (stats) {
    stats->loss = total.item<double>();
    stats->bc_loss = bc.item<double>();
    stats->sampled_bc_loss = sbc.item<double>();
    stats->pg_loss = pg.item<double>();
    stats->value_loss = value.item<double>();
    stats->env_loss = env.item<double>();
    stats->entropy = entropy.item<double>();
    stats->env_accuracy = n_env > 0 ? env_correct / n_env : 0;
    stats->steps = int(n_bc + n_pg);
    stats->sampled_steps = int(n_pg);
    stats->rho_sum = rho_sum;
  }
  return total;
}

LearnStats Learner::backward(const std::vector<Trajectory>& batch, const EncodedInstructions* text) {
  LearnStats stats;
  optimizer_->zero_grad();
  if (!model_->config().finetune_vision || !config_.checkpoint_vision) {
    loss(batch, &stats, text).backward();
    return stats;
  }
  // Gradient checkpointing of the CNN: the policy sees the CNN's features as a leaf computed
  // without a graph; after the policy's backward the CNN runs again with a graph, a chunk of
  // `chunk` viewpoints at a time, and back-propagates the gradient its part of the leaf
  // received. The CNN is in inference mode, so the recomputation gives the same features; it
  // costs one more CNN forward and keeps one chunk's activations (at most a batch's worth of
  // viewpoints, 36 views each) in memory instead of every step's.
  const int64_t chunk = std::max<int64_t>(1, int64_t(batch.size()));
  auto chunks = [chunk](const torch::Tensor& images) { return images.split(chunk, 0); };
  torch::Tensor images, leaf;
  auto total = lossWith(
      batch, &stats,
      [&](const ObservationBatch& ob) {
        {
          torch::NoGradGuard no_grad;
          std::vector<torch::Tensor> parts;
          for (const auto& part : chunks(ob.images)) parts.push_back(model_->visionFeatures(part));
          leaf = torch::cat(parts, 0);  // split gives at least one part, empty when there are no images
        }
        leaf.requires_grad_(true);
        images = ob.images;
        return model_->viewInputs(ob, leaf);
      },
      text);
  total.backward();
  if (!leaf.grad().defined() || leaf.numel() == 0) return stats;
  const auto parts = chunks(images);
  const auto grads = leaf.grad().split(chunk, 0);
  for (std::size_t i = 0; i < parts.size(); ++i) model_->visionFeatures(parts[i]).backward(grads[i]);
  return stats;
}

void Learner::step(const std::vector<Learner*>& replicas, WorkerThreads* threads) {
  std::vector<std::vector<torch::Tensor>> others;
  for (Learner* r : replicas) others.push_back(r->model()->parameters());
  AdamUpdate update(*optimizer_, others, config_.max_grad_norm, threads ? threads->size() : 1);
  if (!threads) return update.run();
  threads->run(update.parts(), [&](int p) { update.reduce(p); });
  threads->run(update.parts(), [&](int p) { update.apply(p); });
}

LearnStats Learner::learn(const std::vector<Trajectory>& batch) {
  LearnStats stats = backward(batch);
  step();
  return stats;
}

}  // namespace emnav::agent
