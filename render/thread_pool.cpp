#include "render/thread_pool.h"

#include <algorithm>

namespace emnav::render {

ThreadPool::ThreadPool(int threads, std::function<void()> on_start) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  workers_.reserve(std::size_t(threads - 1));
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t, on_start] { workerLoop(t, on_start); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::run(Job& job, int tid) {
  for (;;) {
    const std::size_t begin = job.next.fetch_add(job.chunk, std::memory_order_relaxed);
    if (begin >= job.n) break;
    const std::size_t end = std::min(job.n, begin + job.chunk);
    for (std::size_t i = begin; i < end; ++i) (*job.fn)(i, tid);
  }
}

void ThreadPool::workerLoop(int tid, const std::function<void()>& on_start) {
  if (on_start) on_start();
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (!open_) continue;  // woke after the caller finished this loop alone
    ++inside_;
    lock.unlock();
    run(job_, tid);
    lock.lock();
    if (--inside_ == 0) done_.notify_all();
  }
}

void ThreadPool::parallelFor(std::size_t n, const std::function<void(std::size_t, int)>& fn, std::size_t chunk) {
  if (n == 0) return;
  chunk = std::max<std::size_t>(1, chunk);
  std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
  if (workers_.empty() || !busy.owns_lock() || n <= chunk) {
    for (std::size_t i = 0; i < n; ++i) fn(i, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    job_.fn = &fn;
    job_.n = n;
    job_.chunk = chunk;
    job_.next.store(0, std::memory_order_relaxed);
    open_ = true;
    ++generation_;
  }
  wake_.notify_all();
  run(job_, 0);
  std::unique_lock<std::mutex> lock(mu_);
  open_ = false;  // late wakers skip this loop
  done_.wait(lock, [&] { return inside_ == 0; });
}

}  // namespace emnav::render
