#include "agent/model/blas_gemm.h"

#include <torch/torch.h>

#include <dlfcn.h>

namespace emnav::agent {
namespace {

using SgemmFn = void (*)(const char*, const char*, const int*, const int*, const int*, const float*, const float*,
                         const int*, const float*, const int*, const float*, float*, const int*);

SgemmFn sgemm() {
  // The symbol of the library already loaded (libtorch links it); resolved once, never changes.
  static const SgemmFn fn = reinterpret_cast<SgemmFn>(dlsym(RTLD_DEFAULT, "sgemm_"));
  return fn;
}

}  // namespace

void gemm(bool trans_a, bool trans_b, std::int64_t m, std::int64_t n, std::int64_t k, float alpha, const float* a,
          std::int64_t lda, const float* b, std::int64_t ldb, float beta, float* c, std::int64_t ldc) {
  if (m == 0 || n == 0) return;
  if (const SgemmFn f = sgemm()) {
    // Column-major BLAS: row-major C = op(A) op(B) is column-major C^T = op(B)^T op(A)^T.
    const char ta = trans_a ? 'T' : 'N', tb = trans_b ? 'T' : 'N';
    const int M = int(n), N = int(m), K = int(k), LDA = int(ldb), LDB = int(lda), LDC = int(ldc);
    f(&tb, &ta, &M, &N, &K, &alpha, b, &LDA, a, &LDB, &beta, c, &LDC);
    return;
  }
  torch::NoGradGuard no_grad;
  auto view = [](const float* p, std::int64_t rows, std::int64_t cols, std::int64_t ld, bool t) {
    auto x = torch::from_blob(const_cast<float*>(p), {rows, cols}, {ld, 1});
    return t ? x.t() : x;
  };
  const auto A = view(a, trans_a ? k : m, trans_a ? m : k, lda, trans_a);
  const auto B = view(b, trans_b ? n : k, trans_b ? k : n, ldb, trans_b);
  auto C = torch::from_blob(c, {m, n}, {ldc, 1});
  if (beta == 0)
    C.copy_(torch::mm(A, B).mul_(alpha));
  else
    C.mul_(beta).add_(torch::mm(A, B), alpha);
}

}  // namespace emnav::agent
