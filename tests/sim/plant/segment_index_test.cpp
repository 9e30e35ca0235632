// The detent segment lookup (sim/plant/segment_index.hpp) against std::upper_bound, its definition:
// at and next to every breakpoint, beyond both ends, and on tables with very uneven gaps.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sim/params/plant_params.hpp"
#include "sim/plant/segment_index.hpp"

namespace dctsync::sim::plant {
namespace {

std::size_t UpperBound(const std::vector<double>& p, double x) {
  return static_cast<std::size_t>(std::upper_bound(p.begin(), p.end(), x) - p.begin());
}

void ExpectSameAsUpperBound(const std::vector<double>& p) {
  const SegmentIndex index(p);
  std::vector<double> probes = {-1.0, 1.0, p.front() - 1e-3, p.back() + 1e-3};
  for (const double b : p)
    for (const double x : {b, std::nextafter(b, -1.0), std::nextafter(b, 1.0), b - 1e-9, b + 1e-9}) probes.push_back(x);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(p.front() - 0.1 * (p.back() - p.front()),
                                                 p.back() + 0.1 * (p.back() - p.front()));
  for (int i = 0; i < 20000; ++i) probes.push_back(uniform(rng));
  for (const double x : probes) ASSERT_EQ(index(x), UpperBound(p, x)) << "at " << x;
}

TEST(SegmentIndex, TheDefaultDetentTableMatchesUpperBound) { ExpectSameAsUpperBound(DetentTable{}.positions_m); }

TEST(SegmentIndex, UnevenGapsMatchUpperBound) {
  // Gaps from 1e-12 m to 10 mm: the grid is capped, and the scan covers the crowded breakpoints.
  ExpectSameAsUpperBound({-1e-2, -1e-12, 0.0, 1e-12, 3e-12, 1e-6, 1e-2});
}

TEST(SegmentIndex, TwoPointsAndOnePoint) {
  ExpectSameAsUpperBound({-8e-3, 8e-3});
  ExpectSameAsUpperBound({0.0});
}

}  // namespace
}  // namespace dctsync::sim::plant
