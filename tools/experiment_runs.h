// One run of `emnav experiment` (a configuration x seed) in its folder DIR/runs/<key>-seed<S>:
//   experiment.json  the settings (the RunSpec asked for) and the data fingerprint it was made with
//   spec.json        that RunSpec, as `emnav train --config` reads it
//   train.log        the trainer's output
//   finished.json    written once the run reached its iterations
// plus what `emnav train` writes there (training_run.h). On a rerun a finished run is skipped,
// an interrupted one (a checkpoint, no finished.json) resumes, and one whose settings or data
// differ from experiment.json is refused with a one-line error naming the folder and the first
// difference. Training runs in a child process (this executable's `emnav train`), so that
// --jobs N runs train side by side and a killed plan leaves each run resumable.
#pragma once

#include "agent/run/training_run.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::tools {

struct ExperimentRun {
  std::string config;  // configuration name
  std::string key;     // folder name: configurationKey(flags) + "-seed" + seed
  int seed = 0;
  std::filesystem::path dir;
  agent::RunSpec spec;
  nlohmann::json data;  // fingerprint of the shared data
};

enum class RunState { kNew, kInterrupted, kFinished };

// Throws emnav::Error(dir, "...") when the folder holds another run (other settings or data).
RunState runState(const ExperimentRun& r);

// Trains the runs that are not finished, at most `jobs` at a time, each to spec.iterations or
// to `stop_after` iterations when that is smaller (> 0; the run is then left to resume). Prints
// a line per run started and ended. Returns the runs finished now or before; a run whose trainer
// fails throws emnav::Error naming its folder and train.log's last line.
std::vector<const ExperimentRun*> trainRuns(const std::vector<ExperimentRun>& runs, int jobs, int stop_after);

}  // namespace emnav::tools
