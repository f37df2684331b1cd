#include "agent/config.h"

#include "agent/env_interface.h"
#include "assets/core/json_fields.h"
#include "assets/core/error.h"

#include <algorithm>
#include <set>

namespace emnav::agent {

const char* envLossName(EnvLoss e) {
  switch (e) {
    case EnvLoss::kAgnostic: return "agnostic";
    case EnvLoss::kAware: return "aware";
    case EnvLoss::kNone: return "none";
  }
  return "?";
}

EnvLoss parseEnvLoss(const std::string& name) {
  if (name == "agnostic") return EnvLoss::kAgnostic;
  if (name == "aware") return EnvLoss::kAware;
  if (name == "none") return EnvLoss::kNone;
  throw Error("--env-loss", "expected agnostic, aware or none, got '" + name + "'");
}

const char* taskName(Task t) { return t == Task::kVln ? "vln" : "ndh"; }

Task parseTask(const std::string& name) {
  if (name == "vln") return Task::kVln;
  if (name == "ndh") return Task::kNdh;
  throw Error("task", "expected vln or ndh, got '" + name + "'");
}

ModelConfig ModelConfig::fromPreset(const std::string& name) {
  ModelConfig c;
  c.preset = name;
  if (name == "small") return c;
  if (name == "paper") {
    c.feature_dim = 2048 + 4;
    c.embedding_dim = 300;
    c.encoder_hidden = 256;
    c.decoder_hidden = 512;
    c.attention_dim = 128;
    return c;
  }
  throw Error("--preset", "expected small or paper, got '" + name + "'");
}

nlohmann::json toJson(const ModelConfig& c) {
  return {{"preset", c.preset},
          {"vocab_size", c.vocab_size},
          {"feature_dim", c.feature_dim},
          {"embedding_dim", c.embedding_dim},
          {"encoder_hidden", c.encoder_hidden},
          {"decoder_hidden", c.decoder_hidden},
          {"attention_dim", c.attention_dim},
          {"classifier_hidden", c.classifier_hidden},
          {"num_houses", c.num_houses},
          {"separate_encoders", c.separate_encoders},
          {"prev_action_input", c.prev_action_input},
          {"orientation_repeat", c.orientation_repeat},
          {"candidate_context", c.candidate_context},
          {"env_loss", envLossName(c.env_loss)},
          {"grl_lambda", c.grl_lambda},
          {"dropout", c.dropout},
          {"finetune_vision", c.finetune_vision},
          {"vision_model", c.vision_model}};
}

double LearnerConfig::learningRateAt(std::int64_t iteration) const {
  if (lr_decay_iterations <= 0) return learning_rate;
  const double t = std::min(1.0, double(std::max<std::int64_t>(0, iteration)) / double(lr_decay_iterations));
  return learning_rate * (1.0 - t * (1.0 - lr_final_fraction));
}

nlohmann::json toJson(const LearnerConfig& c) {
  return {{"learning_rate", c.learning_rate}, {"lr_decay_iterations", c.lr_decay_iterations},
          {"lr_final_fraction", c.lr_final_fraction}, {"gamma", c.gamma},
          {"bc_weight", c.bc_weight},         {"sampled_bc_weight", c.sampled_bc_weight},         {"rl_weight", c.rl_weight},
          {"value_weight", c.value_weight},   {"env_weight", c.env_weight},
          {"entropy_weight", c.entropy_weight}, {"max_grad_norm", c.max_grad_norm},
          {"max_importance", c.max_importance}, {"checkpoint_vision", c.checkpoint_vision}};
}

nlohmann::json toJson(const TrainConfig& c) {
  return {{"model", toJson(c.model)},           {"learner", toJson(c.learner)},
          {"batch_size", c.batch_size},         {"teacher_fraction", c.teacher_fraction},
          {"max_steps", c.max_steps},           {"seed", c.seed},
          {"threads", c.threads},               {"workers", c.workers}};
}

ModelConfig modelConfigFromJson(const nlohmann::json& j, const std::string& where) {
  ModelConfig c;
  if (j.contains("preset") && j.at("preset").is_string()) c = ModelConfig::fromPreset(j.at("preset").get<std::string>());
  JsonFields r(j, where);
  std::string env_loss = envLossName(c.env_loss);
  r.get("preset", c.preset);
  r.get("vocab_size", c.vocab_size);
  r.get("feature_dim", c.feature_dim);
  r.get("embedding_dim", c.embedding_dim);
  r.get("encoder_hidden", c.encoder_hidden);
  r.get("decoder_hidden", c.decoder_hidden);
  r.get("attention_dim", c.attention_dim);
  r.get("classifier_hidden", c.classifier_hidden);
  r.get("num_houses", c.num_houses);
  r.get("separate_encoders", c.separate_encoders);
  r.get("prev_action_input", c.prev_action_input);
  r.get("orientation_repeat", c.orientation_repeat);
  r.get("candidate_context", c.candidate_context);
  r.get("env_loss", env_loss);
  r.get("grl_lambda", c.grl_lambda);
  r.get("dropout", c.dropout);
  r.get("finetune_vision", c.finetune_vision);
  r.get("vision_model", c.vision_model);
  r.finish();
  c.env_loss = parseEnvLoss(env_loss);
  for (int v : {c.feature_dim, c.embedding_dim, c.encoder_hidden, c.decoder_hidden, c.attention_dim,
                c.classifier_hidden, c.num_houses, c.orientation_repeat})
    if (v <= 0) throw Error(where, "model sizes, num_houses and orientation_repeat must be positive");
  if (c.feature_dim <= 4) throw Error(where, "feature_dim must exceed the 4 orientation values");
  if (c.dropout < 0 || c.dropout >= 1) throw Error(where, "dropout must be in [0, 1)");
  if (c.finetune_vision && c.vision_model.empty())
    throw Error(where, "finetune_vision needs vision_model (the CNN's vision.pt)");
  return c;
}

LearnerConfig learnerConfigFromJson(const nlohmann::json& j, const std::string& where) {
  LearnerConfig c;
  JsonFields r(j, where);
  r.get("learning_rate", c.learning_rate);
  r.get("lr_decay_iterations", c.lr_decay_iterations);
  r.get("lr_final_fraction", c.lr_final_fraction);
  r.get("gamma", c.gamma);
  r.get("bc_weight", c.bc_weight);
  r.get("sampled_bc_weight", c.sampled_bc_weight);
  r.get("rl_weight", c.rl_weight);
  r.get("value_weight", c.value_weight);
  r.get("env_weight", c.env_weight);
  r.get("entropy_weight", c.entropy_weight);
  r.get("max_grad_norm", c.max_grad_norm);
  r.get("max_importance", c.max_importance);
  r.get("checkpoint_vision", c.checkpoint_vision);
  r.finish();
  if (c.learning_rate <= 0) throw Error(where, "learning_rate must be positive");
  if (c.lr_decay_iterations < 0) throw Error(where, "lr_decay_iterations must not be negative");
  if (!(c.lr_final_fraction > 0 && c.lr_final_fraction <= 1)) throw Error(where, "lr_final_fraction must be in (0, 1]");
  if (c.gamma < 0 || c.gamma > 1) throw Error(where, "gamma must be in [0, 1]");
  return c;
}

TrainConfig trainConfigFromJson(const nlohmann::json& j, const std::string& where) {
  TrainConfig c;
  JsonFields r(j, where);
  if (auto* m = r.sub("model")) c.model = modelConfigFromJson(*m, where + ": model");
  if (auto* l = r.sub("learner")) c.learner = learnerConfigFromJson(*l, where + ": learner");
  r.get("batch_size", c.batch_size);
  r.get("teacher_fraction", c.teacher_fraction);
  r.get("max_steps", c.max_steps);
  r.get("seed", c.seed);
  r.get("threads", c.threads);
  r.get("workers", c.workers);
  r.finish();
  if (c.batch_size <= 0) throw Error(where, "batch_size must be positive");
  if (c.teacher_fraction < 0 || c.teacher_fraction > 1) throw Error(where, "teacher_fraction must be in [0, 1]");
  if (c.max_steps <= 0) throw Error(where, "max_steps must be positive");
  if (c.threads <= 0) throw Error(where, "threads must be positive");
  if (c.workers <= 0 || c.workers > c.batch_size) throw Error(where, "workers must be between 1 and batch_size");
  return c;
}

}  // namespace emnav::agent
