// Configuration of the agent as plain structs with defaults (DESIGN.md): filled from the
// command line or a JSON file; the run writes what it used next to its outputs.
#pragma once

#include "assets/core/config_fields.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace emnav::agent {

enum class EnvLoss : std::uint8_t {
  kAgnostic,  // classifier behind a gradient reversal layer (EnvAg)
  kAware,     // same classifier, gradient passed unchanged (the paper's ablation)
  kNone,
};
const char* envLossName(EnvLoss e);
EnvLoss parseEnvLoss(const std::string& name);  // throws emnav::Error
std::vector<std::string> envLossNames();
// EnvLoss as a config field (config_fields.h): written and read by name.
inline std::string fieldText(EnvLoss e) { return envLossName(e); }
inline void parseField(const std::string& name, EnvLoss& e) { e = parseEnvLoss(name); }
inline std::vector<std::string> fieldChoices(EnvLoss) { return envLossNames(); }

struct ModelConfig {
  std::string preset = "small";
  int vocab_size = 0;     // including <pad> (0) and <unk> (1)
  int feature_dim = 132;  // per view: CNN feature + 4 orientation values
  int embedding_dim = 64;
  int encoder_hidden = 64;      // per direction of the 2-layer biLSTM
  int decoder_hidden = 128;     // 2-layer trajectory LSTM
  int attention_dim = 64;       // cross-modal attention size
  int classifier_hidden = 128;  // environment classifier MLP
  int num_houses = 1;           // environment classifier outputs
  bool separate_encoders = false;
  // RCM feeds the previous action's feature to the trajectory LSTM next to the attended
  // view; without it the LSTM cannot tell which way it went.
  bool prev_action_input = true;
  // The 4 orientation values of every view and candidate are repeated this many times inside
  // the model (R2R-EnvDrop's 128-d angle feature is [sin, cos, sin, cos] x 32). The information
  // is the same; with Adam every copy's weights move at the full rate, so the orientation
  // pathway, which "turn left" and "the left one" must use, learns that many times faster.
  int orientation_repeat = 1;
  // Not in the paper: the action predictor also sees where each candidate lies among the
  // others (candidate_arrangement.h), for "take the leftmost way". Off = the paper's scores.
  bool candidate_context = false;
  // Width of a view / candidate / previous-action feature inside the model.
  int inputDim() const { return feature_dim + 4 * (orientation_repeat - 1); }
  EnvLoss env_loss = EnvLoss::kAgnostic;
  double grl_lambda = 1.3;
  double dropout = 0.0;
  // --finetune-vision: the model owns the view CNN, loaded from `vision_model` (vision.pt,
  // vision_net.h), and computes the CNN part of every view and candidate feature from the
  // observations' images in the forward pass, so the policy's loss trains it. feature_dim
  // must then be the CNN's feature_dim + 4.
  bool finetune_vision = false;
  std::string vision_model;

  // "paper": embedding 300, biLSTM 256/dir, LSTM 512, attention 128, features 2048+4.
  // "small" (CPU default): embedding 64, biLSTM 64, LSTM 128, attention 64, features 128+4.
  static ModelConfig fromPreset(const std::string& name);  // throws emnav::Error on unknown names
  // Sets `preset` and the sizes it decides (feature_dim, embedding_dim, encoder_hidden,
  // decoder_hidden, attention_dim); the other fields stay. Throws emnav::Error on unknown names.
  void applyPreset(const std::string& name);
};

struct LearnerConfig {
  double learning_rate = 1e-3;
  // Linear decay from learning_rate at iteration 0 to lr_final_fraction x learning_rate at
  // iteration lr_decay_iterations, constant after; 0 iterations = a constant rate. A function
  // of the iteration only, so a resumed run follows the same schedule.
  int lr_decay_iterations = 0;
  double lr_final_fraction = 1.0;
  double learningRateAt(std::int64_t iteration) const;
  double gamma = 0.9;      // discount of the shaped rewards
  double bc_weight = 1.0;  // behaviour cloning on teacher-forced trajectories
  // Behaviour cloning on the sampled trajectories too: at each state the policy reached, the
  // demonstrated action (reference path while on it, else the shortest way to the goal), as in
  // DAgger / R2R "student forcing". 0 = sampled trajectories learn from REINFORCE only.
  double sampled_bc_weight = 0.0;
  double rl_weight = 1.0;     // REINFORCE on sampled trajectories
  double value_weight = 0.5;  // baseline (value head) regression
  double env_weight = 1.0;    // environment classifier loss
  double entropy_weight = 0.0;
  double max_grad_norm = 40.0;  // 0 = no clipping
  // Truncated importance weights min(1, pi/mu) on the policy gradient, so a learner that is
  // ahead of its actors stays unbiased-ish (1 in one process: actor and learner agree).
  double max_importance = 1.0;
  // V-trace (agent/train/vtrace.h) instead of Monte Carlo returns: value targets v_s and advantages
  // rho_s (r_s + gamma v_{s+1} - V(x_s)), with rho_bar = max_importance and c_bar = trace_clip.
  // Equal to Monte Carlo when the actors' policy is the learner's (one process); it corrects
  // the lag of actors that run a stale copy (issue #20's actor-learner).
  bool vtrace = false;
  double trace_clip = 1.0;
  // finetune_vision only: recompute each step's CNN in the backward pass instead of keeping
  // every step's CNN activations (learner.cpp). Batch 32, 64x48 views: 0.94 vs 1.36 GB peak
  // RSS, 8-40 % slower per iteration (docs/results/agent-notebook.md); worth it for long episodes or big batches.
  bool checkpoint_vision = false;
};

struct TrainConfig {
  ModelConfig model;
  LearnerConfig learner;
  int batch_size = 32;
  double teacher_fraction = 0.5;  // part of each batch that is teacher-forced
  int max_steps = 15;             // decoding cap per episode
  std::uint64_t seed = 1;
  int threads = 2;  // torch::set_num_threads (per worker)
  // Data-parallel workers (threads), each running its contiguous shard of the batch on its
  // own actor and model replica; gradients are averaged before one Adam step. 1 is the
  // single-threaded loop; different counts give different (equally valid) runs.
  int workers = 1;
};

// The fields of each config, once (config_fields.h): JSON key, and the `emnav train` flag where
// it has one. ModelConfig's preset is listed first, so that a file's explicit sizes override
// the preset's.
template <class V>
void visitFields(V& v, ModelConfig& c) {
  v("preset", c.preset, Flag("--preset", "model sizes: small (CPU) or paper").choices({"small", "paper"}));
  v("vocab_size", c.vocab_size, Flag::jsonOnly().nonNegative());
  v("feature_dim", c.feature_dim, Flag::jsonOnly().above(4));  // more than the 4 orientation values
  v("embedding_dim", c.embedding_dim, Flag::jsonOnly().positive());
  v("encoder_hidden", c.encoder_hidden, Flag::jsonOnly().positive());
  v("decoder_hidden", c.decoder_hidden, Flag::jsonOnly().positive());
  v("attention_dim", c.attention_dim, Flag::jsonOnly().positive());
  v("classifier_hidden", c.classifier_hidden, Flag::jsonOnly().positive());
  v("num_houses", c.num_houses, Flag::jsonOnly().positive());
  v("separate_encoders", c.separate_encoders, Flag("--separate-encoders", "one language encoder per task (ablation)"));
  v("prev_action_input", c.prev_action_input);
  v("orientation_repeat", c.orientation_repeat,
    Flag("--orientation-repeat",
         "copies of the 4 orientation values inside the model (R2R-EnvDrop: 32); same "
         "information, faster-learning turns")
        .positive());
  v("candidate_context", c.candidate_context,
    Flag("--candidate-context",
         "not in the paper: the action scores also see where each direction lies among the "
         "others (for \"take the leftmost way\"; agent/model/candidate_arrangement.h)"));
  v("env_loss", c.env_loss, Flag("--env-loss", "environment classifier: agnostic (gradient reversal), aware, none"));
  v("grl_lambda", c.grl_lambda);
  v("dropout", c.dropout,
    Flag("--dropout", "dropout on the word embeddings, the view features and between LSTM layers (training only)")
        .range(0.0, 0.95));
  v("finetune_vision", c.finetune_vision);
  v("vision_model", c.vision_model);
}

template <class V>
void visitFields(V& v, LearnerConfig& c) {
  v("learning_rate", c.learning_rate, Flag("--lr", "Adam learning rate").positive());
  v("lr_decay_iterations", c.lr_decay_iterations,
    Flag("--lr-decay-iterations", "iterations over which --lr-final is reached (default: --iterations)")
        .nonNegative()
        .noDefault());
  v("lr_final_fraction", c.lr_final_fraction,
    Flag("--lr-final", "decay the learning rate linearly to this fraction of --lr at the last iteration (1 = constant)")
        .above(0.0)
        .atMost(1.0));
  v("gamma", c.gamma, Flag::jsonOnly().range(0.0, 1.0));
  v("bc_weight", c.bc_weight);
  v("sampled_bc_weight", c.sampled_bc_weight,
    Flag("--sampled-bc-weight",
         "behaviour cloning on the sampled part too: the demonstrated action at each state "
         "the policy reached (0 = REINFORCE only)"));
  v("rl_weight", c.rl_weight);
  v("value_weight", c.value_weight);
  v("env_weight", c.env_weight);
  v("entropy_weight", c.entropy_weight);
  v("max_grad_norm", c.max_grad_norm);
  v("max_importance", c.max_importance,
    Flag("--max-importance", "truncation of the importance weights pi/mu on the policy gradient (V-trace's rho bar)")
        .range(1e-6, 1e6));
  v("vtrace", c.vtrace, Flag("--vtrace", "V-trace targets and advantages (IMPALA) instead of Monte Carlo returns"));
  v("trace_clip", c.trace_clip, Flag("--trace-clip", "V-trace's c bar: truncation of the traces").range(1e-6, 1e6));
  v("checkpoint_vision", c.checkpoint_vision);
}

template <class V>
void visitFields(V& v, TrainConfig& c) {
  v.object("model", c.model);
  v.object("learner", c.learner);
  v("batch_size", c.batch_size, Flag("--batch-size", "episodes per iteration").positive());
  v("teacher_fraction", c.teacher_fraction,
    Flag("--teacher-fraction", "part of each batch teacher-forced on the demonstration (the rest sampled, REINFORCE)")
        .range(0.0, 1.0));
  v("max_steps", c.max_steps, Flag("--max-steps", "decisions per episode at most").positive());
  v("seed", c.seed, Flag("--seed", "seed of the parameters, samplers and mixture"));
  v("threads", c.threads, Flag("--threads", "LibTorch threads (per worker)").positive());
  v("workers", c.workers,
    Flag("--workers",
         "data-parallel worker threads, each with its shard of the batch and a model replica (2 uses "
         "both cores of a 2-core machine; a different count gives a different run)")
        .positive());
}

nlohmann::json toJson(const ModelConfig& c);
nlohmann::json toJson(const LearnerConfig& c);
nlohmann::json toJson(const TrainConfig& c);
// Missing keys keep their defaults; unknown keys and bad values throw emnav::Error naming `where`.
ModelConfig modelConfigFromJson(const nlohmann::json& j, const std::string& where);
LearnerConfig learnerConfigFromJson(const nlohmann::json& j, const std::string& where);
TrainConfig trainConfigFromJson(const nlohmann::json& j, const std::string& where);
// The same readers by type, for the field lists' nested configs (JsonReader::object).
inline void fromJson(const nlohmann::json& j, const std::string& where, ModelConfig& c) {
  c = modelConfigFromJson(j, where);
}
inline void fromJson(const nlohmann::json& j, const std::string& where, LearnerConfig& c) {
  c = learnerConfigFromJson(j, where);
}
inline void fromJson(const nlohmann::json& j, const std::string& where, TrainConfig& c) {
  c = trainConfigFromJson(j, where);
}

}  // namespace emnav::agent
