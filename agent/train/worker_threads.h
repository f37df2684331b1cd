// Data-parallel helper of the trainer: runs task w = 0..n-1 on its own thread (task 0 on the
// caller), so two cores can each run one model replica. The small preset is bound by per-op
// overhead, not by GEMMs (docs/results/agent-notebook.md), so intra-op threads do not help it, but one
// replica per core does.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace emnav::agent {

// The threads live as long as the object, instead of one made afresh every iteration. Unlike
// render::ThreadPool, which hands items to whichever thread comes first (a late thread can
// leave both items to the caller), task w always has a thread of its own: the replicas must
// run on both cores at once.
class WorkerThreads {
 public:
  // Starts `n` - 1 threads (task 0 runs on the caller), each of which first sets LibTorch's
  // intra-op threads to `torch_threads`: OpenMP's thread count is per thread, and a fresh
  // std::thread would otherwise default to every core.
  WorkerThreads(int n, int torch_threads);
  ~WorkerThreads();
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  int size() const { return int(threads_.size()) + 1; }

  // Runs task(w) for w = 0..n-1 (n <= size()), waits for all of them, then rethrows the first
  // task's exception (by index). Not reentrant: call it from one thread at a time.
  void run(int n, const std::function<void(int)>& task);

 private:
  void loop(int w, int torch_threads);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  std::vector<std::exception_ptr> errors_;
  std::uint64_t generation_ = 0;
  int active_ = 0;   // tasks 1..active_-1 of this generation run on the threads
  int pending_ = 0;  // of those, how many have not finished
  bool stop_ = false;
};

}  // namespace emnav::agent
