// The processes of one training job (issue #20): LibTorch's c10d ProcessGroupGloo over TCP,
// with a TCPStore on rank 0 for the rendezvous, as PyTorch's own jobs run (job_environment.h).
// The collectives the synchronous mode needs: a sum of tensors over every process, and strings
// gathered through the store (each actor's RNG state into rank 0's checkpoint). Collective
// calls must be made by every process in the same order; a process that dies makes the others'
// next call fail with emnav::Error after `timeout` (synchronous mode cannot outlive a peer).
#pragma once

#include "agent/formats/job_environment.h"

#include <torch/torch.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace emnav::agent {

class ProcessGroup {
 public:
  // Blocks until all world_size processes joined (or `timeout`: emnav::Error).
  ProcessGroup(const JobEnvironment& env, std::chrono::seconds timeout);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // In place: every tensor becomes the sum of its copies on all processes.
  void allreduceSum(std::vector<torch::Tensor>& tensors);
  // Every process's `mine`, by rank, on every process.
  std::vector<std::string> allgatherStrings(const std::string& mine);
  void barrier();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rank_ = 0, size_ = 1;
};

}  // namespace emnav::agent
