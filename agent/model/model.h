// The RCM agent of Wang et al. (ECCV 2020, section 4): language encoder(s), trajectory
// encoder over attended views, cross-modal attention, action predictor, a value head for the
// REINFORCE baseline, and the environment classifier (behind a GRL when environment-agnostic).
// Environment-agnostic: nothing here knows about houses beyond the classifier's label count.
#pragma once

#include "agent/formats/config.h"
#include "agent/model/action_predictor.h"
#include "agent/model/attention.h"
#include "agent/model/batch.h"
#include "agent/model/env_classifier.h"
#include "agent/model/language_encoder.h"
#include "agent/model/trajectory_encoder.h"
#include "agent/model/vision_net.h"

#include <torch/torch.h>

namespace emnav::agent {

struct EncodedInstructions {
  torch::Tensor states;   // [B, L, 2E]
  torch::Tensor keys;     // [B, L, A] states projected for attention, once per episode
  torch::Tensor mask;     // [B, L] bool
  torch::Tensor summary;  // [B, 2E]
};

struct StepOutput {
  torch::Tensor logits;      // [B, K], -inf where not navigable
  torch::Tensor log_probs;   // [B, K]
  torch::Tensor h;           // [B, H] z_t, the trajectory encoder's top state
  torch::Tensor value;       // [B] baseline (computed on a detached h_t)
  torch::Tensor env_logits;  // [B, houses]; undefined when env_loss == none
};

// unroll()'s outputs: StepOutput's over [T, B] instead of [B].
struct UnrolledOutput {
  torch::Tensor log_probs;   // [T, B, K]
  torch::Tensor value;       // [T, B]
  torch::Tensor env_logits;  // [T, B, houses]; undefined when env_loss == none
};

struct ViewInputs {
  torch::Tensor views;       // [B, 36, F]
  torch::Tensor candidates;  // [B, K, F]
};

class RcmModelImpl : public torch::nn::Module {
 public:
  explicit RcmModelImpl(const ModelConfig& config);
  const ModelConfig& config() const { return config_; }
  // Width of a view / candidate / previous-action feature inside the model: feature_dim with
  // the orientation repeated orientation_repeat times.
  int inputDim() const { return config_.inputDim(); }
  // The previous action's feature before the first step: zeros [B, inputDim()].
  torch::Tensor noAction(std::int64_t batch) const;

  // tokens [B, L] int64 (0-padded), lengths [B] int64, tasks [B] int64 (Task values).
  EncodedInstructions encode(const torch::Tensor& tokens, const torch::Tensor& lengths, const torch::Tensor& tasks);
  LstmState initialState(const EncodedInstructions& text);
  // One decision. prev_action [B, inputDim()] (noAction() at t = 0, then actionFeature()),
  // views [B, 36, F], candidates [B, K, F], mask [B, K] bool. Advances `state`.
  StepOutput step(const EncodedInstructions& text, LstmState& state, const torch::Tensor& prev_action,
                  const torch::Tensor& views, const torch::Tensor& candidates, const torch::Tensor& mask);
  // The feature fed back after choosing `actions` [B] int64 (the stop embedding included).
  torch::Tensor actionFeature(const torch::Tensor& candidates, const torch::Tensor& actions) const;
  // The learner's replay of recorded trajectories: step() T times from initialState(text),
  // feeding back actionFeature() of `actions` [T, B] int64. views [T, B, 36, F], candidates
  // [T, B, K, F], mask [T, B, K]. Only the recurrence (the view attention, whose query is the
  // previous state, and the trajectory LSTM) runs step by step; the view keys, the previous
  // actions' features and everything that only reads the states (text and visual attention,
  // action scores, value, environment classifier) run once over all T * B rows, so an
  // iteration has far fewer, larger operators.
  UnrolledOutput unroll(const EncodedInstructions& text, const torch::Tensor& views, const torch::Tensor& candidates,
                        const torch::Tensor& mask, const torch::Tensor& actions);

  // What step() gets as views and candidates. Cached features: the batch's tensors as they are.
  // finetune_vision: the first D values of every view and candidate replaced by the CNN's
  // features of the batch's images (collated with_images), computed here once per distinct
  // viewpoint so that the loss reaches the CNN; the 4 orientation values stay the batch's.
  ViewInputs viewInputs(const ObservationBatch& batch);
  // The same from features already computed: `features` [U, 36, D] = visionFeatures(batch.images).
  ViewInputs viewInputs(const ObservationBatch& batch, const torch::Tensor& features);
  // The CNN on uint8 images [U, 36, H, W, 3] -> [U, 36, D] (finetune_vision only).
  torch::Tensor visionFeatures(const torch::Tensor& images);
  VisionNet vision() const { return vision_; }  // null unless finetune_vision
  // The CNN always stays in inference mode (its normalisation statistics stay the pre-trained
  // ones, so actor and learner see the same features); its parameters still learn.
  void train(bool on = true) override;

 private:
  // [..., F] -> [..., inputDim()]: the orientation values repeated (identity when 1).
  torch::Tensor repeatOrientation(const torch::Tensor& x) const;
  // step() in three parts; unroll() shares prepare() and readout(), and runs the recurrence
  // through the trajectory encoder's replay. Leading dimensions [B] or [T, B].
  struct Views {
    torch::Tensor views, keys, candidates;  // inside the model: repeated orientation, dropout
  };
  Views prepare(const torch::Tensor& views, const torch::Tensor& candidates);
  // The recurrence: one decision's LSTM update from the previous state (leading dims [B]).
  void advance(LstmState& state, const torch::Tensor& prev_action, const torch::Tensor& keys,
               const torch::Tensor& views);
  // What reads the top state h [..., H]: scores, value, environment logits.
  StepOutput readout(const EncodedInstructions& text, const torch::Tensor& h, const Views& v,
                     const torch::Tensor& candidates_in, const torch::Tensor& mask);

  ModelConfig config_;
  std::vector<LanguageEncoder> encoders_;  // one, or one per task when separate_encoders
  torch::nn::Linear text_keys_{nullptr}, view_keys_{nullptr}, init_{nullptr};
  DotAttention view_attention_{nullptr}, text_attention_{nullptr}, visual_attention_{nullptr};
  TrajectoryEncoder trajectory_{nullptr};
  ActionPredictor predictor_{nullptr};
  torch::nn::Linear value_{nullptr};
  EnvClassifier env_classifier_{nullptr};
  torch::nn::Dropout feature_dropout_{nullptr};
  VisionNet vision_{nullptr};  // "vision.*", registered last so the other modules' init is unchanged
};
TORCH_MODULE(RcmModel);

// Multiply-adds of one decision step for one sample (the bench's FLOP accounting).
double stepMultiplyAdds(const ModelConfig& c, int num_candidates, int text_length);
// Multiply-adds of encoding one instruction of `tokens` real tokens: the 2-layer biLSTM
// (input and recurrent products) and the text keys. Per episode, not per step: with 80-token
// dialogs it is more than all of an episode's decisions.
double encoderMultiplyAdds(const ModelConfig& c, double tokens);

}  // namespace emnav::agent
