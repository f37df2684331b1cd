// A training run's folder RUN/ (training_run.h lists its files): where each file lives, whether
// a run may start or resume there, and its two logs, metrics.jsonl and train.jsonl. The logs are
// kept in memory and each append rewrites the file whole, atomically; a resumed run first drops
// the lines logged after its checkpoint (their iterations run again), so that its logs equal an
// uninterrupted run's. Plain header (no torch).
#pragma once

#include "agent/formats/run_spec.h"
#include "agent/formats/vocabulary.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace emnav::agent {

class RunDir {
 public:
  explicit RunDir(std::filesystem::path root) : root_(std::move(root)) {}

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path configFile() const { return root_ / "config.json"; }
  std::filesystem::path vocabFile() const { return root_ / "vocab.json"; }
  std::filesystem::path checkpointDir() const { return root_ / "checkpoints"; }
  std::filesystem::path lastCheckpoint() const { return checkpointDir() / "last.pt"; }
  std::filesystem::path bestCheckpoint(const std::string& task) const {
    return checkpointDir() / ("best_" + task + ".pt");
  }
  // One agent = one checkpoint: every task decoded from best.pt (selected_checkpoint.h), whose
  // iteration and score best.json records.
  std::filesystem::path selectedCheckpoint() const { return checkpointDir() / "best.pt"; }
  std::filesystem::path selectionFile() const { return checkpointDir() / "best.json"; }
  // RUN/predictions/<split>_<task>_<iteration>.json
  std::filesystem::path predictionFile(const std::string& split, const std::string& task, std::int64_t iteration) const;

  // Before anything is read: to resume, RUN must hold a run (without its last.pt, one killed
  // before its first checkpoint, it starts over); to start, no run.
  // Throws emnav::Error naming the file.
  void checkStart(bool resume) const;
  // Resuming: RUN/config.json must equal `spec` but for the settings that leave the parameters
  // alone (iterations, eval_every, checkpoint_every, log_every, progress, threads), and
  // RUN/vocab.json must hold `vocab`. Throws emnav::Error naming the file and the setting.
  void checkResumable(const RunSpec& spec, const Vocabulary& vocab) const;
  // Resuming from a checkpoint of `iteration`: reads the logs, keeping the lines up to it.
  void keepLogsUpTo(std::int64_t iteration);
  // Creates RUN/checkpoints/ and RUN/predictions/, writes config.json, vocab.json, run_info.json
  // and the logs as kept (empty for a new run).
  void write(const RunSpec& spec, const Vocabulary& vocab, const nlohmann::json& run_info) const;

  const std::vector<nlohmann::json>& metricsLog() const { return metrics_; }
  void appendMetrics(const std::vector<nlohmann::json>& lines);  // one evaluation's lines
  void appendTrain(nlohmann::json line);

 private:
  std::filesystem::path root_;
  std::vector<nlohmann::json> metrics_, train_;
};

// RUN/config.json (throws emnav::Error naming it when RUN is not a training run).
RunSpec readRunSpec(const std::filesystem::path& run_dir);

}  // namespace emnav::agent
