// The element loop of AdamUpdate (agent/train/adam_update.h), in a torch-free translation unit
// compiled with -fno-math-errno: the square root never sees a negative, so errno is moot, and
// without it the loop vectorises (sqrt and division four or eight at a time).
#pragma once

#include <cstdint>

namespace emnav::agent {

// torch::optim::Adam::step() element by element, in its order of operations, on gradients
// scaled by clip_grad_norm_'s coefficient `clip` (1: none; written back to g, as
// clip_grad_norm_ leaves them). `one_b1` and `one_b2`: 1 - beta, rounded from double as torch
// does; `step` = -lr / bias_correction1; `bc2` = sqrt(bias_correction2).
void adamElements(float* p, float* g, float* m, float* v, std::int64_t n, float clip, float beta1, float beta2,
                  float one_b1, float one_b2, float eps, float weight_decay, float bc2, float step);

}  // namespace emnav::agent
