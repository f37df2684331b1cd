// A cache of large CPU blocks in front of LibTorch's CPU allocator. glibc gives a thread other
// than the main one its own arena, made of 64 MiB heaps; blocks of tens of MiB there (the paper
// preset's observation batch, 42 MiB, made afresh every iteration) are returned to the kernel
// when freed and cost a page fault per 4 KiB when made again: 31,000 an iteration in the
// second data-parallel worker, which ran 25 % slower than the first. Reused blocks are
// already mapped. Small blocks are malloc'd and freed as LibTorch's default allocator does
// them (glibc's per-thread arenas serve those without contention).
#pragma once

#include <c10/core/Allocator.h>

#include <cstddef>
#include <map>
#include <mutex>

namespace emnav::agent {

class LargeBlockCache final : public c10::Allocator {
 public:
  // Blocks of at least `min_bytes` are cached, rounded up to a size class (at most 1/8 more);
  // at most `max_cached_bytes` of free blocks are kept, and a block that would exceed it is
  // freed. Every block must be freed before the cache is destroyed.
  LargeBlockCache(std::size_t min_bytes, std::size_t max_cached_bytes);
  ~LargeBlockCache() override;
  LargeBlockCache(const LargeBlockCache&) = delete;
  LargeBlockCache& operator=(const LargeBlockCache&) = delete;

  c10::DataPtr allocate(std::size_t bytes) const override;
  // Frees any block of this cache (LibTorch's raw_allocate users, e.g. oneDNN, need one).
  c10::DeleterFnPtr raw_deleter() const override { return &release; }

  struct Stats {
    std::size_t hits = 0, misses = 0;  // cached-size requests served from the cache or made anew
    std::size_t cached_bytes = 0;      // free blocks held now
  };
  Stats stats() const;

  // The block size a cached request of `bytes` gets.
  static std::size_t sizeClass(std::size_t bytes);

  // Installs one process-wide cache as LibTorch's CPU allocator (once; later calls do nothing).
  // Tensors made before keep their own deleter, so mixing the two is safe.
  static void install();

 private:
  // Each block starts with a header (its cache, or null when not cached, and its size class)
  // and hands out the memory after it, so that the pointer alone finds its way back.
  struct Header;
  static void release(void* data);
  void put(void* base, std::size_t size) const;

  std::size_t min_bytes_, max_cached_;
  mutable std::mutex mutex_;
  mutable std::multimap<std::size_t, void*> free_;  // size class -> block (its header's address)
  mutable Stats stats_;
};

}  // namespace emnav::agent
