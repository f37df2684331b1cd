#include "agent/model/model.h"

#include "agent/formats/env_interface.h"
#include "agent/model/candidate_arrangement.h"
#include "assets/core/check.h"
#include "assets/core/error.h"

namespace emnav::agent {

RcmModelImpl::RcmModelImpl(const ModelConfig& c) : config_(c) {
  const int E2 = 2 * c.encoder_hidden, H = c.decoder_hidden, F = inputDim(), A = c.attention_dim;
  if (c.vocab_size <= 2) throw std::invalid_argument("RcmModel: vocab_size must include real tokens");
  if (c.separate_encoders) {
    for (int t = 0; t < kNumTasks; ++t)
      encoders_.push_back(register_module(std::string("encoder_") + taskName(Task(t)),
                                          LanguageEncoder(c.vocab_size, c.embedding_dim, c.encoder_hidden, c.dropout)));
  } else {
    encoders_.push_back(
        register_module("encoder", LanguageEncoder(c.vocab_size, c.embedding_dim, c.encoder_hidden, c.dropout)));
  }
  text_keys_ = register_module("text_keys", torch::nn::Linear(torch::nn::LinearOptions(E2, A).bias(false)));
  view_keys_ = register_module("view_keys", torch::nn::Linear(torch::nn::LinearOptions(F, A).bias(false)));
  init_ = register_module("decoder_init", torch::nn::Linear(E2, TrajectoryEncoderImpl::kLayers * H));
  view_attention_ = register_module("view_attention", DotAttention(H, A));
  text_attention_ = register_module("text_attention", DotAttention(H, A));
  visual_attention_ = register_module("visual_attention", DotAttention(E2, A));
  trajectory_ = register_module("trajectory", TrajectoryEncoder(c.prev_action_input ? 2 * F : F, H, c.dropout));
  predictor_ = register_module("predictor", ActionPredictor(H + E2 + F, F, A, c.candidate_context ? 4 : 0));
  value_ = register_module("value", torch::nn::Linear(H, 1));
  if (c.env_loss != EnvLoss::kNone)
    env_classifier_ = register_module("env_classifier",
                                      EnvClassifier(H, c.classifier_hidden, c.num_houses, c.env_loss, c.grl_lambda));
  feature_dropout_ = register_module("feature_dropout", torch::nn::Dropout(c.dropout));
  if (c.finetune_vision) {
    if (c.vision_model.empty()) throw Error("model", "finetune_vision needs vision_model (the CNN's vision.pt)");
    vision_ = register_module("vision", loadVisionNet(c.vision_model));
    if (vision_->config().feature_dim + 4 != c.feature_dim)
      throw Error(c.vision_model, "the CNN's feature_dim " + std::to_string(vision_->config().feature_dim) +
                                      " + 4 differs from the model's feature_dim " + std::to_string(c.feature_dim));
    vision_->eval();
  }
}

void RcmModelImpl::train(bool on) {
  torch::nn::Module::train(on);
  if (vision_) vision_->eval();
}

torch::Tensor RcmModelImpl::visionFeatures(const torch::Tensor& images) {
  EMNAV_CHECK(vision_, "visionFeatures: the model has no CNN (finetune_vision is off)");
  const auto& vc = vision_->config();
  const int64_t U = images.size(0), H = images.size(2), W = images.size(3);
  if (U == 0) return torch::zeros({0, kNumViews, vc.feature_dim});
  if (H != vc.height || W != vc.width)
    throw std::invalid_argument("finetune_vision: view images are " + std::to_string(W) + "x" + std::to_string(H) +
                                ", the CNN takes " + std::to_string(vc.width) + "x" + std::to_string(vc.height));
  auto f = vision_->features(VisionNetImpl::toInput(images.reshape({U * kNumViews, H, W, 3})));
  return f.reshape({U, kNumViews, vc.feature_dim});
}

ViewInputs RcmModelImpl::viewInputs(const ObservationBatch& batch) {
  if (!vision_) return {batch.views, batch.candidates};
  if (!batch.images.defined())
    throw std::invalid_argument("finetune_vision: the observation batch has no images (collate with_images)");
  return viewInputs(batch, visionFeatures(batch.images));
}

ViewInputs RcmModelImpl::viewInputs(const ObservationBatch& batch, const torch::Tensor& features) {
  const int64_t B = batch.views.size(0), K = batch.candidates.size(1), D = features.size(2);
  // Row U is all zeros: finished samples (image_rows == U) keep the cached path's zero views.
  auto per_view = torch::cat({features, torch::zeros({1, kNumViews, D}, features.options())}, 0);
  auto views = per_view.index_select(0, batch.image_rows);  // [B, 36, D]
  auto valid = batch.candidate_views.ge(0).unsqueeze(2).to(views.dtype());
  auto cand = views.gather(1, batch.candidate_views.clamp_min(0).unsqueeze(2).expand({B, K, D})) * valid;
  return {torch::cat({views, batch.views.narrow(2, D, 4)}, 2), torch::cat({cand, batch.candidates.narrow(2, D, 4)}, 2)};
}

EncodedInstructions RcmModelImpl::encode(const torch::Tensor& tokens, const torch::Tensor& lengths,
                                         const torch::Tensor& tasks) {
  EncodedText text;
  if (encoders_.size() == 1) {
    text = encoders_[0]->forward(tokens, lengths);
  } else {
    // Each task's episodes through its own encoder, scattered back into batch order.
    const auto B = tokens.size(0), L = tokens.size(1);
    const int D = encoders_[0]->outputDim();
    text.states = torch::zeros({B, L, D});
    text.summary = torch::zeros({B, D});
    text.mask = torch::zeros({B, L}, torch::kBool);
    for (int t = 0; t < kNumTasks; ++t) {
      auto idx = (tasks == t).nonzero().squeeze(1);
      if (idx.numel() == 0) continue;
      auto part = encoders_[t]->forward(tokens.index_select(0, idx), lengths.index_select(0, idx));
      text.states = text.states.index_copy(0, idx, part.states);
      text.summary = text.summary.index_copy(0, idx, part.summary);
      text.mask = text.mask.index_copy(0, idx, part.mask);
    }
  }
  return {text.states, text_keys_->forward(text.states), text.mask, text.summary};
}

torch::Tensor RcmModelImpl::noAction(std::int64_t batch) const {
  return torch::zeros({batch, std::int64_t(inputDim())});
}

torch::Tensor RcmModelImpl::repeatOrientation(const torch::Tensor& x) const {
  const int k = config_.orientation_repeat;
  if (k == 1) return x;
  const int64_t last = x.dim() - 1, D = x.size(last) - 4;
  std::vector<int64_t> times(std::size_t(x.dim()), 1);
  times.back() = k;
  return torch::cat({x.narrow(last, 0, D), x.narrow(last, D, 4).repeat(times)}, last);
}

LstmState RcmModelImpl::initialState(const EncodedInstructions& text) {
  LstmState s;
  auto h0 = torch::tanh(init_->forward(text.summary)).chunk(TrajectoryEncoderImpl::kLayers, 1);
  for (auto& h : h0) {
    s.h.push_back(h);
    s.c.push_back(torch::zeros_like(h));
  }
  return s;
}

RcmModelImpl::Views RcmModelImpl::prepare(const torch::Tensor& views_in, const torch::Tensor& candidates_in) {
  Views v;
  v.views = feature_dropout_->forward(repeatOrientation(views_in));
  v.keys = view_keys_->forward(v.views);  // [..., 36, A], shared by both visual attentions
  v.candidates = repeatOrientation(candidates_in);
  return v;
}

void RcmModelImpl::advance(LstmState& state, const torch::Tensor& prev_action, const torch::Tensor& keys,
                           const torch::Tensor& views) {
  auto attended = view_attention_->forward(state.top(), keys, views).context;
  auto input = config_.prev_action_input ? torch::cat({attended, prev_action}, 1) : attended;
  state = trajectory_->forward(input, state);
}

StepOutput RcmModelImpl::readout(const EncodedInstructions& text, const torch::Tensor& h, const Views& v,
                                 const torch::Tensor& candidates_in, const torch::Tensor& mask) {
  // Per-episode tensors [B, ...] broadcast over the steps of [T, B, ...].
  const bool over_time = h.dim() == 3;
  auto per_episode = [&](const torch::Tensor& x) { return over_time ? x.unsqueeze(0) : x; };
  auto c_text =
      text_attention_->forward(h, per_episode(text.keys), per_episode(text.states), per_episode(text.mask)).context;
  auto c_visual = visual_attention_->forward(c_text, v.keys, v.views).context;
  StepOutput out;
  torch::Tensor arrangement;
  if (config_.candidate_context) {
    const auto K = candidates_in.size(-2);
    auto orientation = candidates_in.narrow(-1, candidates_in.size(-1) - 4, 2).reshape({-1, K, 2});
    auto shape = candidates_in.sizes().vec();
    shape.back() = 4;
    arrangement = candidateArrangement(orientation, mask.reshape({-1, K})).view(shape);
  }
  out.logits = predictor_->forward(torch::cat({h, c_text, c_visual}, -1), v.candidates, mask, arrangement);
  out.log_probs = torch::log_softmax(out.logits, -1);
  out.h = h;
  out.value = value_->forward(h.detach()).squeeze(-1);
  if (env_classifier_) out.env_logits = env_classifier_->forward(h);
  return out;
}

StepOutput RcmModelImpl::step(const EncodedInstructions& text, LstmState& state, const torch::Tensor& prev_action,
                              const torch::Tensor& views_in, const torch::Tensor& candidates_in,
                              const torch::Tensor& mask) {
  const Views v = prepare(views_in, candidates_in);
  advance(state, prev_action, v.keys, v.views);
  return readout(text, state.top(), v, candidates_in, mask);
}

UnrolledOutput RcmModelImpl::unroll(const EncodedInstructions& text, const torch::Tensor& views_in,
                                    const torch::Tensor& candidates_in, const torch::Tensor& mask,
                                    const torch::Tensor& actions) {
  const int64_t T = views_in.size(0), B = views_in.size(1);
  EMNAV_CHECK(T >= 1, "unroll: no steps");
  EMNAV_CHECK(candidates_in.size(0) == T && mask.size(0) == T && actions.size(0) == T && actions.size(1) == B,
              "unroll: views, candidates, mask and actions disagree on [T, B]");
  const Views v = prepare(views_in, candidates_in);
  // Step t's previous action is step t-1's choice; step 0's is noAction().
  torch::Tensor prev;
  if (config_.prev_action_input) {
    auto chosen = actionFeature(candidates_in.flatten(0, 1), actions.flatten()).view({T, B, -1});
    prev = torch::cat({noAction(B).unsqueeze(0), chosen.narrow(0, 0, T - 1)}, 0);
  }
  // unbind, not indexing: its backward stacks the steps' gradients once, where each index's
  // backward would zero and add a tensor the size of all steps. The previous actions go to the
  // replay whole: their part of the cells' input is one product over all steps.
  const auto keys = v.keys.unbind(0), views = v.views.unbind(0);
  LstmState state = initialState(text);
  auto cells = trajectory_->replay(T, B, prev);
  std::vector<torch::Tensor> tops;
  for (int64_t t = 0; t < T; ++t) {
    state = cells.step(view_attention_->forward(state.top(), keys[t], views[t]).context, state);
    tops.push_back(state.top());
  }
  const StepOutput r = readout(text, torch::stack(tops), v, candidates_in, mask);
  return {r.log_probs, r.value, r.env_logits};
}

torch::Tensor RcmModelImpl::actionFeature(const torch::Tensor& candidates, const torch::Tensor& actions) const {
  auto u = predictor_->withStop(repeatOrientation(candidates));  // [B, K, inputDim()]
  auto idx = actions.view({-1, 1, 1}).expand({-1, 1, u.size(2)});
  return u.gather(1, idx).squeeze(1);
}

double stepMultiplyAdds(const ModelConfig& c, int K, int L) {
  const double F = c.inputDim(), H = c.decoder_hidden, A = c.attention_dim, E2 = 2.0 * c.encoder_hidden;
  const double in = c.prev_action_input ? 2 * F : F;
  double m = 0;
  m += kNumViews * F * A;                     // view keys
  m += 2 * (H * A + kNumViews * (A + F));     // view attention (query, scores, context)
  m += 4 * H * (in + H) + 4 * H * (H + H);    // two LSTM cells
  m += H * A + L * (A + E2);                  // text attention
  m += E2 * A + kNumViews * (A + F);          // visual attention
  m += (H + E2 + F) * A + K * F * A + K * A;  // action predictor
  if (c.candidate_context) m += K * 4 * A;
  if (c.env_loss != EnvLoss::kNone) m += H * c.classifier_hidden + c.classifier_hidden * c.num_houses;
  return m;
}

double encoderMultiplyAdds(const ModelConfig& c, double tokens) {
  const double E = c.embedding_dim, H = c.encoder_hidden, A = c.attention_dim;
  const double layer0 = 2 * 4 * H * (E + H), layer1 = 2 * 4 * H * (2 * H + H);  // both directions
  return tokens * (layer0 + layer1 + 2 * H * A);
}

}  // namespace emnav::agent
