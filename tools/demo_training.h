// The training settings of `emnav demo` where they differ from `emnav train`'s, each with the
// measurement that chose it; `emnav experiment` trains every configuration with them too.
#pragma once

#include "agent/run/training_run.h"

namespace emnav::tools {

agent::RunSpec demoTraining();

}  // namespace emnav::tools
