// torch::bmm's function as one autograd node whose batch loop calls the BLAS directly
// (blas_gemm.h). LibTorch's CPU bmm (no MKL) loops over the batch with three select ops and an
// addmm each, forward and backward, about 4-6 us a matrix: the attentions' products are a few
// thousand multiply-adds per matrix (one query against 36 views), over up to T x B = 300
// matrices. Profiled at the small preset, bmm and its selects were 10-15 % of an iteration.
#pragma once

#include <torch/torch.h>

namespace emnav::agent {

// a [N, r, k] by b [N, k, c] -> [N, r, c], float. Row-major or transposed views (a
// transpose() of either, of any batch stride) are read in place; other layouts are copied.
// Gradients reach both operands. Throws std::invalid_argument on other shapes or types.
torch::Tensor batchedMatmul(const torch::Tensor& a, const torch::Tensor& b);

}  // namespace emnav::agent
