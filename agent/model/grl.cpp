#include "agent/model/grl.h"

namespace emnav::agent {
namespace {

struct GradientReversalFn : torch::autograd::Function<GradientReversalFn> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, double lambda) {
    ctx->saved_data["lambda"] = lambda;
    return x.view_as(x);  // a new node; the values are shared, never copied
  }
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    const double lambda = ctx->saved_data["lambda"].toDouble();
    return {grads[0] * -lambda, torch::Tensor()};
  }
};

}  // namespace

torch::Tensor gradientReversal(const torch::Tensor& x, double lambda) { return GradientReversalFn::apply(x, lambda); }

}  // namespace emnav::agent
