// Row-major float GEMM straight into the BLAS LibTorch loaded (OpenBLAS on Debian), for the
// fused kernels' many small products: at::bmm and at::baddbmm go through per-batch selects,
// dispatch and a copy of a transposed operand, several times the product's own cost at the
// language encoder's sizes (32 x 64 by 64 x 256). Falls back to at::mm when no sgemm_ is found.
#pragma once

#include <cstdint>

namespace emnav::agent {

// C [m x n] = alpha * op(A) * op(B) + beta * C, all row-major with leading dimensions lda,
// ldb, ldc (elements between rows); op(X) = X^T when trans_x. With beta == 0, C's old
// contents are ignored (they may be uninitialised).
void gemm(bool trans_a, bool trans_b, std::int64_t m, std::int64_t n, std::int64_t k, float alpha, const float* a,
          std::int64_t lda, const float* b, std::int64_t ldb, float beta, float* c, std::int64_t ldc);

}  // namespace emnav::agent
