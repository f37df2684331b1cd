#include "agent/train/actor.h"

#include "agent/model/batch.h"
#include "agent/train/replicas.h"
#include "assets/core/check.h"

#include <sstream>

namespace emnav::agent {

Actor::Actor(const ModelConfig& config, std::uint64_t seed) : model_(config), rng_(seed) { model_->eval(); }

void Actor::pull(RcmModel& learner_model) { shareParameters(learner_model, model_); }

std::string Actor::rngState() const {
  std::ostringstream os;
  os << rng_;
  return os.str();
}

void Actor::setRngState(const std::string& state) {
  std::istringstream is(state);
  is >> rng_;
  if (!is) throw std::invalid_argument("actor: bad RNG state");
}

std::vector<Trajectory> Actor::run(const std::vector<Environment*>& envs, const std::vector<Episode>& episodes,
                                   const std::vector<ActMode>& modes, int max_steps, const EncodedInstructions* text) {
  torch::NoGradGuard no_grad;
  const int B = int(episodes.size());
  const int F = model_->config().feature_dim;
  std::vector<Trajectory> out(B);
  std::vector<Observation> obs(B);
  std::vector<const Episode*> eps;
  for (int b = 0; b < B; ++b) {
    out[b].episode = episodes[b];
    out[b].mode = modes[b];
    obs[b] = envs[b]->reset(episodes[b]);
    eps.push_back(&episodes[b]);
  }
  EncodedInstructions enc;
  if (text) {
    EMNAV_CHECK(text->summary.size(0) == B, "Actor::run: the encoded text is not the episodes'");
    enc = {text->states.detach(), text->keys.detach(), text->mask, text->summary.detach()};
  } else {
    const auto tokens = collateText(eps);
    enc = model_->encode(tokens.tokens, tokens.lengths, tokens.tasks);
  }
  auto state = model_->initialState(enc);
  auto prev = model_->noAction(B);
  std::vector<bool> active(B, true);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int t = 0; t < max_steps; ++t) {
    std::vector<const Observation*> ptrs(B, nullptr);
    bool any = false;
    for (int b = 0; b < B; ++b)
      if (active[b]) ptrs[b] = &obs[b], any = true;
    if (!any) break;
    auto batch = collateObservations(ptrs, F, model_->config().finetune_vision);
    auto in = model_->viewInputs(batch);
    auto step = model_->step(enc, state, prev, in.views, in.candidates, batch.mask);
    auto logp = step.log_probs.accessor<float, 2>();
    const int K = int(batch.mask.size(1));
    std::vector<int64_t> actions(B, 0);
    for (int b = 0; b < B; ++b) {
      if (!active[b]) continue;
      const Observation& o = obs[b];
      int a = 0;
      if (modes[b] == ActMode::kTeacher && o.teacher_action >= 0) {
        if (o.teacher_action >= o.num_candidates)
          throw std::invalid_argument("observation at '" + o.viewpoint + "': teacher action out of range");
        a = o.teacher_action;
      } else if (modes[b] == ActMode::kSample) {
        double u = uniform(rng_), acc = 0;
        a = -1;
        for (int k = 0; k < o.num_candidates; ++k) {
          acc += std::exp(double(logp[b][k]));
          if (u < acc) {
            a = k;
            break;
          }
        }
        if (a < 0)  // rounding left u above the sum: take the last allowed candidate
          for (int k = o.num_candidates - 1; k >= 0 && a < 0; --k)
            if (std::isfinite(logp[b][k])) a = k;
      } else {
        for (int k = 1; k < K; ++k)
          if (logp[b][k] > logp[b][a]) a = k;
      }
      actions[b] = a;
      TrajectoryStep s;
      s.action = a;
      s.behaviour_logp = logp[b][a];
      if (modes[b] == ActMode::kGreedy)
        for (int k = 0; k < o.num_candidates; ++k) s.probabilities.push_back(std::exp(logp[b][k]));
      StepResult r = envs[b]->step(a);
      s.reward = r.reward;
      s.observation = std::move(obs[b]);
      out[b].total_reward += r.reward;
      out[b].steps.push_back(std::move(s));
      if (a == 0 || r.done) {
        active[b] = false;
        out[b].stopped = a == 0;
      } else {
        obs[b] = std::move(r.observation);
      }
    }
    prev = model_->actionFeature(in.candidates, torch::from_blob(actions.data(), {B}, torch::kLong).clone());
  }
  return out;
}

}  // namespace emnav::agent
