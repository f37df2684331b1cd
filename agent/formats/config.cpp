#include "agent/formats/config.h"
#include "agent/formats/lr_schedule.h"

#include "agent/formats/env_interface.h"
#include "assets/core/error.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace emnav::agent {

namespace {

// The environment losses by name: one table for the names, parsing and the --env-loss choices.
constexpr std::pair<EnvLoss, const char*> kEnvLosses[] = {
    {EnvLoss::kAgnostic, "agnostic"}, {EnvLoss::kAware, "aware"}, {EnvLoss::kNone, "none"}};

}  // namespace

const char* envLossName(EnvLoss e) {
  for (const auto& [value, name] : kEnvLosses)
    if (value == e) return name;
  return "?";
}

EnvLoss parseEnvLoss(const std::string& name) {
  std::string expected;
  for (std::size_t i = 0; i < std::size(kEnvLosses); ++i) {
    if (name == kEnvLosses[i].second) return kEnvLosses[i].first;
    expected += (i == 0 ? "" : i + 1 == std::size(kEnvLosses) ? " or " : ", ") + std::string(kEnvLosses[i].second);
  }
  throw Error("--env-loss", "expected " + expected + ", got '" + name + "'");
}

std::vector<std::string> envLossNames() {
  std::vector<std::string> out;
  for (const auto& [value, name] : kEnvLosses) out.push_back(name);
  return out;
}

const char* taskName(Task t) { return t == Task::kVln ? "vln" : "ndh"; }

Task parseTask(const std::string& name) {
  if (name == "vln") return Task::kVln;
  if (name == "ndh") return Task::kNdh;
  throw Error("task", "expected vln or ndh, got '" + name + "'");
}

ModelConfig ModelConfig::fromPreset(const std::string& name) {
  ModelConfig c;
  c.applyPreset(name);
  return c;
}

void ModelConfig::applyPreset(const std::string& name) {
  ModelConfig sizes;  // "small": the defaults
  if (name == "paper") {
    sizes.feature_dim = 2048 + 4;
    sizes.embedding_dim = 300;
    sizes.encoder_hidden = 256;
    sizes.decoder_hidden = 512;
    sizes.attention_dim = 128;
  } else if (name != "small") {
    throw Error("--preset", "expected small or paper, got '" + name + "'");
  }
  preset = name;
  feature_dim = sizes.feature_dim, embedding_dim = sizes.embedding_dim, encoder_hidden = sizes.encoder_hidden;
  decoder_hidden = sizes.decoder_hidden, attention_dim = sizes.attention_dim;
}

nlohmann::json toJson(const ModelConfig& c) { return fieldsToJson(c); }

double LearnerConfig::learningRateAt(std::int64_t iteration) const {
  return linearDecay(learning_rate, lr_final_fraction, iteration, lr_decay_iterations);
}

nlohmann::json toJson(const LearnerConfig& c) { return fieldsToJson(c); }

nlohmann::json toJson(const TrainConfig& c) { return fieldsToJson(c); }

ModelConfig modelConfigFromJson(const nlohmann::json& j, const std::string& where) {
  ModelConfig c;
  // The preset's sizes first, so that the file's own sizes override them. An unknown name is
  // an error naming the file here (applyPreset's names the flag: found by fuzz_run_config).
  if (j.contains("preset") && j.at("preset").is_string()) {
    const std::string name = j.at("preset").get<std::string>();
    if (name != "small" && name != "paper") throw Error(where, "preset: expected small or paper, got '" + name + "'");
    c.applyPreset(name);
  }
  readFields(j, where, c);
  if (c.finetune_vision && c.vision_model.empty())
    throw Error(where, "finetune_vision needs vision_model (the CNN's vision.pt)");
  return c;
}

LearnerConfig learnerConfigFromJson(const nlohmann::json& j, const std::string& where) {
  LearnerConfig c;
  readFields(j, where, c);
  return c;
}

TrainConfig trainConfigFromJson(const nlohmann::json& j, const std::string& where) {
  TrainConfig c;
  readFields(j, where, c);
  if (c.workers > c.batch_size) throw Error(where, "workers must be between 1 and batch_size");
  return c;
}

}  // namespace emnav::agent
