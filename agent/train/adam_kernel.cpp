#include "agent/train/adam_kernel.h"

#include <cmath>

namespace emnav::agent {

void adamElements(float* __restrict p, float* __restrict g, float* __restrict m, float* __restrict v, std::int64_t n,
                  float clip, float beta1, float beta2, float one_b1, float one_b2, float eps, float weight_decay,
                  float bc2, float step) {
  for (std::int64_t i = 0; i < n; ++i) {
    const float gc = g[i] * clip;  // exact when clip is 1
    g[i] = gc;
    const float gi = gc + weight_decay * p[i];  // exact when weight_decay is 0
    const float mi = m[i] * beta1 + one_b1 * gi;
    const float vi = v[i] * beta2 + one_b2 * gi * gi;
    m[i] = mi, v[i] = vi;
    p[i] += step * (mi / (std::sqrt(vi) / bc2 + eps));
  }
}

}  // namespace emnav::agent
