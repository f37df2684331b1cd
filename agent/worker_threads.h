// Data-parallel helper of the trainer: runs task w = 0..n-1 on its own thread (task 0 on the
// caller), so two cores can each run one model replica. The small preset is bound by per-op
// overhead, not by GEMMs (agent/README.md), so intra-op threads do not help it, but one
// replica per core does.
#pragma once

#include <functional>

namespace emnav::agent {

// Each thread first sets LibTorch's intra-op threads to `torch_threads`: OpenMP's thread
// count is per thread, and a fresh std::thread would otherwise default to every core.
// Waits for all tasks; rethrows the first task's exception (by index) after every task ended.
void runOnWorkers(int n, int torch_threads, const std::function<void(int)>& task);

}  // namespace emnav::agent
