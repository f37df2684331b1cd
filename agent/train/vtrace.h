// V-trace off-policy targets (Espeholt et al., "IMPALA", ICML 2018, section 4.1) for one
// trajectory of an actor whose policy mu lags the learner's pi. Plain floats, no torch: the
// learner (and later the distributed actor-learner of issue #20) calls it per episode.
//   rho_t = min(rho_bar, pi/mu), c_t = min(c_bar, pi/mu),
//   delta_t = rho_t (r_t + gamma V(x_{t+1}) - V(x_t)),
//   v_s - V(x_s) = delta_s + gamma c_s (v_{s+1} - V(x_{s+1})),  v_T = V(x_T) = bootstrap,
//   policy-gradient advantage_s = rho_s (r_s + gamma v_{s+1} - V(x_s)).
// With pi = mu (log_rhos all 0) and rho_bar, c_bar >= 1, v_s is the n-step return
// sum_t gamma^(t-s) r_t + gamma^(T-s) bootstrap, and the advantage is that return minus V(x_s).
#pragma once

#include <vector>

namespace emnav::agent {

struct VTraceTargets {
  std::vector<float> vs;             // value targets v_s
  std::vector<float> pg_advantages;  // rho_s (r_s + gamma v_{s+1} - V(x_s))
  std::vector<float> rhos;           // the clipped importance weights rho_s
};

// rewards, values (V(x_s) under the learner) and log_rhos (log pi(a_s) - log mu(a_s)) are one
// entry per step; bootstrap is V(x_T) after the last step (0 when the episode ended).
// Throws emnav::Error when the lengths differ or rho_bar / c_bar are not positive.
VTraceTargets vtrace(const std::vector<float>& rewards, const std::vector<float>& values,
                     const std::vector<float>& log_rhos, float bootstrap, float gamma, float rho_bar = 1.0f,
                     float c_bar = 1.0f);

}  // namespace emnav::agent
