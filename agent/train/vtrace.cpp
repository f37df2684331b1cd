#include "agent/train/vtrace.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace emnav::agent {

VTraceTargets vtrace(const std::vector<float>& rewards, const std::vector<float>& values,
                     const std::vector<float>& log_rhos, float bootstrap, float gamma, float rho_bar, float c_bar) {
  const std::size_t T = rewards.size();
  if (values.size() != T || log_rhos.size() != T)
    throw Error("vtrace", "rewards, values and log_rhos differ in length (" + std::to_string(T) + ", " +
                              std::to_string(values.size()) + ", " + std::to_string(log_rhos.size()) + ")");
  if (!(rho_bar > 0) || !(c_bar > 0)) throw Error("vtrace", "rho_bar and c_bar must be positive");
  VTraceTargets out;
  out.vs.resize(T), out.pg_advantages.resize(T), out.rhos.resize(T);
  // Backwards: acc = v_{s+1} - V(x_{s+1}), 0 past the end (v_T = V(x_T) = bootstrap).
  double acc = 0;
  for (std::size_t k = T; k-- > 0;) {
    const double ratio = std::exp(double(log_rhos[k]));
    const double rho = std::min<double>(rho_bar, ratio), c = std::min<double>(c_bar, ratio);
    const double next_value = k + 1 < T ? values[k + 1] : bootstrap;
    const double delta = rho * (rewards[k] + gamma * next_value - values[k]);
    acc = delta + gamma * c * acc;
    out.vs[k] = float(values[k] + acc);
    out.rhos[k] = float(rho);
  }
  for (std::size_t k = 0; k < T; ++k) {
    const double next_vs = k + 1 < T ? out.vs[k + 1] : bootstrap;
    out.pg_advantages[k] = float(out.rhos[k] * (rewards[k] + gamma * next_vs - values[k]));
  }
  return out;
}

}  // namespace emnav::agent
