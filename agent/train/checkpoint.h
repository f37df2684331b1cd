// Checkpoints: parameters, optimizer state, every RNG state and the iteration, in one file
// written atomically (temporary + rename), so that a killed run resumes exactly.
// Format: a torch::serialize archive (TorchScript zip) with keys "model/<name>",
// "optimizer", "torch_rng", "meta/<name>" (strings) and "iteration".
#pragma once

#include "agent/model/model.h"

#include <filesystem>
#include <map>
#include <string>

namespace emnav::agent {

struct CheckpointMeta {
  std::int64_t iteration = 0;
  std::map<std::string, std::string> strings;  // actor RNG, sampler state, config JSON, ...
};

void saveCheckpoint(const std::filesystem::path& path, RcmModel& model, torch::optim::Optimizer& optimizer,
                    const CheckpointMeta& meta);
// Restores model and optimizer in place and the torch RNG; throws emnav::Error naming the file
// when it is unreadable or does not match the model.
CheckpointMeta loadCheckpoint(const std::filesystem::path& path, RcmModel& model, torch::optim::Optimizer& optimizer);
// Parameters only (evaluation).
CheckpointMeta loadCheckpointParameters(const std::filesystem::path& path, RcmModel& model);

}  // namespace emnav::agent
