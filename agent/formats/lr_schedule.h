// The one learning-rate schedule of emnav's optimisers (agent training, view CNN pre-training).
#pragma once

#include <algorithm>
#include <cstdint>

namespace emnav::agent {

// Linear decay from `rate` at step 0 to final_fraction x rate at step `steps`, constant after;
// steps <= 0 gives a constant rate. A function of the step only, so a resumed run follows it.
inline double linearDecay(double rate, double final_fraction, std::int64_t step, std::int64_t steps) {
  if (steps <= 0) return rate;
  const double t = std::min(1.0, double(std::max<std::int64_t>(0, step)) / double(steps));
  return rate * (1.0 - t * (1.0 - final_fraction));
}

}  // namespace emnav::agent
