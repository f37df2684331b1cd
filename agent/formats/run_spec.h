// What a training run is asked to do (RUN/config.json): the inputs, the TrainConfig and the
// run's length, with its JSON form and its `emnav train` flags. Torch-free (the library
// emnav_agent_formats), so that the fuzz build reads config.json without LibTorch.
#pragma once

#include "agent/formats/config.h"
#include "agent/formats/task_episodes.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::agent {

struct RunSpec {
  std::filesystem::path houses;    // `emnav gen-houses` output (houses.json: house ids, splits)
  std::filesystem::path tasks;     // `emnav gen-tasks` output: R2R_/NDH_<split>.json, graphs/
  std::filesystem::path features;  // feature_file.h
  // --finetune-vision: the CNN (vision.pt) trained end to end from the view images instead
  // of the cached features.
  bool finetune_vision = false;
  std::filesystem::path vision_model, view_images;
  TrainConfig train;
  std::vector<std::string> task_names = {"vln", "ndh"};  // --task
  std::string ndh_inputs = "all";                        // t0 | t0,ai | t0,ai,qi | all
  // Train NDH reference paths: "trusted" (CVDN's: the player path when it passed the end of the
  // planner's 5-edge segment, else that segment) or "goal" (to the goal room, sim/task.h
  // useGoalRoomPaths). Evaluation always scores against the planner path and the goal room.
  std::string ndh_supervision = "trusted";
  // NDH's reward: "room" (distance to the nearest goal-room viewpoint) or "location" (to the
  // reference path's end, GraphTaskSet::ndh_reward_location).
  std::string ndh_reward = "room";
  // The agent reads the dialog turns newest first (agent/formats/task_episodes.h TextOptions).
  bool ndh_newest_first = false;
  double vln_fraction = -1;  // with total_paths > 0: the fixed-size mixture study
  int total_paths = 0;
  int iterations = 2000;
  int eval_every = 200, checkpoint_every = 100, log_every = 10;
  std::vector<std::string> eval_splits = {"val_seen", "val_unseen"};
  int max_tokens = 160;  // instruction / dialog cap
  int vocab_min_count = 5;
  bool progress = true;
};

// RunSpec's fields, once (config_fields.h): JSON key, and the `emnav train` flag where it has
// one. The flags' names are those of `emnav train`; a few differ from the keys (--task,
// --vision, --images) because --tasks is the task folder.
template <class V>
void visitFields(V& v, RunSpec& s) {
  v("houses", s.houses,
    Flag("--houses", "`emnav gen-houses` folder (houses.json: splits; train houses = classifier labels)").noDefault());
  v("tasks", s.tasks, Flag("--tasks", "`emnav gen-tasks` folder: R2R_/NDH_<split>.json and graphs/").noDefault());
  v("features", s.features,
    Flag("--features", "view feature file (agent/formats/feature_file.h, `emnav features`)").noDefault());
  v("finetune_vision", s.finetune_vision, Flag("--finetune-vision", "train the view CNN end to end with the policy"));
  v("vision_model", s.vision_model, Flag("--vision", "--finetune-vision: the pre-trained CNN (vision.pt)").noDefault());
  v("view_images", s.view_images, Flag("--images", "--finetune-vision: the view images file").noDefault());
  v.object("train", s.train);
  v("task_names", s.task_names,
    Flag("--task",
         "tasks trained on: vln, ndh or vln,ndh (the issue's --tasks; renamed because --tasks is the task "
         "folder)")
        .choices({"vln", "ndh", "vln,ndh", "ndh,vln"}));
  v("ndh_inputs", s.ndh_inputs,
    Flag("--ndh-inputs",
         "dialog parts the agent reads: t0 (target), t0,ai (+ last answer), t0,ai,qi (+ last question), all")
        .choices(sim::ndhInputsNames()));
  v("ndh_supervision", s.ndh_supervision,
    Flag("--ndh-supervision",
         "train NDH reference: trusted (CVDN: the planner's segment of at most 5 edges, or the "
         "player's path past it) or goal (the player's path when it ends in the goal room, else "
         "the shortest path there)")
        .choices({"trusted", "goal"}));
  v("ndh_reward", s.ndh_reward,
    Flag("--ndh-reward",
         "NDH's shaped reward: room (distance to the goal room's nearest viewpoint) or location (to the "
         "end of the reference path, the exact spot its supervision ends at)")
        .choices({"room", "location"}));
  v("ndh_newest_first", s.ndh_newest_first,
    Flag("--ndh-newest-first",
         "read the dialog turns newest first, so the latest answer follows the target whatever "
         "the dialog's length"));
  v("vln_fraction", s.vln_fraction,
    Flag("--vln-fraction", "fixed-size mixture: this part of --total-paths is VLN (-1: no mixture)")
        .range(-1.0, 1.0)
        .noDefault());
  v("total_paths", s.total_paths,
    Flag("--total-paths", "fixed-size mixture: training episodes in all (0 = every episode)").nonNegative());
  v("iterations", s.iterations, Flag("--iterations", "training iterations (batches)").nonNegative());
  v("eval_every", s.eval_every,
    Flag("--eval-every", "greedy evaluation on the eval splits every N iterations and at the end (0 = never)")
        .nonNegative());
  v("checkpoint_every", s.checkpoint_every,
    Flag("--checkpoint-every", "write checkpoints/last.pt every N iterations (and at the end)").nonNegative());
  v("log_every", s.log_every, Flag("--log-every", "append to train.jsonl every N iterations").nonNegative());
  v("eval_splits", s.eval_splits,
    Flag("--eval-splits", "splits evaluated during training (best checkpoints: val_unseen)"));
  v("max_tokens", s.max_tokens,
    Flag("--max-tokens", "instruction / dialog tokens kept (NDH keeps the target and the newest turns; 0 = all)")
        .nonNegative());
  v("vocab_min_count", s.vocab_min_count, Flag::jsonOnly().range(1, 1e9));
  v("progress", s.progress);
}

nlohmann::json toJson(const RunSpec& s);
// Both throw emnav::Error(where, ...) on a field of the wrong type, an unknown value or values
// that contradict each other.
RunSpec runSpecFromJson(const nlohmann::json& j, const std::string& where);
void validateRunSpec(const RunSpec& s, const std::string& where);

}  // namespace emnav::agent
