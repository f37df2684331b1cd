#include "agent/train/block_cache.h"

#include <c10/core/CPUAllocator.h>
#include <c10/core/impl/alloc_cpu.h>

#include <mutex>

namespace emnav::agent {

struct LargeBlockCache::Header {
  const LargeBlockCache* owner;  // null: freed at once
  std::size_t size;              // the size class, without the header
};

namespace {

// The header takes 64 bytes, so that the memory after it keeps alloc_cpu's 64-byte alignment.
constexpr std::size_t kHeaderBytes = 64;

}  // namespace

LargeBlockCache::LargeBlockCache(std::size_t min_bytes, std::size_t max_cached_bytes)
    : min_bytes_(min_bytes), max_cached_(max_cached_bytes) {}

LargeBlockCache::~LargeBlockCache() {
  for (auto& entry : free_) c10::free_cpu(entry.second);
}

std::size_t LargeBlockCache::sizeClass(std::size_t bytes) {
  if (bytes <= 8) return 8;
  std::size_t top = 1;
  while (top <= bytes / 2) top *= 2;  // the largest power of 2 <= bytes
  const std::size_t step = top / 8;
  return (bytes + step - 1) / step * step;
}

c10::DataPtr LargeBlockCache::allocate(std::size_t bytes) const {
  void* base = nullptr;
  const LargeBlockCache* owner = nullptr;
  std::size_t size = bytes;
  if (bytes >= min_bytes_) {
    owner = this;
    size = sizeClass(bytes);
    std::lock_guard<std::mutex> lock(mutex_);
    // The smallest free block that fits, unless it is over twice the size: shapes vary from
    // one iteration to the next (the longest episode sets the steps), a block's use does not.
    if (auto it = free_.lower_bound(size); it != free_.end() && it->first / 2 <= size) {
      base = it->second;
      size = it->first;
      free_.erase(it);
      stats_.cached_bytes -= size;
      ++stats_.hits;
    } else {
      ++stats_.misses;
    }
  }
  if (!base) base = c10::alloc_cpu(size + kHeaderBytes);  // throws c10::Error when out of memory
  *static_cast<Header*>(base) = {owner, size};
  void* data = static_cast<char*>(base) + kHeaderBytes;
  return {data, data, &LargeBlockCache::release, c10::Device(c10::DeviceType::CPU)};
}

void LargeBlockCache::release(void* data) {
  if (!data) return;
  void* base = static_cast<char*>(data) - kHeaderBytes;
  const Header h = *static_cast<Header*>(base);
  if (h.owner)
    h.owner->put(base, h.size);
  else
    c10::free_cpu(base);
}

void LargeBlockCache::put(void* base, std::size_t size) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stats_.cached_bytes + size <= max_cached_) {
      free_.emplace(size, base);
      stats_.cached_bytes += size;
      return;
    }
  }
  c10::free_cpu(base);
}

LargeBlockCache::Stats LargeBlockCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void LargeBlockCache::install() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Never destroyed: tensors freed during static destruction still reach it.
    static auto* cache = new LargeBlockCache(std::size_t(1) << 20, std::size_t(2) << 30);
    c10::SetCPUAllocator(cache, /*priority=*/1);
  });
}

}  // namespace emnav::agent
