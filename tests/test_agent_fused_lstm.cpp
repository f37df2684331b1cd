// fusedLstm: several directions, each with its own weights, and rows of different lengths
// equal torch::lstm run on each direction and each row's real tokens alone, in outputs and in
// the gradients of the inputs, weights and biases; padding is zero and gets no gradient; bad
// shapes, types and lengths are errors.
#include "agent/model/fused_lstm.h"

#include <gtest/gtest.h>

#include <optional>
#include <tuple>

using namespace emnav::agent;

namespace {

struct Inputs {
  torch::Tensor x, w_ih, w_hh, b_ih, b_hh;
  std::vector<torch::Tensor*> all() { return {&x, &w_ih, &w_hh, &b_ih, &b_hh}; }
};

Inputs randomInputs(int64_t D, int64_t B, int64_t L, int64_t I, int64_t H) {
  Inputs in;
  in.x = torch::randn({D, B, L, I}, torch::requires_grad());
  in.w_ih = (0.5 * torch::randn({D, 4 * H, I})).requires_grad_();
  in.w_hh = (0.5 * torch::randn({D, 4 * H, H})).requires_grad_();
  in.b_ih = torch::randn({D, 4 * H}, torch::requires_grad());
  in.b_hh = torch::randn({D, 4 * H}, torch::requires_grad());
  return in;
}

std::vector<torch::Tensor> takeGrads(Inputs& in) {
  std::vector<torch::Tensor> g;
  for (auto* t : in.all()) {
    g.push_back(t->grad().clone());
    t->grad().zero_();
  }
  return g;
}

}  // namespace

TEST(FusedLstm, EqualsLibTorchLstmPerDirectionAndRow) {
  torch::manual_seed(11);
  const int64_t D = 2, B = 4, L = 6, I = 5, H = 4;
  auto in = randomInputs(D, B, L, I, H);
  const std::vector<int64_t> len{3, 6, 1, 6};  // unsorted, with ties
  const auto lengths = torch::tensor(len);
  const auto weight = torch::randn({D, B, L, H});

  const auto mine = fusedLstm(in.x, lengths, in.w_ih, in.w_hh, in.b_ih, in.b_hh);
  ASSERT_EQ(mine.sizes(), (std::vector<int64_t>{D, B, L, H}));
  (mine * weight).sum().backward();
  const auto g_mine = takeGrads(in);

  // Each direction and row alone, its padding zero.
  std::vector<torch::Tensor> dirs;
  for (int64_t d = 0; d < D; ++d) {
    std::vector<torch::Tensor> rows;
    for (int64_t b = 0; b < B; ++b) {
      auto zero = torch::zeros({1, 1, H});
      auto out =
          std::get<0>(torch::lstm(in.x[d].narrow(0, b, 1).narrow(1, 0, len[b]), {zero, zero},
                                  {in.w_ih[d], in.w_hh[d], in.b_ih[d], in.b_hh[d]}, true, 1, 0.0, true, false, true));
      rows.push_back(torch::cat({out, torch::zeros({1, L - len[b], H})}, 1));
    }
    dirs.push_back(torch::cat(rows, 0));
  }
  const auto ref = torch::stack(dirs);
  EXPECT_LT((mine - ref).abs().max().item<double>(), 1e-6);
  EXPECT_GT(ref.abs().max().item<double>(), 0.1);                             // not a trivially small output
  EXPECT_EQ(mine[1][2].narrow(0, 1, L - 1).abs().max().item<double>(), 0.0);  // padding is zero
  (ref * weight).sum().backward();
  const auto g_ref = takeGrads(in);
  for (std::size_t i = 0; i < g_ref.size(); ++i) {
    EXPECT_GT(g_ref[i].abs().max().item<double>(), 1e-3) << "tensor " << i;
    EXPECT_LT((g_mine[i] - g_ref[i]).abs().max().item<double>(), 1e-5) << "tensor " << i;
  }
  EXPECT_EQ(g_mine[0][0][2].narrow(0, 1, L - 1).abs().max().item<double>(), 0.0);  // no gradient into padding
}

TEST(FusedLstm, OneTokenAndBadInputs) {
  auto x = torch::randn({1, 2, 1, 3});
  const auto one = torch::ones({2}, torch::kLong);
  auto w_ih = torch::randn({1, 8, 3}), w_hh = torch::randn({1, 8, 2}), b = torch::zeros({1, 8});
  // One token from a zero state: h = o * tanh(i * g).
  const auto h = fusedLstm(x, one, w_ih, w_hh, b, b);
  const auto gates = torch::matmul(x[0].squeeze(1), w_ih[0].t());  // [2, 8]
  const auto i = gates.narrow(1, 0, 2).sigmoid(), g = gates.narrow(1, 4, 2).tanh(), o = gates.narrow(1, 6, 2).sigmoid();
  EXPECT_LT((h[0].squeeze(1) - o * torch::tanh(i * g)).abs().max().item<double>(), 1e-6);
  // A row without tokens is all zeros.
  EXPECT_EQ(fusedLstm(x, torch::tensor(std::vector<int64_t>{1, 0}), w_ih, w_hh, b, b)[0][1].abs().max().item<double>(),
            0.0);
  EXPECT_THROW(fusedLstm(x.to(torch::kDouble), one, w_ih, w_hh, b, b), std::invalid_argument);
  EXPECT_THROW(fusedLstm(x, one, torch::randn({1, 8, 4}), w_hh, b, b), std::invalid_argument);
  EXPECT_THROW(fusedLstm(x[0], one, w_ih, w_hh, b, b), std::invalid_argument);
  EXPECT_THROW(fusedLstm(x, torch::full({2}, 2, torch::kLong), w_ih, w_hh, b, b), std::invalid_argument);
  EXPECT_THROW(fusedLstm(x, torch::ones({3}, torch::kLong), w_ih, w_hh, b, b), std::invalid_argument);
}

TEST(FusedLstm, CellEqualsLibTorchCell) {
  torch::manual_seed(5);
  const int64_t B = 3, I = 7, H = 4;
  auto x = torch::randn({B, I}, torch::requires_grad()), h = torch::randn({B, H}, torch::requires_grad()),
       c = torch::randn({B, H}, torch::requires_grad());
  torch::nn::LSTMCell cell(I, H);
  const auto wh = torch::randn({B, H}), wc = torch::randn({B, H});
  auto grads = [&](const torch::Tensor& h1, const torch::Tensor& c1) {
    cell->zero_grad();
    for (auto* t : {&x, &h, &c})
      if (t->grad().defined()) t->grad().zero_();
    ((h1 * wh).sum() + (c1 * wc).sum()).backward();
    std::vector<torch::Tensor> g{x.grad().clone(), h.grad().clone(), c.grad().clone()};
    for (const auto& p : cell->parameters()) g.push_back(p.grad().clone());
    return g;
  };
  const auto [h_ref, c_ref] = cell->forward(x, std::make_tuple(h, c));
  const auto g_ref = grads(h_ref, c_ref);
  const auto [h_mine, c_mine] = fusedLstmCell(x, h, c, cell->weight_ih, cell->weight_hh, cell->bias_ih, cell->bias_hh);
  EXPECT_LT((h_mine - h_ref).abs().max().item<double>(), 1e-6);
  EXPECT_LT((c_mine - c_ref).abs().max().item<double>(), 1e-6);
  const auto g_mine = grads(h_mine, c_mine);
  ASSERT_EQ(g_ref.size(), g_mine.size());
  for (std::size_t i = 0; i < g_ref.size(); ++i) {
    EXPECT_GT(g_ref[i].abs().max().item<double>(), 1e-3) << "tensor " << i;
    EXPECT_LT((g_mine[i] - g_ref[i]).abs().max().item<double>(), 1e-5) << "tensor " << i;
  }
  // Only h' used: c' gets no gradient, and the result still matches.
  cell->zero_grad();
  const auto [h2, c2] = fusedLstmCell(x, h, c, cell->weight_ih, cell->weight_hh, cell->bias_ih, cell->bias_hh);
  EXPECT_NO_THROW(h2.sum().backward());
  EXPECT_THROW(fusedLstmCell(x, h, c.narrow(1, 0, 2), cell->weight_ih, cell->weight_hh, cell->bias_ih, cell->bias_hh),
               std::invalid_argument);
}

// The deferred replay equals fusedLstmCell step by step, with a real recurrence (each step's
// input depends on the previous state, as the view attention's does) and a fixed part of the
// input known ahead, or none: the same states, and the same gradients of the weights, the
// biases, the fixed inputs, the initial state and what made the inputs (1e-5).
TEST(FusedLstm, DeferredCellEqualsFusedCellStepByStep) {
  for (const int64_t F : {int64_t(3), int64_t(0)}) {
    torch::manual_seed(11);
    const int64_t T = 4, B = 3, I = 5, H = 6;
    torch::nn::LSTMCell cell(I + F, H);
    auto mix = torch::randn({H, I}, torch::requires_grad());  // x_t = tanh(h_{t-1} mix) + u_t
    auto u = torch::randn({T, B, I});
    auto fixed = F > 0 ? torch::randn({T, B, F}, torch::requires_grad()) : torch::Tensor();
    auto h0 = torch::randn({B, H}, torch::requires_grad()), c0 = torch::randn({B, H}, torch::requires_grad());
    const auto wh = torch::randn({T, B, H});
    auto run = [&](bool deferred) {
      cell->zero_grad();
      for (auto* t : {&mix, &fixed, &h0, &c0})
        if (t->defined() && t->grad().defined()) t->grad().zero_();
      std::optional<DeferredLstmCell> replay;
      if (deferred) replay.emplace(T, B, fixed, cell->weight_ih, cell->weight_hh, cell->bias_ih, cell->bias_hh);
      torch::Tensor h = h0, c = c0;
      std::vector<torch::Tensor> hs;
      for (int64_t t = 0; t < T; ++t) {
        const auto x = torch::tanh(h.matmul(mix)) + u[t];
        std::tie(h, c) = deferred ? replay->step(x, h, c)
                                  : fusedLstmCell(F > 0 ? torch::cat({x, fixed[t]}, 1) : x, h, c, cell->weight_ih,
                                                  cell->weight_hh, cell->bias_ih, cell->bias_hh);
        hs.push_back(h);
      }
      const auto out = torch::stack(hs);
      ((out * wh).sum() + c.pow(2).sum()).backward();
      std::vector<torch::Tensor> g{out.detach(), mix.grad().clone(), h0.grad().clone(), c0.grad().clone()};
      if (F > 0) g.push_back(fixed.grad().clone());
      for (const auto& p : cell->parameters()) g.push_back(p.grad().clone());
      return g;
    };
    const auto ref = run(false), mine = run(true);
    ASSERT_EQ(ref.size(), mine.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_GT(ref[i].abs().max().item<double>(), 1e-3) << "tensor " << i << ", F " << F;
      EXPECT_LT((mine[i] - ref[i]).abs().max().item<double>(), 1e-5) << "tensor " << i << ", F " << F;
    }
  }
}

TEST(FusedLstm, DeferredCellRejectsBadInputs) {
  const int64_t T = 2, B = 3, I = 4, F = 2, H = 5;
  torch::nn::LSTMCell cell(I + F, H);
  const auto w_ih = cell->weight_ih, w_hh = cell->weight_hh, b_ih = cell->bias_ih, b_hh = cell->bias_hh;
  EXPECT_THROW(DeferredLstmCell(T, B, torch::zeros({T + 1, B, F}), w_ih, w_hh, b_ih, b_hh), std::invalid_argument);
  EXPECT_THROW(DeferredLstmCell(0, B, torch::Tensor(), w_ih, w_hh, b_ih, b_hh), std::invalid_argument);
  EXPECT_THROW(DeferredLstmCell(T, B, torch::zeros({T, B, I + F}), w_ih, w_hh, b_ih, b_hh), std::invalid_argument);
  DeferredLstmCell replay(T, B, torch::zeros({T, B, F}), w_ih, w_hh, b_ih, b_hh);
  const auto h = torch::zeros({B, H});
  EXPECT_THROW(replay.step(torch::zeros({B, I + F}), h, h), std::invalid_argument);  // x has only I columns
  EXPECT_THROW(replay.step(torch::zeros({B, I}), h, h.narrow(1, 0, 2)), std::invalid_argument);
  EXPECT_NO_THROW(replay.step(torch::zeros({B, I}), h, h));
  EXPECT_NO_THROW(replay.step(torch::zeros({B, I}), h, h));
  EXPECT_THROW(replay.step(torch::zeros({B, I}), h, h), std::invalid_argument);  // a third step of two
}
