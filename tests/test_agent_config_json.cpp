// Config JSON compatibility (assets/core/config_fields.h): toJson of a RunSpec (with its TrainConfig,
// ModelConfig and LearnerConfig) and of a VisionTrainConfig writes exactly what the code before
// the field lists wrote, key for key and type for type (old runs must still load and resume, a
// demo re-run must still find its stages up to date); reading it back gives the same config;
// and bad files give the same errors, naming the file and the entry.
#include "agent/formats/config.h"
#include "agent/formats/vision_config.h"
#include "agent/run/training_run.h"
#include "assets/core/error.h"
#include "tests/support/cli_runner.h"
#include "tests/support/error_of.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace emnav;
using namespace emnav::agent;
using emnav::test::errorOf;
using nlohmann::json;

namespace {

// What toJson wrote before the configs had field lists (generated with that code, commit
// 4805b96): RUN/config.json and the demo's stages.json hold these, so they must not change.
constexpr const char* kDefaultRunSpec = R"json({
  "checkpoint_every": 100,
  "eval_every": 200,
  "eval_splits": [
    "val_seen",
    "val_unseen"
  ],
  "features": "",
  "finetune_vision": false,
  "houses": "",
  "iterations": 2000,
  "log_every": 10,
  "max_tokens": 160,
  "ndh_inputs": "all",
  "ndh_newest_first": false,
  "ndh_reward": "room",
  "ndh_supervision": "trusted",
  "progress": true,
  "task_names": [
    "vln",
    "ndh"
  ],
  "tasks": "",
  "total_paths": 0,
  "train": {
    "batch_size": 32,
    "learner": {
      "bc_weight": 1.0,
      "checkpoint_vision": false,
      "entropy_weight": 0.0,
      "env_weight": 1.0,
      "gamma": 0.9,
      "learning_rate": 0.001,
      "lr_decay_iterations": 0,
      "lr_final_fraction": 1.0,
      "max_grad_norm": 40.0,
      "max_importance": 1.0,
      "rl_weight": 1.0,
      "sampled_bc_weight": 0.0,
      "trace_clip": 1.0,
      "value_weight": 0.5,
      "vtrace": false
    },
    "max_steps": 15,
    "model": {
      "attention_dim": 64,
      "candidate_context": false,
      "classifier_hidden": 128,
      "decoder_hidden": 128,
      "dropout": 0.0,
      "embedding_dim": 64,
      "encoder_hidden": 64,
      "env_loss": "agnostic",
      "feature_dim": 132,
      "finetune_vision": false,
      "grl_lambda": 1.3,
      "num_houses": 1,
      "orientation_repeat": 1,
      "preset": "small",
      "prev_action_input": true,
      "separate_encoders": false,
      "vision_model": "",
      "vocab_size": 0
    },
    "seed": 1,
    "teacher_fraction": 0.5,
    "threads": 2,
    "workers": 1
  },
  "view_images": "",
  "vision_model": "",
  "vln_fraction": -1.0,
  "vocab_min_count": 5
})json";
constexpr const char* kNonDefaultRunSpec = R"json({
  "checkpoint_every": 50,
  "eval_every": 250,
  "eval_splits": [
    "val_unseen",
    "train"
  ],
  "features": "/data/features.bin",
  "finetune_vision": true,
  "houses": "/data/houses",
  "iterations": 3000,
  "log_every": 5,
  "max_tokens": 80,
  "ndh_inputs": "t0,ai",
  "ndh_newest_first": true,
  "ndh_reward": "location",
  "ndh_supervision": "goal",
  "progress": false,
  "task_names": [
    "ndh"
  ],
  "tasks": "rel/tasks",
  "total_paths": 500,
  "train": {
    "batch_size": 16,
    "learner": {
      "bc_weight": 0.5,
      "checkpoint_vision": true,
      "entropy_weight": 0.01,
      "env_weight": 0.0,
      "gamma": 0.95,
      "learning_rate": 0.00025,
      "lr_decay_iterations": 3000,
      "lr_final_fraction": 0.1,
      "max_grad_norm": 0.0,
      "max_importance": 2.0,
      "rl_weight": 2.0,
      "sampled_bc_weight": 0.3,
      "trace_clip": 0.5,
      "value_weight": 0.25,
      "vtrace": true
    },
    "max_steps": 20,
    "model": {
      "attention_dim": 128,
      "candidate_context": true,
      "classifier_hidden": 96,
      "decoder_hidden": 512,
      "dropout": 0.25,
      "embedding_dim": 300,
      "encoder_hidden": 256,
      "env_loss": "aware",
      "feature_dim": 2052,
      "finetune_vision": true,
      "grl_lambda": 0.75,
      "num_houses": 48,
      "orientation_repeat": 32,
      "preset": "paper",
      "prev_action_input": false,
      "separate_encoders": true,
      "vision_model": "/data/vision.pt",
      "vocab_size": 1234
    },
    "seed": 12345678901234567,
    "teacher_fraction": 0.25,
    "threads": 3,
    "workers": 4
  },
  "view_images": "/data/views.bin",
  "vision_model": "/data/vision.pt",
  "vln_fraction": 0.4,
  "vocab_min_count": 2
})json";
constexpr const char* kDefaultVision = R"json({
  "batch_size": 64,
  "color_jitter": 0.25,
  "depth_weight": 1.0,
  "epochs": 15,
  "learning_rate": 0.002,
  "lr_final_fraction": 1.0,
  "max_views_per_epoch": 24000,
  "net": {
    "categories": [],
    "depth_cols": 4,
    "depth_rows": 3,
    "feature_dim": 128,
    "height": 48,
    "num_categories": 0,
    "num_room_types": 0,
    "room_types": [],
    "width": 64
  },
  "object_min_fraction": 0.01,
  "object_weight": 1.0,
  "progress": true,
  "room_view_min_fraction": 0.05,
  "room_weight": 1.0,
  "seed": 1,
  "shift_fraction": 0.0,
  "threads": 2,
  "torch_threads": 1,
  "vfov_degrees": 60.0,
  "view_room_weight": 0.0,
  "views_per_node": 8
})json";
constexpr const char* kNonDefaultVision = R"json({
  "batch_size": 16,
  "color_jitter": 0.5,
  "depth_weight": 0.5,
  "epochs": 3,
  "learning_rate": 0.001,
  "lr_final_fraction": 0.25,
  "max_views_per_epoch": 0,
  "net": {
    "categories": [
      "chair"
    ],
    "depth_cols": 3,
    "depth_rows": 2,
    "feature_dim": 64,
    "height": 24,
    "num_categories": 1,
    "num_room_types": 2,
    "room_types": [
      "kitchen",
      "bedroom"
    ],
    "width": 32
  },
  "object_min_fraction": 0.02,
  "object_weight": 2.0,
  "progress": false,
  "room_view_min_fraction": 0.1,
  "room_weight": 0.0,
  "seed": 7,
  "shift_fraction": 0.1,
  "threads": 4,
  "torch_threads": 2,
  "vfov_degrees": 75.5,
  "view_room_weight": 1.0,
  "views_per_node": 36
})json";

RunSpec nonDefaultSpec() {
  RunSpec s;
  s.houses = "/data/houses";
  s.tasks = "rel/tasks";
  s.features = "/data/features.bin";
  s.finetune_vision = true;
  s.vision_model = "/data/vision.pt";
  s.view_images = "/data/views.bin";
  ModelConfig& m = s.train.model;
  m = ModelConfig::fromPreset("paper");
  m.vocab_size = 1234;
  m.classifier_hidden = 96;
  m.num_houses = 48;
  m.separate_encoders = true;
  m.prev_action_input = false;
  m.orientation_repeat = 32;
  m.candidate_context = true;
  m.env_loss = EnvLoss::kAware;
  m.grl_lambda = 0.75;
  m.dropout = 0.25;
  m.finetune_vision = true;
  m.vision_model = "/data/vision.pt";
  LearnerConfig& l = s.train.learner;
  l.learning_rate = 2.5e-4;
  l.lr_decay_iterations = 3000;
  l.lr_final_fraction = 0.1;
  l.gamma = 0.95;
  l.bc_weight = 0.5;
  l.sampled_bc_weight = 0.3;
  l.vtrace = true, l.trace_clip = 0.5;
  l.rl_weight = 2.0;
  l.value_weight = 0.25;
  l.env_weight = 0.0;
  l.entropy_weight = 0.01;
  l.max_grad_norm = 0.0;
  l.max_importance = 2.0;
  l.checkpoint_vision = true;
  s.train.batch_size = 16;
  s.train.teacher_fraction = 0.25;
  s.train.max_steps = 20;
  s.train.seed = 12345678901234567ull;
  s.train.threads = 3;
  s.train.workers = 4;
  s.task_names = {"ndh"};
  s.ndh_inputs = "t0,ai";
  s.ndh_supervision = "goal";
  s.ndh_reward = "location";
  s.ndh_newest_first = true;
  s.vln_fraction = 0.4;
  s.total_paths = 500;
  s.iterations = 3000;
  s.eval_every = 250, s.checkpoint_every = 50, s.log_every = 5;
  s.eval_splits = {"val_unseen", "train"};
  s.max_tokens = 80;
  s.vocab_min_count = 2;
  s.progress = false;
  return s;
}

VisionTrainConfig nonDefaultVision() {
  VisionTrainConfig c;
  c.net.width = 32, c.net.height = 24, c.net.feature_dim = 64;
  c.net.num_room_types = 2, c.net.num_categories = 1;
  c.net.depth_rows = 2, c.net.depth_cols = 3;
  c.net.room_types = {"kitchen", "bedroom"};
  c.net.categories = {"chair"};
  c.epochs = 3, c.batch_size = 16, c.learning_rate = 1e-3, c.vfov_degrees = 75.5;
  c.seed = 7, c.threads = 4, c.torch_threads = 2, c.progress = false, c.views_per_node = 36;
  c.max_views_per_epoch = 0, c.lr_final_fraction = 0.25, c.shift_fraction = 0.1;
  c.color_jitter = 0.5, c.object_min_fraction = 0.02, c.room_view_min_fraction = 0.1;
  c.depth_weight = 0.5, c.object_weight = 2, c.room_weight = 0, c.view_room_weight = 1;
  return c;
}

}  // namespace

TEST(AgentConfigJson, RunSpecWritesTheJsonOldRunsHold) {
  EXPECT_EQ(toJson(RunSpec{}).dump(2), kDefaultRunSpec);
  EXPECT_EQ(toJson(nonDefaultSpec()).dump(2), kNonDefaultRunSpec);
  // The nested configs are the same objects on their own.
  const RunSpec s = nonDefaultSpec();
  const json old = json::parse(kNonDefaultRunSpec);
  EXPECT_EQ(toJson(s.train).dump(), old["train"].dump());
  EXPECT_EQ(toJson(s.train.model).dump(), old["train"]["model"].dump());
  EXPECT_EQ(toJson(s.train.learner).dump(), old["train"]["learner"].dump());
}

TEST(AgentConfigJson, RunSpecReadsBackWhatItWrote) {
  for (const RunSpec& s : {RunSpec{}, nonDefaultSpec()}) {
    const json j = toJson(s);
    EXPECT_EQ(toJson(runSpecFromJson(j, "run/config.json")).dump(), j.dump());
  }
  // The old files themselves, field by field where the types matter.
  const RunSpec back = runSpecFromJson(json::parse(kNonDefaultRunSpec), "run/config.json");
  EXPECT_EQ(back.houses, "/data/houses");
  EXPECT_EQ(back.tasks, "rel/tasks");
  EXPECT_EQ(back.train.model.env_loss, EnvLoss::kAware);
  EXPECT_EQ(back.train.model.feature_dim, 2052);
  EXPECT_EQ(back.train.seed, 12345678901234567ull);
  EXPECT_EQ(back.eval_splits, (std::vector<std::string>{"val_unseen", "train"}));
  EXPECT_DOUBLE_EQ(back.train.learner.learning_rate, 2.5e-4);
  EXPECT_EQ(toJson(runSpecFromJson(json::parse(kDefaultRunSpec), "run/config.json")).dump(2), kDefaultRunSpec);
  // Absent keys keep their defaults; a file's explicit sizes override its preset's.
  const RunSpec partial = runSpecFromJson(
      {{"iterations", 7}, {"train", {{"model", {{"preset", "paper"}, {"embedding_dim", 32}}}}}}, "run/config.json");
  EXPECT_EQ(partial.iterations, 7);
  EXPECT_EQ(partial.train.model.encoder_hidden, 256);
  EXPECT_EQ(partial.train.model.embedding_dim, 32);
  EXPECT_EQ(partial.train.batch_size, 32);
}

TEST(AgentConfigJson, VisionConfigWritesAndReadsTheOldJson) {
  EXPECT_EQ(toJson(VisionTrainConfig{}).dump(2), kDefaultVision);
  EXPECT_EQ(toJson(nonDefaultVision()).dump(2), kNonDefaultVision);
  for (const VisionTrainConfig& c : {VisionTrainConfig{}, nonDefaultVision()}) {
    const json j = toJson(c);
    EXPECT_EQ(toJson(visionTrainConfigFromJson(j, "features/config.json")).dump(), j.dump());
  }
  // A file from before the bound reads as bound by the default.
  json old = toJson(nonDefaultVision());
  old.erase("max_views_per_epoch");
  EXPECT_EQ(visionTrainConfigFromJson(old, "features/config.json").max_views_per_epoch, 24000);
  // ... and one from before the rate decay, as a constant rate.
  old.erase("lr_final_fraction");
  EXPECT_EQ(visionTrainConfigFromJson(old, "features/config.json").lr_final_fraction, 1.0);
  // ... and one from before the shifted views, unshifted.
  old.erase("shift_fraction");
  EXPECT_EQ(visionTrainConfigFromJson(old, "features/config.json").shift_fraction, 0.0);
}

TEST(AgentConfigJson, BadFilesGiveOneLineErrorsNamingTheFileAndTheKey) {
  const json spec = toJson(RunSpec{});
  auto patched = [&](const std::string& pointer, const json& v) {
    json j = spec;
    j[json::json_pointer(pointer)] = v;
    return j;
  };
  auto read = [](const json& j) { return [j] { runSpecFromJson(j, "run/config.json"); }; };
  EXPECT_EQ(errorOf(read(json::array())), "run/config.json: expected a JSON object (a RunSpec)");
  EXPECT_EQ(errorOf(read(patched("/train/model/embeding_dim", 3))),
            "run/config.json: train: model: unknown entry 'embeding_dim'");
  EXPECT_EQ(errorOf(read(patched("/train/learner/gamma", "high"))),
            "run/config.json: train: learner: entry 'gamma': [json.exception.type_error.302] type must be number, "
            "but is string");
  // It named the flag, not the file, until fuzz_run_config found it (2026-12-18).
  EXPECT_EQ(errorOf(read(patched("/train/model/env_loss", "sometimes"))),
            "run/config.json: train: model: env_loss: expected one of agnostic, aware, none, got 'sometimes'");
  EXPECT_EQ(errorOf(read(patched("/train/model/dropout", 1.0))),
            "run/config.json: train: model: 'dropout' must be in [0, 0.95], got 1");
  EXPECT_EQ(errorOf(read(patched("/train/workers", 64))),
            "run/config.json: train: workers must be between 1 and batch_size");
  EXPECT_EQ(errorOf(read(patched("/houses", 3))),
            "run/config.json: entry 'houses': [json.exception.type_error.302] type must be string, but is number");
  EXPECT_EQ(errorOf(read(patched("/task_names", json::array({"vln", "vln"})))),
            "run/config.json: task_names (--task): 'vln' given twice");
  EXPECT_EQ(errorOf(read(patched("/iterations", -1))), "run/config.json: 'iterations' must be non-negative, got -1");
  EXPECT_EQ(errorOf(read(patched("/train", 5))), "run/config.json: train: expected a JSON object");
  EXPECT_EQ(errorOf(read(patched("/train/learner/lr_final_fraction", 0))),
            "run/config.json: train: learner: 'lr_final_fraction' must be in (0, 1], got 0");
  EXPECT_EQ(errorOf([] {
              visionTrainConfigFromJson({{"net", {{"widht", 3}}}}, "features/config.json");
            }),
            "features/config.json: net: unknown entry 'widht'");
  EXPECT_EQ(errorOf([] {
              visionTrainConfigFromJson({{"views_per_node", 37}}, "features/config.json");
            }),
            "features/config.json: 'views_per_node' must be in [1, 36], got 37");
}

TEST(AgentConfigJson, PresetsSetTheirSizesOnly) {
  ModelConfig m;
  m.candidate_context = true, m.dropout = 0.2, m.env_loss = EnvLoss::kNone;
  m.applyPreset("paper");
  ModelConfig want = ModelConfig::fromPreset("paper");
  want.candidate_context = true, want.dropout = 0.2, want.env_loss = EnvLoss::kNone;
  EXPECT_EQ(toJson(m).dump(), toJson(want).dump());
  m.applyPreset("small");
  EXPECT_EQ(m.embedding_dim, 64);
  EXPECT_EQ(m.feature_dim, 132);
  EXPECT_EQ(m.preset, "small");
  EXPECT_EQ(errorOf([&] { m.applyPreset("huge"); }), "--preset: expected small or paper, got 'huge'");
}

// One range per setting, written in its field list: the flag, the JSON reader and a config made
// in code give the same verdict (dropout's flag allowed [0, 0.95] and its reader [0, 1)).
TEST(AgentConfigJson, EachRangeIsWrittenOnceAndEveryWayInEnforcesIt) {
  const testkit::RunResult flag = testkit::runEmnav("train --houses h --tasks t --features f --out o --dropout 0.97");
  EXPECT_EQ(flag.code, 2) << flag.err;
  EXPECT_NE(flag.err.find("must be in [0, 0.95], got 0.97"), std::string::npos) << flag.err;
  json j = toJson(RunSpec{});
  j["train"]["model"]["dropout"] = 0.97;
  EXPECT_EQ(errorOf([&] { runSpecFromJson(j, "run/config.json"); }),
            "run/config.json: train: model: 'dropout' must be in [0, 0.95], got 0.97");
  RunSpec s;
  s.train.model.dropout = 0.97;
  EXPECT_EQ(errorOf([&] { validateRunSpec(s, "run spec"); }),
            "run spec: train: model: 'dropout' must be in [0, 0.95], got 0.97");
  const testkit::RunResult jitter = testkit::runEmnav("features --houses h --graphs g --out o --color-jitter 0.97");
  EXPECT_EQ(jitter.code, 2) << jitter.err;
  EXPECT_EQ(errorOf([] {
              visionTrainConfigFromJson({{"color_jitter", 0.97}}, "features/config.json");
            }),
            "features/config.json: 'color_jitter' must be in [0, 0.95], got 0.97");
  // Every config's defaults pass their own checks.
  EXPECT_NO_THROW(checkFields(RunSpec{}, "defaults"));
  EXPECT_NO_THROW(checkFields(VisionTrainConfig{}, "defaults"));
}
