#include "agent/worker_threads.h"

#include <torch/torch.h>

#include <exception>
#include <thread>
#include <vector>

namespace emnav::agent {

void runOnWorkers(int n, int torch_threads, const std::function<void(int)>& task) {
  std::vector<std::exception_ptr> errors(std::size_t(std::max(n, 0)));
  auto guarded = [&](int w) {
    try {
      task(w);
    } catch (...) {
      errors[std::size_t(w)] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < n; ++w)
    threads.emplace_back([&, w] {
      torch::set_num_threads(torch_threads);
      guarded(w);
    });
  if (n > 0) guarded(0);
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace emnav::agent
