// Process-wide LibTorch set-up that every agent command does first: thread count, which BLAS
// is live (Debian's libtorch silently runs on the ~30x slower reference BLAS unless
// libopenblas0-openmp provides libblas.so.3), and the allocator tuning. Plain header (no torch).
#pragma once

#include <string>

namespace emnav::agent {

struct BlasInfo {
  std::string library;  // resolved file that provides sgemm_, e.g. .../openblas-openmp/libblas.so.3
  std::string kind;     // "openblas-openmp", "openblas-pthread", "openblas-serial", "reference", "unknown"
  double gflops = 0;    // measured on a 512x512 float matmul
  int threads = 0;      // torch::get_num_threads()
  bool reference() const { return kind == "reference"; }
};

// Sets torch's intra-op threads (OpenBLAS-openmp follows them), inspects the BLAS and logs a
// loud warning when it is the reference one. Returns what it found.
BlasInfo configureTorch(int threads, bool warn = true);
BlasInfo inspectBlas();

// glibc malloc returns big blocks (>= 128 KiB, the dynamic mmap threshold) to the kernel
// and every new one costs a page fault per 4 KiB on first touch (12-15 us here); autograd
// allocates fresh gradient buffers every step. Keeping freed memory in the heap makes
// reuse fault-free. See docs/results/agent-notebook.md for the measurements behind the choice.
enum class AllocatorTuning { kNone, kKeepHeap };
void tuneAllocator(AllocatorTuning t);
// What `GLIBC_TUNABLES` says (empty when unset), for the run's config.
std::string glibcTunables();

}  // namespace emnav::agent
