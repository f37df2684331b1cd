// batchedMatmul equals torch::bmm, in values and in both operands' gradients, on the layouts
// the attentions pass: contiguous, transposed views of either operand, views across the batch
// (a transpose of the leading dimensions), single rows and columns, a batch broadcast with
// stride 0, and a layout it must copy; bad shapes and types are errors.
#include "agent/model/batched_matmul.h"

#include <gtest/gtest.h>

#include <functional>

using namespace emnav::agent;

namespace {

// Makes fresh leaves, applies `view` to each, and compares product and gradients with bmm.
void expectEqualsBmm(const torch::Tensor& a0, const torch::Tensor& b0,
                     const std::function<torch::Tensor(const torch::Tensor&)>& view_a,
                     const std::function<torch::Tensor(const torch::Tensor&)>& view_b, const std::string& what) {
  auto run = [&](bool mine) {
    auto a = a0.clone().requires_grad_(true), b = b0.clone().requires_grad_(true);
    const auto va = view_a(a), vb = view_b(b);
    const auto out = mine ? batchedMatmul(va, vb) : torch::bmm(va, vb);
    const auto w = torch::arange(out.numel(), torch::kFloat).view(out.sizes()).sin();
    (out * w).sum().backward();
    return std::vector<torch::Tensor>{out.detach(), a.grad(), b.grad()};
  };
  const auto ref = run(false), mine = run(true);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ASSERT_EQ(ref[i].sizes(), mine[i].sizes()) << what << ", tensor " << i;
    EXPECT_GT(ref[i].abs().max().item<double>(), 1e-3) << what << ", tensor " << i;
    EXPECT_LT((ref[i] - mine[i]).abs().max().item<double>(), 1e-5) << what << ", tensor " << i;
  }
}

const auto same = [](const torch::Tensor& x) { return x; };

}  // namespace

TEST(BatchedMatmul, EqualsBmmOnEveryLayoutTheAttentionsUse) {
  torch::manual_seed(3);
  const int64_t N = 5, r = 3, k = 7, c = 4;
  expectEqualsBmm(torch::randn({N, r, k}), torch::randn({N, k, c}), same, same, "contiguous");
  auto t12 = [](const torch::Tensor& x) { return x.transpose(1, 2); };
  expectEqualsBmm(torch::randn({N, k, r}), torch::randn({N, c, k}), t12, t12, "both transposed");
  expectEqualsBmm(torch::randn({N, r, k}), torch::randn({N, c, k}), same, t12, "keys transposed");
  // [T, B, ...] read as [B, T, ...]: the text attention's queries over time.
  auto t01 = [](const torch::Tensor& x) { return x.transpose(0, 1); };
  expectEqualsBmm(torch::randn({r, N, k}), torch::randn({N, k, c}), t01, same, "batch across rows");
  expectEqualsBmm(torch::randn({N, 1, k}), torch::randn({N, k, c}), same, same, "one query row");
  expectEqualsBmm(torch::randn({N, r, k}), torch::randn({N, k, 1}), same, same, "one column");
  expectEqualsBmm(torch::randn({N, 1, k}), torch::randn({N, c, k}), same, t12, "one row, keys transposed");
  // The same right operand for every batch entry (stride 0), and a strided slice it must copy.
  expectEqualsBmm(
      torch::randn({N, r, k}), torch::randn({1, k, c}), same,
      [&](const torch::Tensor& x) {
        return x.expand({N, k, c});
      },
      "broadcast batch");
  expectEqualsBmm(
      torch::randn({N, r, 2 * k}), torch::randn({N, k, c}),
      [&](const torch::Tensor& x) { return x.slice(2, 0, 2 * k, 2); }, same, "every other column (copied)");
}

TEST(BatchedMatmul, RejectsBadInputsAndHandlesEmptyOnes) {
  EXPECT_THROW(batchedMatmul(torch::zeros({2, 3, 4}), torch::zeros({2, 5, 6})), std::invalid_argument);
  EXPECT_THROW(batchedMatmul(torch::zeros({2, 3, 4}), torch::zeros({3, 4, 6})), std::invalid_argument);
  EXPECT_THROW(batchedMatmul(torch::zeros({3, 4}), torch::zeros({4, 6})), std::invalid_argument);
  EXPECT_THROW(batchedMatmul(torch::zeros({2, 3, 4}, torch::kDouble), torch::zeros({2, 4, 6}, torch::kDouble)),
               std::invalid_argument);
  EXPECT_EQ(batchedMatmul(torch::zeros({0, 3, 4}), torch::zeros({0, 4, 6})).sizes(), (std::vector<int64_t>{0, 3, 6}));
  EXPECT_TRUE(torch::equal(batchedMatmul(torch::ones({2, 3, 0}), torch::ones({2, 0, 5})), torch::zeros({2, 3, 5})));
}
