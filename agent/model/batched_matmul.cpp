#include "agent/model/batched_matmul.h"

#include "agent/model/blas_gemm.h"

#include <algorithm>
#include <stdexcept>

namespace emnav::agent {
namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// One operand's [r x c] matrices for gemm(): row-major with leading dimension ld, or (trans)
// the transpose of row-major [c x r] ones; matrix n starts at data + n * batch_stride.
struct Operand {
  torch::Tensor tensor;  // the tensor read (a contiguous copy when the layout was neither)
  bool trans = false;
  int64_t ld = 1, batch_stride = 0;
  const float* at(int64_t n) const { return tensor.data_ptr<float>() + n * batch_stride; }
};

Operand operandOf(const torch::Tensor& x) {
  const int64_t r = x.size(1), c = x.size(2), sr = x.stride(1), sc = x.stride(2);
  // A dimension of size 1 has no meaningful stride; the BLAS still wants ld >= the row length.
  if ((c == 1 || sc == 1) && (r == 1 || sr >= c)) return {x, false, r == 1 ? std::max<int64_t>(c, 1) : sr, x.stride(0)};
  if ((r == 1 || sr == 1) && (c == 1 || sc >= r)) return {x, true, c == 1 ? std::max<int64_t>(r, 1) : sc, x.stride(0)};
  const auto y = x.contiguous();
  return {y, false, c, r * c};
}

struct BatchedMatmulFn : torch::autograd::Function<BatchedMatmulFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& a_in, const torch::Tensor& b_in) {
    const Operand a = operandOf(a_in), b = operandOf(b_in);
    const int64_t N = a_in.size(0), r = a_in.size(1), k = a_in.size(2), c = b_in.size(2);
    auto out = torch::empty({N, r, c});
    float* o = out.data_ptr<float>();
    for (int64_t n = 0; n < N; ++n)
      gemm(a.trans, b.trans, r, c, k, 1.0f, a.at(n), a.ld, b.at(n), b.ld, 0.0f, o + n * r * c, c);
    ctx->save_for_backward({a.tensor, b.tensor});
    return out;
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const auto s = ctx->get_saved_variables();
    const Operand a = operandOf(s[0]), b = operandOf(s[1]);
    const int64_t N = s[0].size(0), r = s[0].size(1), k = s[0].size(2), c = s[1].size(2);
    const auto dc = grads[0].contiguous();
    const float* d = dc.data_ptr<float>();
    torch::Tensor da, db;
    if (ctx->needs_input_grad(0)) {  // dA = dC B^T
      da = torch::empty({N, r, k});
      for (int64_t n = 0; n < N; ++n)
        gemm(false, !b.trans, r, k, c, 1.0f, d + n * r * c, c, b.at(n), b.ld, 0.0f, da.data_ptr<float>() + n * r * k,
             k);
    }
    if (ctx->needs_input_grad(1)) {  // dB = A^T dC
      db = torch::empty({N, k, c});
      for (int64_t n = 0; n < N; ++n)
        gemm(!a.trans, false, k, c, r, 1.0f, a.at(n), a.ld, d + n * r * c, c, 0.0f, db.data_ptr<float>() + n * k * c,
             c);
    }
    return {da, db};
  }
};

}  // namespace

torch::Tensor batchedMatmul(const torch::Tensor& a, const torch::Tensor& b) {
  if (a.scalar_type() != torch::kFloat || b.scalar_type() != torch::kFloat)
    throw std::invalid_argument("batchedMatmul: float tensors only");
  if (a.dim() != 3 || b.dim() != 3 || a.size(0) != b.size(0) || a.size(2) != b.size(1))
    throw std::invalid_argument("batchedMatmul: expected [N, r, k] and [N, k, c]");
  if (a.numel() == 0 || b.numel() == 0) return torch::bmm(a, b);  // nothing to multiply: no cost to save
  return BatchedMatmulFn::apply(a, b);
}

}  // namespace emnav::agent
