#include "agent/train/runtime.h"

#include "agent/train/block_cache.h"

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <dlfcn.h>
#include <malloc.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

namespace emnav::agent {

BlasInfo inspectBlas() {
  BlasInfo info;
  info.threads = torch::get_num_threads();
  if (void* sym = dlsym(RTLD_DEFAULT, "sgemm_")) {
    Dl_info dl{};
    if (dladdr(sym, &dl) && dl.dli_fname) {
      std::error_code ec;
      auto real = std::filesystem::canonical(dl.dli_fname, ec);
      info.library = ec ? dl.dli_fname : real.string();
    }
  }
  using ParallelFn = int (*)();
  if (auto par = reinterpret_cast<ParallelFn>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"))) {
    const int p = par();  // 0 sequential, 1 pthreads, 2 OpenMP
    info.kind = p == 2 ? "openblas-openmp" : p == 1 ? "openblas-pthread" : "openblas-serial";
  } else if (info.library.find("/blas/") != std::string::npos || info.library.find("libblas") != std::string::npos) {
    info.kind = "reference";
  } else {
    info.kind = "unknown";
  }
  // Timing is the ground truth whatever the library says.
  torch::NoGradGuard no_grad;
  auto a = torch::randn({512, 512}), b = torch::randn({512, 512});
  auto c = torch::mm(a, b);
  const int reps = 5;
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) c = torch::mm(a, b);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  info.gflops = reps * 2.0 * 512 * 512 * 512 / s / 1e9;
  return info;
}

BlasInfo configureTorch(int threads, bool warn) {
  torch::set_num_threads(threads > 0 ? threads : 1);
  auto info = inspectBlas();
  if (warn && info.reference()) {
    spdlog::warn("**************************************************************************");
    spdlog::warn("LibTorch is running on a slow BLAS ({}, {}, {:.1f} GFLOP/s on 512x512).", info.kind,
                 info.library.empty() ? "?" : info.library, info.gflops);
    spdlog::warn("Training will be ~30x slower. Install OpenBLAS (openmp build):");
    spdlog::warn("  apt-get install libopenblas0-openmp   (or tools/install-deps.sh)");
    spdlog::warn("  update-alternatives --display libblas.so.3-x86_64-linux-gnu");
    spdlog::warn("**************************************************************************");
  } else if (warn && info.gflops < 15.0) {
    // OpenBLAS measured ~100 GFLOP/s per thread here when idle; far less means contention.
    spdlog::warn("BLAS ({}) measured only {:.1f} GFLOP/s on 512x512: is the machine busy?", info.kind, info.gflops);
  } else if (warn && info.kind == "openblas-pthread") {
    spdlog::warn("BLAS is the pthread OpenBLAS, which ignores the thread count; prefer libopenblas0-openmp");
  }
  return info;
}

void tuneAllocator(AllocatorTuning t) {
  if (t != AllocatorTuning::kKeepHeap) return;
  // 32 MiB is the largest threshold glibc accepts on 64-bit; setting it also switches off the
  // dynamic threshold. A large trim threshold keeps freed memory mapped for the next step.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  // Larger blocks (the paper preset's 33.6 MB LSTM weight gradient, made afresh at every step)
  // would still be mapped and unmapped each time: 200,000 page faults an iteration. None are
  // mapped now; they come from the heap and stay there.
  mallopt(M_MMAP_MAX, 0);
  // A thread's own arena still returns tens of MiB blocks to the kernel (agent/train/block_cache.h).
  LargeBlockCache::install();
}

std::string glibcTunables() {
  const char* v = std::getenv("GLIBC_TUNABLES");
  return v ? v : "";
}

}  // namespace emnav::agent
