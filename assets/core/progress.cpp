#include "assets/core/progress.h"

#include <unistd.h>
#include <cstdio>

namespace emnav {

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && ::isatty(STDERR_FILENO)) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

void Progress::tick(std::size_t n) {
  done_ += n;
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  if (now - last_draw_ > std::chrono::milliseconds(100) || done_ >= total_) draw(false);
}

void Progress::setStatus(const std::string& status) {
  std::lock_guard<std::mutex> lock(mu_);
  status_ = status;
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  std::lock_guard<std::mutex> lock(mu_);
  draw(true);
  std::fputc('\n', stderr);
  finished_ = true;
}

void Progress::draw(bool) {
  last_draw_ = std::chrono::steady_clock::now();
  const double secs = std::chrono::duration<double>(last_draw_ - start_).count();
  const std::size_t d = done_;
  const double frac = total_ ? double(d) / double(total_) : 1.0;
  const int width = 30;
  const int filled = int(frac * width + 0.5);
  std::string bar(std::size_t(filled), '#');
  bar.resize(width, '.');
  const double rate = secs > 0 ? d / secs : 0.0;
  const double eta = rate > 0 && total_ > d ? (total_ - d) / rate : 0.0;
  std::fprintf(stderr, "\r%s [%s] %zu/%zu %.1f/s eta %.0fs %s\033[K", label_.c_str(), bar.c_str(), d, total_, rate, eta,
               status_.c_str());
  std::fflush(stderr);
}

}  // namespace emnav
