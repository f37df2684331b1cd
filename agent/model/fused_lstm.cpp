#include "agent/model/fused_lstm.h"

#include "agent/model/blas_gemm.h"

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

// A step's per-element part takes tanh(x) as 2 sigmoid(2x) - 1, so that its activations are
// one sigmoid over every gate (of every direction, in a sequence) and its tanh(c) another: 4
// ATen calls a token instead of 12, each a few microseconds at the encoder's sizes (against
// 1e-7 of rounding).
// cellStateFromSigmoids: gates holds sigmoids, g's of the doubled pre-activation; writes g back
// as tanh (the backward reads it), c = f * c_prev + i * g, and c2 = 2c for the next sigmoid.
void cellStateFromSigmoids(int64_t n, int64_t H, float* gates, const float* c_prev, float* c, float* c2) {
  for (int64_t r = 0; r < n; ++r) {
    const float *i = gates + r * 4 * H, *f = i + H;
    float *g = gates + r * 4 * H + 2 * H, *cr = c + r * H, *c2r = c2 + r * H;
    const float* pr = c_prev ? c_prev + r * H : nullptr;
    for (int64_t j = 0; j < H; ++j) {
      g[j] = 2.0f * g[j] - 1.0f;
      cr[j] = (pr ? f[j] * pr[j] : 0.0f) + i[j] * g[j];
      c2r[j] = 2.0f * cr[j];
    }
  }
}

// tc: the sigmoids of 2c, replaced by tanh(c) = 2s - 1; h = o * tanh(c).
void cellOutputFromSigmoids(int64_t n, int64_t H, const float* gates, float* tc, float* h) {
  for (int64_t r = 0; r < n; ++r) {
    const float* o = gates + r * 4 * H + 3 * H;
    for (int64_t j = 0; j < H; ++j) {
      tc[r * H + j] = 2.0f * tc[r * H + j] - 1.0f;
      h[r * H + j] = o[j] * tc[r * H + j];
    }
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

// A cell's per-element part on its pre-activations [B, 4H] (left holding the activations).
struct CellOutput {
  torch::Tensor h, c, tc;  // h', c', tanh(c')
};
CellOutput finishCell(const torch::Tensor& gates, const torch::Tensor& c_prev) {
  const int64_t B = gates.size(0), H = gates.size(1) / 4;
  CellOutput out{torch::empty({B, H}), torch::empty({B, H}), torch::empty({B, H})};
  gates.narrow(1, 2 * H, H).mul_(2);
  gates.sigmoid_();
  cellStateFromSigmoids(B, H, gates.data_ptr<float>(), c_prev.data_ptr<float>(), out.c.data_ptr<float>(),
                        out.tc.data_ptr<float>());
  out.tc.sigmoid_();
  cellOutputFromSigmoids(B, H, gates.data_ptr<float>(), out.tc.data_ptr<float>(), out.h.data_ptr<float>());
  return out;
}

// {the gate gradients [B, 4H], the gradient reaching c_prev} from a cell node's incoming
// gradients {dh', dc'} (undefined: zero).
std::pair<torch::Tensor, torch::Tensor> cellGradients(const variable_list& grads, const torch::Tensor& gates,
                                                      const torch::Tensor& tc, const torch::Tensor& c_prev) {
  const int64_t B = gates.size(0), H = gates.size(1) / 4;
  const auto dh = grads[0].defined() ? grads[0].contiguous() : torch::zeros({B, H});
  auto dc = grads[1].defined() ? grads[1].contiguous().clone() : torch::zeros({B, H});
  auto dgates = torch::empty({B, 4 * H});
  cellBackward(B, H, gates.data_ptr<float>(), tc.data_ptr<float>(), c_prev.data_ptr<float>(), nullptr,
               dh.data_ptr<float>(), dc.data_ptr<float>(), dgates.data_ptr<float>());
  return {dgates, dc};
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
    const CellOutput out = finishCell(gates, c);
    ctx->save_for_backward({x, h, c, w_ih, w_hh, gates, out.tc});
    return {out.h, out.c};
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const auto s = ctx->get_saved_variables();
    const auto &x = s[0], &h = s[1], &c = s[2], &w_ih = s[3], &w_hh = s[4], &gates = s[5], &tc = s[6];
    const int64_t B = x.size(0), I = x.size(1), H = h.size(1), G = 4 * H;
    const auto [dgates, dc] = cellGradients(grads, gates, tc, c);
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
    // The recurrence reads W_hh^T [D, H, 4H]: rows in order, about 1.4x faster than through the
    // transpose at 32 x 64 by 64 x 256. Its g columns are doubled (the sigmoid form of tanh).
    auto w_hh_t = w_hh.transpose(1, 2).contiguous();
    w_hh_t.narrow(2, 2 * H, H).mul_(2);
    const auto xp = toPacked(x, p);  // [D, P, I]
    // Every token's input part of the gates at once, then the biases (g doubled); the
    // activations replace the pre-activations in place.
    auto gates = torch::empty({D, P, G});
    for (int64_t d = 0; d < D; ++d)
      gemm(false, true, P, G, I, 1.0f, xp[d].data_ptr<float>(), I, w_ih[d].data_ptr<float>(), I, 0.0f,
           gates[d].data_ptr<float>(), G);
    gates.add_((b_ih + b_hh).unsqueeze(1));
    gates.narrow(2, 2 * H, H).mul_(2);
    auto hs = torch::empty({D, P, H}), cs = torch::empty({D, P, H}), tcs = torch::empty({D, P, H});
    float *gp = gates.data_ptr<float>(), *hp = hs.data_ptr<float>(), *cp = cs.data_ptr<float>();
    float* tp = tcs.data_ptr<float>();
    const float* wt = w_hh_t.data_ptr<float>();
    for (int64_t t = 0; t < L; ++t) {
      const int64_t n = p.n[t], o = p.offset[t];
      if (n == 0) break;
      // The running rows' recurrent part: their previous states are the first n of token t-1.
      if (t > 0)
        for (int64_t d = 0; d < D; ++d)
          gemm(false, false, n, G, H, 1.0f, hp + (d * P + p.offset[t - 1]) * H, H, wt + d * H * G, G, 1.0f,
               gp + (d * P + o) * G, G);
      gates.narrow(1, o, n).sigmoid_();  // [D, n, 4H]: every direction at once
      for (int64_t d = 0; d < D; ++d)
        cellStateFromSigmoids(n, H, gp + (d * P + o) * G, t > 0 ? cp + (d * P + p.offset[t - 1]) * H : nullptr,
                              cp + (d * P + o) * H, tp + (d * P + o) * H);
      tcs.narrow(1, o, n).sigmoid_();
      for (int64_t d = 0; d < D; ++d)
        cellOutputFromSigmoids(n, H, gp + (d * P + o) * G, tp + (d * P + o) * H, hp + (d * P + o) * H);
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
    const float* whp = w_hh.data_ptr<float>();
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
          gemm(false, false, n, H, G, 1.0f, dgp + (d * P + o) * G, G, whp + d * G * H, H, 0.0f, dhp + d * B * H, H);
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

// DeferredLstmCell's node made before the first step: every step's gate offsets [T, B, 4H]
// (the biases and x_fixed's part) from the weights. Its input gradient is every step's gate
// gradients, so it runs after all the steps' backward, and computes the weights' gradients
// from them and the rows the steps recorded (xs, hs).
struct DeferredWeightsFn : torch::autograd::Function<DeferredWeightsFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x_fixed, const torch::Tensor& w_ih_in,
                               const torch::Tensor& /*w_hh: an input for its gradient*/, const torch::Tensor& b_ih,
                               const torch::Tensor& b_hh, const torch::Tensor& xs, const torch::Tensor& hs) {
    const auto w_ih = w_ih_in.contiguous();
    const int64_t T = x_fixed.size(0), B = x_fixed.size(1), F = x_fixed.size(2), G = w_ih.size(0);
    const int64_t I = w_ih.size(1) - F;
    auto offsets = (b_ih + b_hh).expand({T, B, G}).contiguous();
    if (F > 0)
      gemm(false, true, T * B, G, F, 1.0f, x_fixed.data_ptr<float>(), F, w_ih.data_ptr<float>() + I, w_ih.size(1), 1.0f,
           offsets.data_ptr<float>(), G);
    ctx->save_for_backward({x_fixed, w_ih});
    // Written by the steps after this forward: kept out of save_for_backward's version checks.
    ctx->saved_data["xs"] = xs;
    ctx->saved_data["hs"] = hs;
    return offsets;
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const auto s = ctx->get_saved_variables();
    const auto &x_fixed = s[0], &w_ih = s[1];
    const auto xs = ctx->saved_data["xs"].toTensor(), hs = ctx->saved_data["hs"].toTensor();
    const int64_t T = x_fixed.size(0), B = x_fixed.size(1), F = x_fixed.size(2), G = w_ih.size(0);
    const int64_t W = w_ih.size(1), I = W - F, H = hs.size(2), R = T * B;
    const auto dg = grads[0].contiguous();  // [T, B, 4H]: every step's gate gradients
    const float* dgp = dg.data_ptr<float>();
    auto d_w_ih = torch::empty_like(w_ih), d_w_hh = torch::empty({G, H});
    gemm(true, false, G, I, R, 1.0f, dgp, G, xs.data_ptr<float>(), I, 0.0f, d_w_ih.data_ptr<float>(), W);
    if (F > 0)
      gemm(true, false, G, F, R, 1.0f, dgp, G, x_fixed.data_ptr<float>(), F, 0.0f, d_w_ih.data_ptr<float>() + I, W);
    gemm(true, false, G, H, R, 1.0f, dgp, G, hs.data_ptr<float>(), H, 0.0f, d_w_hh.data_ptr<float>(), H);
    torch::Tensor d_fixed;
    if (F > 0 && ctx->needs_input_grad(0)) {
      d_fixed = torch::empty({T, B, F});
      gemm(false, false, R, F, G, 1.0f, dgp, G, w_ih.data_ptr<float>() + I, W, 0.0f, d_fixed.data_ptr<float>(), F);
    }
    auto d_bias = dg.view({R, G}).sum(0);
    return {d_fixed, d_w_ih, d_w_hh, d_bias, d_bias.clone(), torch::Tensor(), torch::Tensor()};
  }
};

// One DeferredLstmCell step: records x and h for the deferred node, and returns the gradients
// of x, h, c and the step's gate offsets (its gate gradients, which reach the deferred node).
struct DeferredStepFn : torch::autograd::Function<DeferredStepFn> {
  static variable_list forward(AutogradContext* ctx, const torch::Tensor& x_in, const torch::Tensor& h_in,
                               const torch::Tensor& c_in, const torch::Tensor& offsets, const torch::Tensor& w_ih,
                               const torch::Tensor& w_hh, const torch::Tensor& x_row, const torch::Tensor& h_row) {
    const auto x = x_in.contiguous(), h = h_in.contiguous(), c = c_in.contiguous();
    const int64_t B = x.size(0), I = x.size(1), H = h.size(1), G = 4 * H;
    std::memcpy(x_row.data_ptr<float>(), x.data_ptr<float>(), sizeof(float) * B * I);
    std::memcpy(h_row.data_ptr<float>(), h.data_ptr<float>(), sizeof(float) * B * H);
    auto gates = offsets.clone(at::MemoryFormat::Contiguous);
    gemm(false, true, B, G, I, 1.0f, x.data_ptr<float>(), I, w_ih.data_ptr<float>(), w_ih.size(1), 1.0f,
         gates.data_ptr<float>(), G);
    gemm(false, true, B, G, H, 1.0f, h.data_ptr<float>(), H, w_hh.data_ptr<float>(), H, 1.0f, gates.data_ptr<float>(),
         G);
    const CellOutput out = finishCell(gates, c);
    ctx->save_for_backward({c, gates, out.tc});
    ctx->saved_data["w_ih"] = w_ih;
    ctx->saved_data["w_hh"] = w_hh;
    ctx->saved_data["I"] = I;
    return {out.h, out.c};
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const auto s = ctx->get_saved_variables();
    const auto &c = s[0], &gates = s[1], &tc = s[2];
    const auto w_ih = ctx->saved_data["w_ih"].toTensor(), w_hh = ctx->saved_data["w_hh"].toTensor();
    const int64_t B = gates.size(0), G = gates.size(1), H = G / 4, I = ctx->saved_data["I"].toInt();
    auto [dgates, dc] = cellGradients(grads, gates, tc, c);
    auto dx = torch::empty({B, I}), dh_prev = torch::empty({B, H});
    const float* dg = dgates.data_ptr<float>();
    gemm(false, false, B, I, G, 1.0f, dg, G, w_ih.data_ptr<float>(), w_ih.size(1), 0.0f, dx.data_ptr<float>(), I);
    gemm(false, false, B, H, G, 1.0f, dg, G, w_hh.data_ptr<float>(), H, 0.0f, dh_prev.data_ptr<float>(), H);
    return {dx, dh_prev, dc, dgates, torch::Tensor(), torch::Tensor(), torch::Tensor(), torch::Tensor()};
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

DeferredLstmCell::DeferredLstmCell(int64_t steps, int64_t batch, const torch::Tensor& x_fixed_in,
                                   const torch::Tensor& w_ih, const torch::Tensor& w_hh, const torch::Tensor& b_ih,
                                   const torch::Tensor& b_hh) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("DeferredLstmCell: " + what); };
  const auto x_fixed = x_fixed_in.defined() ? x_fixed_in : torch::zeros({steps, batch, 0});
  for (const auto* t : {&x_fixed, &w_ih, &w_hh, &b_ih, &b_hh})
    if (t->scalar_type() != torch::kFloat) fail("float tensors only");
  if (steps < 1 || batch < 1) fail("no steps or no rows");
  if (x_fixed.dim() != 3 || x_fixed.size(0) != steps || x_fixed.size(1) != batch || w_ih.dim() != 2 ||
      w_hh.dim() != 2 || w_ih.size(0) != 4 * w_hh.size(1) || w_hh.size(0) != w_ih.size(0) ||
      w_ih.size(1) <= x_fixed.size(2) || b_ih.dim() != 1 || b_ih.size(0) != w_ih.size(0) ||
      b_hh.sizes() != b_ih.sizes())
    fail("inconsistent shapes");
  const int64_t I = w_ih.size(1) - x_fixed.size(2), H = w_hh.size(1);
  w_ih_ = w_ih.detach().contiguous(), w_hh_ = w_hh.detach().contiguous();
  // Zeros: the rows of steps never run then add nothing (their gate gradients are zero too).
  xs_ = torch::zeros({steps, batch, I}), hs_ = torch::zeros({steps, batch, H});
  offsets_ = DeferredWeightsFn::apply(x_fixed.contiguous(), w_ih, w_hh, b_ih, b_hh, xs_, hs_).unbind(0);
}

std::pair<torch::Tensor, torch::Tensor> DeferredLstmCell::step(const torch::Tensor& x, const torch::Tensor& h,
                                                               const torch::Tensor& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("DeferredLstmCell::step: " + what); };
  if (step_ >= int64_t(offsets_.size())) fail("more steps than the replay has");
  const int64_t B = xs_.size(1), I = xs_.size(2), H = hs_.size(2);
  for (const auto* t : {&x, &h, &c})
    if (t->scalar_type() != torch::kFloat) fail("float tensors only");
  if (x.dim() != 2 || x.size(0) != B || x.size(1) != I || h.dim() != 2 || h.size(0) != B || h.size(1) != H ||
      c.sizes() != h.sizes())
    fail("inconsistent shapes");
  const auto out = DeferredStepFn::apply(x, h, c, offsets_[std::size_t(step_)], w_ih_, w_hh_, xs_[step_], hs_[step_]);
  ++step_;
  return {out[0], out[1]};
}

}  // namespace emnav::agent
