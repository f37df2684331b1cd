#include "agent/experiment/student_t.h"

#include "assets/core/check.h"

#include <cmath>

namespace emnav::agent {

namespace {

// The continued fraction of the incomplete beta function (modified Lentz's method).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = std::abs(d) < kTiny ? kTiny : d;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + num * d, c = 1 + num / c;
    d = std::abs(d) < kTiny ? kTiny : d, c = std::abs(c) < kTiny ? kTiny : c;
    d = 1 / d, h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + num * d, c = 1 + num / c;
    d = std::abs(d) < kTiny ? kTiny : d, c = std::abs(c) < kTiny ? kTiny : c;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1) < kEps) break;
  }
  return h;
}

// The regularised incomplete beta function I_x(a, b).
double incompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * betaContinuedFraction(a, b, x) / a;
  return 1 - front * betaContinuedFraction(b, a, 1 - x) / b;
}

}  // namespace

double studentTCdf(double t, double df) {
  EMNAV_CHECK(df > 0, "studentTCdf: degrees of freedom must be positive");
  const double tail = 0.5 * incompleteBeta(df / 2, 0.5, df / (df + t * t));  // P(T > |t|)
  return t >= 0 ? 1 - tail : tail;
}

double studentTQuantile(double p, double df) {
  EMNAV_CHECK(p > 0 && p < 1, "studentTQuantile: p must be in (0, 1)");
  double lo = -1, hi = 1;
  while (studentTCdf(lo, df) > p) lo *= 2;
  while (studentTCdf(hi, df) < p) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace emnav::agent
