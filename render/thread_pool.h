// A persistent pool for data-parallel loops: spawning threads per call costs more than a
// small view takes to render. The calling thread takes part in every loop. A pool runs one
// loop at a time; a call made while another is running (from another thread) runs in the
// calling thread alone, so concurrent callers never wait on each other or deadlock.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace emnav::render {

class ThreadPool {
 public:
  // `threads` in total, the caller included (threads - 1 workers); <= 0 = all cores.
  // `on_start` runs once in each worker before its first job (e.g. FTZ/DAZ for Embree).
  explicit ThreadPool(int threads, std::function<void()> on_start = {});
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return int(workers_.size()) + 1; }
  // fn(i, thread_index) for every i in [0, n), handed out in chunks of `chunk`;
  // thread_index is 0 for the caller, 1.. for workers (< threads()).
  void parallelFor(std::size_t n, const std::function<void(std::size_t, int)>& fn, std::size_t chunk = 1);

 private:
  struct Job {
    const std::function<void(std::size_t, int)>* fn = nullptr;
    std::size_t n = 0, chunk = 1;
    std::atomic<std::size_t> next{0};
  };
  static void run(Job& job, int tid);
  void workerLoop(int tid, const std::function<void()>& on_start);

  std::vector<std::thread> workers_;
  std::mutex busy_;  // held by the caller whose loop owns the workers
  std::mutex mu_;
  std::condition_variable wake_, done_;
  Job job_;
  std::size_t generation_ = 0;  // bumped per loop
  bool open_ = false;           // workers may still join the current loop
  int inside_ = 0;              // workers inside the current loop
  bool stop_ = false;
};

}  // namespace emnav::render
