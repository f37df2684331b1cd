#include "agent/train/worker_threads.h"

#include "assets/core/check.h"

#include <torch/torch.h>

namespace emnav::agent {

WorkerThreads::WorkerThreads(int n, int torch_threads) : errors_(std::size_t(std::max(n, 1))) {
  for (int w = 1; w < n; ++w) threads_.emplace_back([this, w, torch_threads] { loop(w, torch_threads); });
}

WorkerThreads::~WorkerThreads() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerThreads::loop(int w, int torch_threads) {
  torch::set_num_threads(torch_threads);
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int)>* task = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (w >= active_) continue;
      task = task_;
    }
    try {
      (*task)(w);
    } catch (...) {
      errors_[std::size_t(w)] = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pending_ == 0) done_.notify_one();
  }
}

void WorkerThreads::run(int n, const std::function<void(int)>& task) {
  EMNAV_CHECK(n <= size(), "WorkerThreads::run: more tasks than threads");
  if (n <= 0) return;
  for (auto& e : errors_) e = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    active_ = n;
    pending_ = n - 1;
    ++generation_;
  }
  if (n > 1) start_.notify_all();
  try {
    task(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    task_ = nullptr;
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace emnav::agent
