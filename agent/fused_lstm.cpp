#include "agent/fused_lstm.h"

#include "agent/blas_gemm.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace emnav::agent {
namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// A packed sequence: rows sorted by length, longest first, so that the rows still running at
// token t are the first n[t]; token t's rows are packed rows offset[t] .. offset[t] + n[t].
struct Packing {
  std::vector<int64_t> n, offset, order;  // order[r]: the batch row of sorted row r
  int64_t rows() const { return offset.back(); }
};

Packing pack(const torch::Tensor& lengths, int64_t L) {
  const auto len = lengths.contiguous();
  const int64_t* l = len.data_ptr<int64_t>();
  const int64_t B = len.numel();
  Packing p;
  p.order.resize(std::size_t(B));
  std::iota(p.order.begin(), p.order.end(), 0);
  std::stable_sort(p.order.begin(), p.order.end(), [l](int64_t a, int64_t b) { return l[a] > l[b]; });
  p.n.assign(std::size_t(L), 0);
  p.offset.assign(std::size_t(L) + 1, 0);
  for (int64_t t = 0; t < L; ++t) {
    while (p.n[t] < B && l[p.order[p.n[t]]] > t) ++p.n[t];
    p.offset[t + 1] = p.offset[t] + p.n[t];
  }
  return p;
}

// Copies every real token's row between padded [D, B, L, W] and packed [D, P, W].
void copyRows(const Packing& p, int64_t D, int64_t B, int64_t L, int64_t W, float* padded, float* packed,
              bool to_packed) {
  for (int64_t d = 0; d < D; ++d)
    for (int64_t t = 0; t < L; ++t)
      for (int64_t r = 0; r < p.n[t]; ++r) {
        float* a = padded + ((d * B + p.order[r]) * L + t) * W;
        float* q = packed + (d * p.rows() + p.offset[t] + r) * W;
        std::memcpy(to_packed ? q : a, to_packed ? a : q, sizeof(float) * W);
      }
}

torch::Tensor toPacked(const torch::Tensor& padded, const Packing& p) {
  auto x = padded.contiguous();
  auto out = torch::empty({x.size(0), p.rows(), x.size(3)});
  copyRows(p, x.size(0), x.size(1), x.size(2), x.size(3), x.data_ptr<float>(), out.data_ptr<float>(), true);
  return out;
}

torch::Tensor toPadded(const torch::Tensor& packed, const Packing& p, int64_t B, int64_t L) {
  auto out = torch::zeros({packed.size(0), B, L, packed.size(2)});  // padding stays zero
  copyRows(p, packed.size(0), B, L, packed.size(2), out.data_ptr<float>(), packed.data_ptr<float>(), false);
  return out;
}

// One step's per-element part, in three pieces so that a sequence's step runs the ATen calls
// once for all its directions. activate: the activations in place, on any [..., 4H] view.
void activate(const torch::Tensor& gates) {
  const int64_t H = gates.size(-1) / 4;
  gates.narrow(-1, 0, 2 * H).sigmoid_();  // i, f
  gates.narrow(-1, 2 * H, H).tanh_();     // g
  gates.narrow(-1, 3 * H, H).sigmoid_();  // o
}

// c = f * c_prev + i * g over n contiguous rows (c_prev null: zero).
void cellState(int64_t n, int64_t H, const float* gates, const float* c_prev, float* c) {
  for (int64_t r = 0; r < n; ++r) {
    const float *i = gates + r * 4 * H, *f = i + H, *g = i + 2 * H;
    float* cr = c + r * H;
    if (c_prev) {
      const float* pr = c_prev + r * H;
      for (int64_t j = 0; j < H; ++j) cr[j] = f[j] * pr[j] + i[j] * g[j];
    } else {
      for (int64_t j = 0; j < H; ++j) cr[j] = i[j] * g[j];
    }
  }
}

// h = o * tanh(c), from tc = tanh(c).
void cellOutput(int64_t n, int64_t H, const float* gates, const float* tc, float* h) {
  for (int64_t r = 0; r < n; ++r) {
    const float* o = gates + r * 4 * H + 3 * H;
    for (int64_t j = 0; j < H; ++j) h[r * H + j] = o[j] * tc[r * H + j];
  }
}

// The gate gradients of one step's rows from the gradients reaching h and c (dh, dc [n, H],
// dc replaced by the gradient reaching c_prev); gh is an extra gradient on h (the output's),
// or null.
void cellBackward(int64_t n, int64_t H, const float* gates, const float* tc, const float* c_prev, const float* gh,
                  const float* dh, float* dc, float* dgates) {
  for (int64_t r = 0; r < n; ++r) {
    const float *i = gates + r * 4 * H, *f = i + H, *g = i + 2 * H, *o = i + 3 * H;
    const float *t = tc + r * H, *dhr = dh + r * H, *ghr = gh ? gh + r * H : nullptr;
    const float* pr = c_prev ? c_prev + r * H : nullptr;
    float *di = dgates + r * 4 * H, *df = di + H, *dg = di + 2 * H, *dout = di + 3 * H, *dcr = dc + r * H;
    for (int64_t j = 0; j < H; ++j) {
      const float dhv = dhr[j] + (ghr ? ghr[j] : 0.0f);
      const float dcv = dcr[j] + dhv * o[j] * (1.0f - t[j] * t[j]);
      di[j] = dcv * g[j] * i[j] * (1.0f - i[j]);
      df[j] = (pr ? dcv * pr[j] : 0.0f) * f[j] * (1.0f - f[j]);
      dg[j] = dcv * i[j] * (1.0f - g[j] * g[j]);
      dout[j] = dhv * t[j] * o[j] * (1.0f - o[j]);
      dcr[j] = dcv * f[j];
    }
  }
}

struct FusedLstmCellFn : torch::autograd::Function<FusedLstmCellFn> {
  static variable_list forward(AutogradContext* ctx, const torch::Tensor& x_in, const torch::Tensor& h_in,
                               const torch::Tensor& c_in, const torch::Tensor& w_ih_in, const torch::Tensor& w_hh_in,
                               const torch::Tensor& b_ih, const torch::Tensor& b_hh) {
    const auto x = x_in.contiguous(), h = h_in.contiguous(), c = c_in.contiguous();
    const auto w_ih = w_ih_in.contiguous(), w_hh = w_hh_in.contiguous();
    const int64_t B = x.size(0), I = x.size(1), H = h.size(1), G = 4 * H;
    auto gates = (b_ih + b_hh).expand({B, G}).contiguous();
    gemm(false, true, B, G, I, 1.0f, x.data_ptr<float>(), I, w_ih.data_ptr<float>(), I, 1.0f, gates.data_ptr<float>(),
         G);
    gemm(false, true, B, G, H, 1.0f, h.data_ptr<float>(), H, w_hh.data_ptr<float>(), H, 1.0f, gates.data_ptr<float>(),
         G);
    auto c_next = torch::empty({B, H}), tc = torch::empty({B, H}), h_next = torch::empty({B, H});
    activate(gates);
    cellState(B, H, gates.data_ptr<float>(), c.data_ptr<float>(), c_next.data_ptr<float>());
    at::tanh_out(tc, c_next);
    cellOutput(B, H, gates.data_ptr<float>(), tc.data_ptr<float>(), h_next.data_ptr<float>());
    ctx->save_for_backward({x, h, c, w_ih, w_hh, gates, tc});
    return {h_next, c_next};
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const auto s = ctx->get_saved_variables();
    const auto &x = s[0], &h = s[1], &c = s[2], &w_ih = s[3], &w_hh = s[4], &gates = s[5], &tc = s[6];
    const int64_t B = x.size(0), I = x.size(1), H = h.size(1), G = 4 * H;
    const auto dh = grads[0].defined() ? grads[0].contiguous() : torch::zeros({B, H});
    auto dc = grads[1].defined() ? grads[1].contiguous().clone() : torch::zeros({B, H});
    auto dgates = torch::empty({B, G});
    cellBackward(B, H, gates.data_ptr<float>(), tc.data_ptr<float>(), c.data_ptr<float>(), nullptr,
                 dh.data_ptr<float>(), dc.data_ptr<float>(), dgates.data_ptr<float>());
    auto dx = torch::empty({B, I}), dh_prev = torch::empty({B, H});
    auto d_w_ih = torch::empty_like(w_ih), d_w_hh = torch::empty_like(w_hh);
    const float* dg = dgates.data_ptr<float>();
    gemm(false, false, B, I, G, 1.0f, dg, G, w_ih.data_ptr<float>(), I, 0.0f, dx.data_ptr<float>(), I);
    gemm(false, false, B, H, G, 1.0f, dg, G, w_hh.data_ptr<float>(), H, 0.0f, dh_prev.data_ptr<float>(), H);
    gemm(true, false, G, I, B, 1.0f, dg, G, x.data_ptr<float>(), I, 0.0f, d_w_ih.data_ptr<float>(), I);
    gemm(true, false, G, H, B, 1.0f, dg, G, h.data_ptr<float>(), H, 0.0f, d_w_hh.data_ptr<float>(), H);
    auto d_bias = dgates.sum(0);
    return {dx, dh_prev, dc, d_w_ih, d_w_hh, d_bias, d_bias.clone()};
  }
};

struct FusedLstmFn : torch::autograd::Function<FusedLstmFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x, const torch::Tensor& lengths,
                               const torch::Tensor& w_ih_in, const torch::Tensor& w_hh_in, const torch::Tensor& b_ih,
                               const torch::Tensor& b_hh) {
    const int64_t D = x.size(0), B = x.size(1), L = x.size(2), I = x.size(3), H = w_hh_in.size(2), G = 4 * H;
    const Packing p = pack(lengths, L);
    const int64_t P = p.rows();
    const auto w_ih = w_ih_in.contiguous(), w_hh = w_hh_in.contiguous();
    const auto xp = toPacked(x, p);  // [D, P, I]
    // Every token's input part of the gates at once, then the biases; the activations replace
    // the pre-activations in place.
    auto gates = torch::empty({D, P, G});
    for (int64_t d = 0; d < D; ++d)
      gemm(false, true, P, G, I, 1.0f, xp[d].data_ptr<float>(), I, w_ih[d].data_ptr<float>(), I, 0.0f,
           gates[d].data_ptr<float>(), G);
    gates.add_((b_ih + b_hh).unsqueeze(1));
    auto hs = torch::empty({D, P, H}), cs = torch::empty({D, P, H}), tcs = torch::empty({D, P, H});
    float *gp = gates.data_ptr<float>(), *hp = hs.data_ptr<float>(), *cp = cs.data_ptr<float>();
    const float* tp = tcs.data_ptr<float>();
    for (int64_t t = 0; t < L; ++t) {
      const int64_t n = p.n[t], o = p.offset[t];
      if (n == 0) break;
      // The running rows' recurrent part: their previous states are the first n of token t-1.
      if (t > 0)
        for (int64_t d = 0; d < D; ++d)
          gemm(false, true, n, G, H, 1.0f, hp + (d * P + p.offset[t - 1]) * H, H, w_hh[d].data_ptr<float>(), H, 1.0f,
               gp + (d * P + o) * G, G);
      activate(gates.narrow(1, o, n));  // [D, n, 4H]: every direction at once
      for (int64_t d = 0; d < D; ++d)
        cellState(n, H, gp + (d * P + o) * G, t > 0 ? cp + (d * P + p.offset[t - 1]) * H : nullptr,
                  cp + (d * P + o) * H);
      auto tc = tcs.narrow(1, o, n);
      at::tanh_out(tc, cs.narrow(1, o, n));
      for (int64_t d = 0; d < D; ++d)
        cellOutput(n, H, gp + (d * P + o) * G, tp + (d * P + o) * H, hp + (d * P + o) * H);
    }
    ctx->save_for_backward({xp, w_ih, w_hh, gates, cs, tcs, hs, lengths});
    ctx->saved_data["B"] = B;
    return toPadded(hs, p, B, L);  // [D, B, L, H]
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const auto s = ctx->get_saved_variables();
    const auto &xp = s[0], &w_ih = s[1], &w_hh = s[2], &gates = s[3], &cs = s[4], &tcs = s[5], &hs = s[6];
    const int64_t B = ctx->saved_data["B"].toInt(), L = grads[0].size(2);
    const Packing p = pack(s[7], L);
    const int64_t D = gates.size(0), P = gates.size(1), G = gates.size(2), H = G / 4, I = xp.size(2);
    const auto go = toPacked(grads[0], p);  // [D, P, H]
    auto dgates = torch::empty({D, P, G});
    auto dh = torch::zeros({D, B, H}), dc = torch::zeros({D, B, H});  // by sorted row
    const float *gp = gates.data_ptr<float>(), *tp = tcs.data_ptr<float>(), *op = go.data_ptr<float>();
    const float* cp = cs.data_ptr<float>();
    float *dgp = dgates.data_ptr<float>(), *dhp = dh.data_ptr<float>(), *dcp = dc.data_ptr<float>();
    // Going back from the last token, a row joins at its own last token with zero state
    // gradients: rows beyond n[t+1] were never written.
    for (int64_t t = L - 1; t >= 0; --t) {
      const int64_t n = p.n[t], o = p.offset[t];
      if (n == 0) continue;
      for (int64_t d = 0; d < D; ++d) {
        const int64_t row = d * P + o;
        cellBackward(n, H, gp + row * G, tp + row * H, t > 0 ? cp + (d * P + p.offset[t - 1]) * H : nullptr,
                     op + row * H, dhp + d * B * H, dcp + d * B * H, dgp + row * G);
        // The gradient reaching h_{t-1} of the running rows: dgates_t * W_hh.
        if (t > 0)
          gemm(false, false, n, H, G, 1.0f, dgp + (d * P + o) * G, G, w_hh[d].data_ptr<float>(), H, 0.0f,
               dhp + d * B * H, H);
      }
    }
    // h_{t-1} aligned with token t's packed rows (token 0's recurrent input is zero), so that
    // W_hh's gradient is one product over all tokens.
    auto h_prev = torch::zeros({D, P, H});
    for (int64_t d = 0; d < D; ++d)
      for (int64_t t = 1; t < L && p.n[t] > 0; ++t)
        std::memcpy(h_prev.data_ptr<float>() + (d * P + p.offset[t]) * H,
                    hs.data_ptr<float>() + (d * P + p.offset[t - 1]) * H, sizeof(float) * p.n[t] * H);
    auto d_w_ih = torch::empty_like(w_ih), d_w_hh = torch::empty_like(w_hh);
    auto dxp = torch::empty({D, P, I});
    for (int64_t d = 0; d < D; ++d) {
      const float* dg = dgp + d * P * G;
      gemm(true, false, G, I, P, 1.0f, dg, G, xp[d].data_ptr<float>(), I, 0.0f, d_w_ih[d].data_ptr<float>(), I);
      gemm(true, false, G, H, P, 1.0f, dg, G, h_prev[d].data_ptr<float>(), H, 0.0f, d_w_hh[d].data_ptr<float>(), H);
      gemm(false, false, P, I, G, 1.0f, dg, G, w_ih[d].data_ptr<float>(), I, 0.0f, dxp[d].data_ptr<float>(), I);
    }
    auto d_bias = dgates.sum(1);
    return {toPadded(dxp, p, B, L), torch::Tensor(), d_w_ih, d_w_hh, d_bias, d_bias.clone()};
  }
};

}  // namespace

torch::Tensor fusedLstm(const torch::Tensor& x, const torch::Tensor& lengths, const torch::Tensor& w_ih,
                        const torch::Tensor& w_hh, const torch::Tensor& b_ih, const torch::Tensor& b_hh) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("fusedLstm: " + what); };
  if (x.dim() != 4 || w_ih.dim() != 3 || w_hh.dim() != 3 || b_ih.dim() != 2 || b_hh.dim() != 2)
    fail("expected x [D, B, L, I]");
  const int64_t D = x.size(0), B = x.size(1), L = x.size(2), I = x.size(3), H = w_hh.size(2);
  if (x.scalar_type() != torch::kFloat || w_ih.scalar_type() != torch::kFloat || w_hh.scalar_type() != torch::kFloat ||
      b_ih.scalar_type() != torch::kFloat || b_hh.scalar_type() != torch::kFloat)
    fail("float tensors only");
  if (w_ih.size(0) != D || w_ih.size(1) != 4 * H || w_ih.size(2) != I || w_hh.size(0) != D || w_hh.size(1) != 4 * H ||
      b_ih.sizes() != w_ih.sizes().slice(0, 2) || b_hh.sizes() != b_ih.sizes())
    fail("weights of the wrong shape for x");
  if (lengths.dim() != 1 || lengths.size(0) != B || lengths.scalar_type() != torch::kLong)
    fail("lengths must be int64 [B]");
  if (B > 0 && (lengths.min().item<int64_t>() < 0 || lengths.max().item<int64_t>() > L))
    fail("lengths must be within [0, L]");
  if (L == 0 || B == 0) return torch::zeros({D, B, L, H});
  return FusedLstmFn::apply(x, lengths, w_ih, w_hh, b_ih, b_hh);
}

std::pair<torch::Tensor, torch::Tensor> fusedLstmCell(const torch::Tensor& x, const torch::Tensor& h,
                                                      const torch::Tensor& c, const torch::Tensor& w_ih,
                                                      const torch::Tensor& w_hh, const torch::Tensor& b_ih,
                                                      const torch::Tensor& b_hh) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("fusedLstmCell: " + what); };
  for (const auto* t : {&x, &h, &c, &w_ih, &w_hh, &b_ih, &b_hh})
    if (t->scalar_type() != torch::kFloat) fail("float tensors only");
  if (x.dim() != 2 || h.dim() != 2 || c.sizes() != h.sizes() || h.size(0) != x.size(0) || w_ih.dim() != 2 ||
      w_ih.size(0) != 4 * h.size(1) || w_ih.size(1) != x.size(1) || w_hh.dim() != 2 || w_hh.size(0) != w_ih.size(0) ||
      w_hh.size(1) != h.size(1) || b_ih.dim() != 1 || b_ih.size(0) != w_ih.size(0) || b_hh.sizes() != b_ih.sizes())
    fail("inconsistent shapes");
  const auto out = FusedLstmCellFn::apply(x, h, c, w_ih, w_hh, b_ih, b_hh);
  return {out[0], out[1]};
}

}  // namespace emnav::agent
