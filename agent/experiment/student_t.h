// Student's t distribution: its CDF through the regularised incomplete beta function, and its
// quantiles by bisection on the CDF (the intervals of contrast.h need t quantiles at the
// fractional degrees of freedom Satterthwaite's approximation gives). Plain code.
#pragma once

namespace emnav::agent {

// P(T <= t) for T ~ Student t with `df` > 0 degrees of freedom (df may be fractional).
double studentTCdf(double t, double df);
// The t with P(T <= t) = p, for 0 < p < 1; within 1e-10.
double studentTQuantile(double p, double df);

}  // namespace emnav::agent
