// `emnav train`: trains the multitask RCM agent (agent/training_run.h) on `emnav gen-tasks`
// output and cached view features; RUN/ gets config.json (the RunSpec, reusable with
// --config), vocab.json, checkpoints/, metrics.jsonl, train.jsonl and predictions/.
// `--task vln|ndh|vln,ndh` picks the tasks trained on: the issue's `--tasks vln,ndh` would
// clash with `--tasks DIR` (the task folder), so the task list is singular.
#include "agent/config.h"
#include "agent/training_run.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace emnav::tools {
namespace {

struct TrainOptions {
  std::string houses, tasks, features, out, config, preset = "small";
  int lr_decay_iterations = agent::LearnerConfig{}.lr_decay_iterations;
  double lr_final = agent::LearnerConfig{}.lr_final_fraction, dropout = agent::ModelConfig{}.dropout;
  int iterations = 2000, batch_size = 32, eval_every = 200, checkpoint_every = 100, log_every = 10, threads = 1,
      workers = agent::TrainConfig{}.workers;
  int max_steps = 15, max_tokens = 160, total_paths = 0, orientation_repeat = agent::ModelConfig{}.orientation_repeat;
  double lr = 1e-3, teacher_fraction = 0.5, sampled_bc_weight = agent::LearnerConfig{}.sampled_bc_weight, vln_fraction = -1;
  std::uint64_t seed = 1;
  std::string task = "vln,ndh", ndh_inputs = "all", ndh_supervision = agent::RunSpec{}.ndh_supervision, env_loss = "agnostic", eval_splits = "val_seen,val_unseen";
  std::string vision, images;
  bool ndh_newest_first = false, separate_encoders = false, candidate_context = false, finetune_vision = false, resume = false;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, ',');)
    if (!p.empty()) out.push_back(p);
  return out;
}

void runTrain(const TrainOptions& o, const CLI::App& cmd) {
  reexecWithHugePages();
  auto given = [&](const char* name) { return cmd.get_option(name)->count() > 0; };
  agent::RunSpec spec;
  if (!o.config.empty()) {
    spec = agent::runSpecFromJson(readJson(o.config), o.config);
  } else if (o.resume) {
    const auto file = std::filesystem::path(o.out) / "config.json";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw Error(file.string(), "--resume: not a training run (no config.json)");
    spec = agent::runSpecFromJson(readJson(file), file.string());
  }
  // Flags override the config file.
  if (given("--houses")) spec.houses = o.houses;
  if (given("--tasks")) spec.tasks = o.tasks;
  if (given("--features")) spec.features = o.features;
  if (given("--preset")) {
    const agent::ModelConfig p = agent::ModelConfig::fromPreset(o.preset);
    auto& m = spec.train.model;
    m.preset = p.preset, m.feature_dim = p.feature_dim, m.embedding_dim = p.embedding_dim;
    m.encoder_hidden = p.encoder_hidden, m.decoder_hidden = p.decoder_hidden, m.attention_dim = p.attention_dim;
  }
  if (given("--iterations")) spec.iterations = o.iterations;
  if (given("--batch-size")) spec.train.batch_size = o.batch_size;
  if (given("--lr")) spec.train.learner.learning_rate = o.lr;
  if (given("--lr-final")) {
    spec.train.learner.lr_final_fraction = o.lr_final;
    spec.train.learner.lr_decay_iterations = given("--lr-decay-iterations") ? o.lr_decay_iterations : spec.iterations;
  } else if (given("--lr-decay-iterations")) {
    spec.train.learner.lr_decay_iterations = o.lr_decay_iterations;
  }
  if (given("--teacher-fraction")) spec.train.teacher_fraction = o.teacher_fraction;
  if (given("--sampled-bc-weight")) spec.train.learner.sampled_bc_weight = o.sampled_bc_weight;
  if (given("--max-steps")) spec.train.max_steps = o.max_steps;
  if (given("--eval-every")) spec.eval_every = o.eval_every;
  if (given("--checkpoint-every")) spec.checkpoint_every = o.checkpoint_every;
  if (given("--log-every")) spec.log_every = o.log_every;
  if (given("--eval-splits")) spec.eval_splits = splitList(o.eval_splits);
  if (given("--seed")) spec.train.seed = o.seed;
  // 1 thread unless asked: under load 2 OpenMP threads were 5-12x slower here (agent/README.md).
  if (given("--threads") || (o.config.empty() && !o.resume)) spec.train.threads = o.threads;
  if (given("--workers")) spec.train.workers = o.workers;
  if (given("--task")) spec.task_names = splitList(o.task);
  if (given("--ndh-inputs")) spec.ndh_inputs = o.ndh_inputs;
  if (given("--ndh-supervision")) spec.ndh_supervision = o.ndh_supervision;
  if (given("--ndh-newest-first")) spec.ndh_newest_first = true;
  if (given("--max-tokens")) spec.max_tokens = o.max_tokens;
  if (given("--separate-encoders")) spec.train.model.separate_encoders = true;
  if (given("--dropout")) spec.train.model.dropout = o.dropout;
  if (given("--orientation-repeat")) spec.train.model.orientation_repeat = o.orientation_repeat;
  if (given("--candidate-context")) spec.train.model.candidate_context = true;
  if (given("--env-loss")) spec.train.model.env_loss = agent::parseEnvLoss(o.env_loss);
  if (given("--vln-fraction")) spec.vln_fraction = o.vln_fraction;
  if (given("--total-paths")) spec.total_paths = o.total_paths;
  if (given("--finetune-vision")) spec.finetune_vision = true;
  if (given("--vision")) spec.vision_model = o.vision;
  if (given("--images")) spec.view_images = o.images;
  for (const auto& [name, value] : {std::pair<const char*, const std::filesystem::path*>{"--houses", &spec.houses},
                                    {"--tasks", &spec.tasks},
                                    {"--features", &spec.features}})
    if (value->empty()) throw CLI::ValidationError(name, "required (or give --config FILE)");

  const agent::RunSummary s = agent::trainRun(spec, o.out, o.resume);
  std::printf("trained %lld iterations in %.1f s -> %s\n", (long long)s.iterations, s.seconds, o.out.c_str());
  for (const auto& [split, tasks] : s.last_metrics.items())
    for (const auto& [task, m] : tasks.items())
      std::printf("  %-10s %-3s SR %.3f SPL %.3f%s\n", split.c_str(), task.c_str(), m.value("sr", 0.0),
                  m.value("spl", 0.0),
                  m.contains("progress") ? (" progress " + std::to_string(m.value("progress", 0.0))).c_str() : "");
  for (const auto& [task, p] : s.best) std::printf("  best %s: %s\n", task.c_str(), p.c_str());
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Train the multitask RCM agent (VLN + NDH, environment classifier behind a gradient reversal) on "
               "`emnav gen-tasks` output and view features; writes RUN/{config.json, vocab.json, checkpoints/, "
               "metrics.jsonl, train.jsonl, predictions/}");
  cmd->add_option("--houses", o->houses, "`emnav gen-houses` folder (houses.json: splits; train houses = classifier labels)");
  cmd->add_option("--tasks", o->tasks, "`emnav gen-tasks` folder: R2R_/NDH_<split>.json and graphs/");
  cmd->add_option("--features", o->features, "view feature file (agent/feature_file.h, `emnav features`)");
  cmd->add_option("--out", o->out, "run folder")->required();
  cmd->add_option("--config", o->config, "RunSpec JSON (e.g. an earlier RUN/config.json); flags override it");
  cmd->add_option("--preset", o->preset, "model sizes: small (CPU) or paper")
      ->check(CLI::IsMember({"small", "paper"}))
      ->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "training iterations (batches)")->capture_default_str();
  cmd->add_option("--batch-size", o->batch_size, "episodes per iteration")->capture_default_str();
  cmd->add_option("--lr", o->lr, "Adam learning rate")->capture_default_str();
  cmd->add_option("--lr-final", o->lr_final,
                  "decay the learning rate linearly to this fraction of --lr at the last iteration (1 = constant)")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  cmd->add_option("--lr-decay-iterations", o->lr_decay_iterations,
                  "iterations over which --lr-final is reached (default: --iterations)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--dropout", o->dropout,
                  "dropout on the word embeddings, the view features and between LSTM layers (training only)")
      ->check(CLI::Range(0.0, 0.95))
      ->capture_default_str();
  cmd->add_option("--teacher-fraction", o->teacher_fraction,
                  "part of each batch teacher-forced on the demonstration (the rest sampled, REINFORCE)")
      ->capture_default_str();
  cmd->add_option("--sampled-bc-weight", o->sampled_bc_weight,
                  "behaviour cloning on the sampled part too: the demonstrated action at each state the policy "
                  "reached (0 = REINFORCE only)")
      ->capture_default_str();
  cmd->add_option("--max-steps", o->max_steps, "decisions per episode at most")->capture_default_str();
  cmd->add_option("--eval-every", o->eval_every, "greedy evaluation on the eval splits every N iterations and at the end (0 = never)")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "write checkpoints/last.pt every N iterations (and at the end)")
      ->capture_default_str();
  cmd->add_option("--log-every", o->log_every, "append to train.jsonl every N iterations")->capture_default_str();
  cmd->add_option("--eval-splits", o->eval_splits, "splits evaluated during training (best checkpoints: val_unseen)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the parameters, samplers and mixture")->capture_default_str();
  cmd->add_option("--threads", o->threads, "LibTorch threads (per worker)")->capture_default_str();
  cmd->add_option("--workers", o->workers,
                  "data-parallel worker threads, each with its shard of the batch and a model replica (2 uses both "
                  "cores of a 2-core machine; a different count gives a different run)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--task", o->task, "tasks trained on: vln, ndh or vln,ndh (the issue's --tasks; renamed because "
                                     "--tasks is the task folder)")
      ->check(CLI::IsMember({"vln", "ndh", "vln,ndh", "ndh,vln"}))
      ->capture_default_str();
  cmd->add_option("--ndh-inputs", o->ndh_inputs,
                  "dialog parts the agent reads: t0 (target), t0,ai (+ last answer), t0,ai,qi (+ last question), all")
      ->check(CLI::IsMember({"t0", "t0,ai", "t0,ai,qi", "all"}))
      ->capture_default_str();
  cmd->add_option("--ndh-supervision", o->ndh_supervision,
                  "train NDH reference: trusted (CVDN: the planner's segment of at most 5 edges, or the player's "
                  "path past it) or goal (the player's path when it ends in the goal room, else the shortest path "
                  "there)")
      ->check(CLI::IsMember({"trusted", "goal"}))
      ->capture_default_str();
  cmd->add_flag("--ndh-newest-first", o->ndh_newest_first,
                "read the dialog turns newest first, so the latest answer follows the target whatever the dialog's "
                "length");
  cmd->add_option("--max-tokens", o->max_tokens, "instruction / dialog tokens kept (NDH keeps the target and the newest turns)")
      ->capture_default_str();
  cmd->add_flag("--separate-encoders", o->separate_encoders, "one language encoder per task (ablation)");
  cmd->add_flag("--candidate-context", o->candidate_context,
                "not in the paper: the action scores also see where each direction lies among the others "
                "(for \"take the leftmost way\"; agent/candidate_arrangement.h)");
  cmd->add_option("--orientation-repeat", o->orientation_repeat,
                  "copies of the 4 orientation values inside the model (R2R-EnvDrop: 32); same information, faster-learning turns")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--env-loss", o->env_loss, "environment classifier: agnostic (gradient reversal), aware, none")
      ->check(CLI::IsMember({"agnostic", "aware", "none"}))
      ->capture_default_str();
  cmd->add_option("--vln-fraction", o->vln_fraction, "fixed-size mixture: this part of --total-paths is VLN");
  cmd->add_option("--total-paths", o->total_paths, "fixed-size mixture: training episodes in all (0 = every episode)")
      ->capture_default_str();
  cmd->add_flag("--finetune-vision", o->finetune_vision, "train the view CNN end to end with the policy");
  cmd->add_option("--vision", o->vision, "--finetune-vision: the pre-trained CNN (vision.pt)");
  cmd->add_option("--images", o->images, "--finetune-vision: the view images file");
  cmd->add_flag("--resume", o->resume, "continue RUN from checkpoints/last.pt (the inputs must match RUN/config.json)");
  cmd->callback([o, cmd] { runTrain(*o, *cmd); });
}

}  // namespace emnav::tools
