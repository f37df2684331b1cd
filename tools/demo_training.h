// The training settings of `emnav demo` where they differ from `emnav train`'s, each with the
// measurement that chose it; `emnav experiment` trains every configuration with them too.
#pragma once

#include "agent/formats/vision_config.h"
#include "agent/run/training_run.h"

namespace emnav::tools {

agent::RunSpec demoTraining();

// The view CNN's pre-training settings of `emnav demo` and `emnav experiment` where they differ
// from `emnav features`' defaults, each with the measurement that chose it.
agent::VisionTrainConfig demoVision();

}  // namespace emnav::tools
