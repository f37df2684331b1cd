#include "agent/model/candidate_arrangement.h"

#include <cmath>

namespace emnav::agent {

torch::Tensor candidateArrangement(const torch::Tensor& orientation, const torch::Tensor& mask) {
  torch::NoGradGuard no_grad;  // a function of the inputs only
  const auto K = orientation.size(1);
  auto phi = torch::atan2(orientation.select(2, 0), orientation.select(2, 1));  // [B, K]
  // delta[b, d, o] = heading of o relative to d, wrapped to [-pi, pi): negative = o is left of d.
  auto delta = torch::remainder(phi.unsqueeze(1) - phi.unsqueeze(2) + M_PI, 2 * M_PI) - M_PI;
  auto real = mask.clone();
  real.select(1, 0).fill_(false);  // the stop action is not a direction
  auto others = real.unsqueeze(1) & real.unsqueeze(2) &
                torch::eye(K, mask.options().dtype(torch::kBool)).logical_not().unsqueeze(0);
  auto count = [&](double lo, double hi) {
    auto in = others & (delta >= lo) & (delta <= hi) & (delta != 0);
    return in.sum(2).clamp_max(2).to(torch::kFloat) / 2;
  };
  const double a45 = M_PI / 4, a90 = M_PI / 2;
  auto out = torch::stack({count(-a45, 0), count(0, a45), count(-a90, 0), count(0, a90)}, 2);
  return out * real.unsqueeze(2).to(torch::kFloat);
}

}  // namespace emnav::agent
