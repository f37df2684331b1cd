// parallelFor over [0, n) on `threads` std::threads (the caller is one of them), with
// dynamic chunking so uneven items (tiles near furniture) balance out.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace emnav::render {

template <typename Fn>
void parallelFor(std::size_t n, int threads, Fn&& fn, std::size_t chunk = 1) {
  threads = std::max(1, std::min<int>(threads, int((n + chunk - 1) / chunk)));
  std::atomic<std::size_t> next{0};
  auto worker = [&](int tid) {
    for (;;) {
      const std::size_t begin = next.fetch_add(chunk);
      if (begin >= n) break;
      const std::size_t end = std::min(n, begin + chunk);
      for (std::size_t i = begin; i < end; ++i) fn(i, tid);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
}

}  // namespace emnav::render
