// The large-block cache in front of LibTorch's CPU allocator (agent/train/block_cache.h): freed large
// blocks come back, already mapped, for requests of their size class; small ones and what
// exceeds the cap are freed at once.
#include "agent/train/block_cache.h"

#include <c10/core/CPUAllocator.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <thread>

using namespace emnav::agent;

TEST(LargeBlockCache, SizeClassesRoundUpByAtMostAnEighth) {
  for (const std::size_t n : {1ul << 20, (1ul << 20) + 1, 3ul << 20, 42'000'000ul, 1ul << 31}) {
    const std::size_t c = LargeBlockCache::sizeClass(n);
    EXPECT_GE(c, n);
    EXPECT_LE(double(c), 1.125 * double(n)) << n;
    EXPECT_EQ(LargeBlockCache::sizeClass(c), c) << n;  // a class is its own class
  }
  EXPECT_EQ(LargeBlockCache::sizeClass(1ul << 20), 1ul << 20);
  EXPECT_EQ(LargeBlockCache::sizeClass((1ul << 20) + 1), (1ul << 20) + (1ul << 17));
}

TEST(LargeBlockCache, ReusesFreedBlocksUpToItsCap) {
  LargeBlockCache cache(1 << 20, 8 << 20);
  void* first = nullptr;
  {
    c10::DataPtr a = cache.allocate(3 << 20);
    first = a.get();
    std::memset(a.get(), 1, 3 << 20);  // usable over its whole size
  }
  EXPECT_EQ(cache.stats().cached_bytes, std::size_t(3) << 20);
  {
    c10::DataPtr b = cache.allocate((3 << 20) - 1000);  // the same class: the same block
    EXPECT_EQ(b.get(), first);
    c10::DataPtr c = cache.allocate(3 << 20);  // that block is taken: a new one
    EXPECT_NE(c.get(), first);
    EXPECT_EQ(cache.stats().cached_bytes, 0u);
  }
  EXPECT_EQ(cache.stats().hits, 1u);
  EXPECT_EQ(cache.stats().misses, 2u);
  EXPECT_EQ(cache.stats().cached_bytes, std::size_t(6) << 20);
  {
    c10::DataPtr small = cache.allocate(1000);                          // below the minimum: not counted, not cached
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(small.get()) % 64, 0u);  // aligned as LibTorch's
    c10::DataPtr huge = cache.allocate(5 << 20);                        // freed beyond the 8 MiB cap: released
    c10::DataPtr larger = cache.allocate(7 << 20);                      // no free block of 7 MiB or a little more
    EXPECT_NE(larger.get(), first);
  }
  EXPECT_EQ(cache.stats().cached_bytes, std::size_t(6) << 20);
  EXPECT_EQ(cache.stats().hits, 1u);
  // A request for less takes a free block of up to twice its size.
  c10::DataPtr half = cache.allocate((3 << 20) / 2 + 1);
  EXPECT_EQ(cache.stats().hits, 2u);
}

TEST(LargeBlockCache, ServesLibTorchAcrossThreadsAndRawUsers) {
  LargeBlockCache::install();
  LargeBlockCache::install();  // once only
  c10::Allocator* cpu = c10::GetCPUAllocator();
  ASSERT_NE(dynamic_cast<LargeBlockCache*>(cpu), nullptr);
  void* ptr = nullptr;
  std::thread([&] {
    c10::DataPtr block = cpu->allocate(4 << 20);  // made and freed on another thread
    std::memset(block.get(), 0, 4 << 20);
    ptr = block.get();
  }).join();
  c10::DataPtr again = cpu->allocate(4 << 20);
  EXPECT_EQ(again.get(), ptr);  // the freed block, reused here
  // oneDNN's way: a raw pointer, freed through raw_deleter(); small or large.
  for (const std::size_t n : {std::size_t(100), std::size_t(3) << 20}) {
    void* raw = cpu->raw_allocate(n);
    ASSERT_NE(raw, nullptr);
    std::memset(raw, 1, n);
    cpu->raw_deallocate(raw);
  }
}
