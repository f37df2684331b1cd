#include "agent/learner.h"

#include "agent/batch.h"
#include "agent/vtrace.h"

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

torch::Tensor Learner::loss(const std::vector<Trajectory>& batch, LearnStats* stats) {
  return lossWith(batch, stats, [this](const ObservationBatch& ob) { return model_->viewInputs(ob); });
}

torch::Tensor Learner::lossWith(const std::vector<Trajectory>& batch, LearnStats* stats,
                                const ViewInputFn& view_inputs) {
  model_->train();
  const int B = int(batch.size());
  const int F = model_->config().feature_dim;
  int T = 0;
  std::vector<const Episode*> eps;
  for (const auto& tr : batch) {
    T = std::max<int>(T, int(tr.steps.size()));
    eps.push_back(&tr.episode);
  }
  // Discounted returns of the shaped rewards, per step.
  std::vector<std::vector<float>> returns(B);
  for (int b = 0; b < B; ++b) {
    const auto& s = batch[b].steps;
    returns[b].resize(s.size());
    double g = 0;
    for (int t = int(s.size()) - 1; t >= 0; --t) returns[b][t] = float(g = s[t].reward + config_.gamma * g);
  }
  auto text = collateText(eps);
  auto enc = model_->encode(text.tokens, text.lengths, text.tasks);
  auto state = model_->initialState(enc);
  auto prev = model_->noAction(B);

  torch::Tensor bc = torch::zeros({}), sbc = torch::zeros({}), pg = torch::zeros({}), value = torch::zeros({}),
                env = torch::zeros({}), entropy = torch::zeros({});
  torch::Tensor rho_total = torch::zeros({});  // Monte Carlo returns' importance weights
  double n_bc = 0, n_sbc = 0, n_pg = 0, n_env = 0, env_correct = 0, vt_rho_total = 0;
  // V-trace needs every step's value before any target: the policy-gradient and value terms
  // are then built after the loop from these (per step, [B]).
  std::vector<torch::Tensor> vt_logp, vt_value, vt_weight, vt_behaviour;
  for (int t = 0; t < T; ++t) {
    std::vector<const Observation*> ptrs(B, nullptr);
    std::vector<int64_t> act(B, 0), demo(B, 0);
    std::vector<float> tw(B, 0), sw(B, 0), dw(B, 0), vw(B, 0), rt(B, 0), mu(B, 0);
    for (int b = 0; b < B; ++b) {
      if (t >= int(batch[b].steps.size())) continue;
      const auto& s = batch[b].steps[t];
      ptrs[b] = &s.observation;
      act[b] = s.action;
      demo[b] = std::max(0, s.observation.teacher_action);
      vw[b] = 1;
      if (batch[b].mode == ActMode::kTeacher) {
        tw[b] = 1, ++n_bc;
      } else {
        sw[b] = 1, ++n_pg;
        if (s.observation.teacher_action >= 0) dw[b] = 1, ++n_sbc;
        rt[b] = returns[b][t];
        mu[b] = s.behaviour_logp;
      }
    }
    auto vec = [](std::vector<float>& v) { return torch::from_blob(v.data(), {int64_t(v.size())}).clone(); };
    auto actions = torch::from_blob(act.data(), {B}, torch::kLong).clone();
    auto teacher_w = vec(tw), sample_w = vec(sw), valid = vec(vw), ret = vec(rt), behaviour = vec(mu);
    auto ob = collateObservations(ptrs, F, model_->config().finetune_vision);
    auto in = view_inputs(ob);
    auto out = model_->step(enc, state, prev, in.views, in.candidates, ob.mask);
    auto logp_a = out.log_probs.gather(1, actions.unsqueeze(1)).squeeze(1);
    bc = bc - (teacher_w * logp_a).sum();
    if (n_pg > 0) {
      if (config_.sampled_bc_weight != 0) {
        auto demos = torch::from_blob(demo.data(), {B}, torch::kLong).clone();
        sbc = sbc - (vec(dw) * out.log_probs.gather(1, demos.unsqueeze(1)).squeeze(1)).sum();
      }
      if (config_.vtrace) {
        vt_logp.push_back(logp_a), vt_value.push_back(out.value), vt_weight.push_back(sample_w);
        vt_behaviour.push_back(behaviour);
      } else {
        auto adv = ret - out.value.detach();
        auto rho = torch::exp(logp_a.detach() - behaviour).clamp_max(config_.max_importance);
        pg = pg - (sample_w * rho * adv * logp_a).sum();
        rho_total = rho_total + (sample_w * rho).sum();
        value = value + (sample_w * (out.value - ret).pow(2)).sum();
      }
      auto p = out.log_probs.exp();
      auto safe_logp = out.log_probs.masked_fill(ob.mask.logical_not(), 0.0);
      entropy = entropy + (sample_w * -(p * safe_logp).sum(1)).sum();
    }
    if (out.env_logits.defined()) {
      auto ce = torch::nn::functional::cross_entropy(
          out.env_logits, text.houses, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone));
      env = env + (valid * ce).sum();
      env_correct += (valid * (out.env_logits.argmax(1) == text.houses).to(torch::kFloat)).sum().item<double>();
      n_env += valid.sum().item<double>();
    }
    prev = model_->actionFeature(in.candidates, actions);
  }
  if (!vt_logp.empty()) {
    // Steps of one episode are rows t of column b; an episode's end is terminal (bootstrap 0),
    // as the Monte Carlo returns treat it.
    const int S = int(vt_logp.size());
    const auto logp = torch::stack(vt_logp), values = torch::stack(vt_value), weight = torch::stack(vt_weight);
    const auto log_rho = (logp.detach() - torch::stack(vt_behaviour)).contiguous();
    const auto v_detached = values.detach().contiguous();
    const auto lr = log_rho.accessor<float, 2>(), vd = v_detached.accessor<float, 2>();
    std::vector<float> adv(std::size_t(S) * B, 0.0f), target(std::size_t(S) * B, 0.0f);
    for (int b = 0; b < B; ++b) {
      if (batch[b].mode == ActMode::kTeacher) continue;
      const int len = std::min<int>(S, int(batch[b].steps.size()));
      std::vector<float> r(len), v(len), l(len);
      for (int t = 0; t < len; ++t) r[t] = batch[b].steps[t].reward, v[t] = vd[t][b], l[t] = lr[t][b];
      const VTraceTargets vt =
          vtrace(r, v, l, 0.0f, float(config_.gamma), float(config_.max_importance), float(config_.trace_clip));
      for (int t = 0; t < len; ++t) {
        adv[std::size_t(t) * B + b] = vt.pg_advantages[t], target[std::size_t(t) * B + b] = vt.vs[t];
        vt_rho_total += vt.rhos[t];
      }
    }
    const auto advantages = torch::from_blob(adv.data(), {S, B}).clone(),
               targets = torch::from_blob(target.data(), {S, B}).clone();
    pg = -(weight * advantages * logp).sum();
    value = (weight * (values - targets).pow(2)).sum();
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
    stats->rho_sum = vt_logp.empty() ? rho_total.item<double>() : vt_rho_total;
  }
  return total;
}

LearnStats Learner::backward(const std::vector<Trajectory>& batch) {
  LearnStats stats;
  optimizer_->zero_grad();
  if (!model_->config().finetune_vision || !config_.checkpoint_vision) {
    loss(batch, &stats).backward();
    return stats;
  }
  // Gradient checkpointing of the CNN: the policy sees the CNN's features as leaves computed
  // without a graph; after the policy's backward each step's CNN runs again with a graph and
  // back-propagates the gradient its leaf received. The CNN is in inference mode, so the
  // recomputation gives the same features; it costs one more CNN forward per step and keeps
  // one step's activations (B * 36 views) in memory instead of every step's.
  std::vector<std::pair<torch::Tensor, torch::Tensor>> steps;  // (images, feature leaf)
  auto total = lossWith(batch, &stats, [&](const ObservationBatch& ob) {
    torch::Tensor leaf;
    {
      torch::NoGradGuard no_grad;
      leaf = model_->visionFeatures(ob.images);
    }
    leaf.requires_grad_(true);
    steps.emplace_back(ob.images, leaf);
    return model_->viewInputs(ob, leaf);
  });
  total.backward();
  for (auto& [images, leaf] : steps)
    if (leaf.grad().defined() && leaf.numel() > 0) model_->visionFeatures(images).backward(leaf.grad());
  return stats;
}

void Learner::step() {
  if (config_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(model_->parameters(), config_.max_grad_norm);
  optimizer_->step();
}

LearnStats Learner::learn(const std::vector<Trajectory>& batch) {
  LearnStats stats = backward(batch);
  step();
  return stats;
}

}  // namespace emnav::agent
