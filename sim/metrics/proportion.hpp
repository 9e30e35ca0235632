#pragma once
// A share of cases with its 95 % Wilson score interval (Wilson 1927), which stays inside [0, 1] and
// keeps its coverage at shares near 0 or 1 and at small counts, where the normal approximation fails.

#include <cmath>

namespace dctsync::sim::metrics {

/// k successes of n cases: the share and its 95 % Wilson interval [lower, upper].
struct Proportion {
  int successes = 0;
  int cases = 0;
  double share = std::nan("");
  double lower = std::nan("");
  double upper = std::nan("");
};

/// Returns k/n with its 95 % Wilson score interval (NaN for n = 0).
inline Proportion WilsonProportion(int k, int n) {
  Proportion p;
  p.successes = k;
  p.cases = n;
  if (n <= 0) return p;
  constexpr double z = 1.959963984540054;  // the 97.5 % normal quantile
  const double nn = n, share = k / nn, z2 = z * z;
  const double centre = (share + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(share * (1.0 - share) / nn + z2 / (4.0 * nn * nn));
  p.share = share;
  p.lower = std::max(0.0, centre - half);
  p.upper = std::min(1.0, centre + half);
  return p;
}

}  // namespace dctsync::sim::metrics
