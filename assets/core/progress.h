// A progress bar on stderr, drawn only when stderr is a terminal. Thread-safe tick().
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace emnav {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled = true);
  ~Progress();  // finishes the line
  void tick(std::size_t n = 1);
  void setStatus(const std::string& status);  // extra text after the bar (loss, metrics)
  void finish();
  std::size_t done() const { return done_; }

 private:
  void draw(bool force);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mu_;
  std::string status_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace emnav
