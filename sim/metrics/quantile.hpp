#pragma once
// The empirical quantile by linear interpolation between order statistics (Hyndman & Fan's type 7,
// the default of R and NumPy): q·(n − 1) is the fractional rank into the sorted sample.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace dctsync::sim::metrics {

/// Returns the q-quantile (0 ≤ q ≤ 1) of `sorted` (ascending); NaN for an empty sample.
inline double SortedQuantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nan("");
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

}  // namespace dctsync::sim::metrics
