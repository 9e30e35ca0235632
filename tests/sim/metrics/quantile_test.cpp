// The type-7 quantile against hand-computed values (NumPy's default gives the same: e.g.
// numpy.quantile([1, 2, 3, 4], 0.95) = 3.85) and the Wilson interval against Wilson's closed form.

#include "sim/metrics/quantile.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/metrics/proportion.hpp"

namespace dctsync::sim::metrics {
namespace {

TEST(SortedQuantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> four = {1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(SortedQuantile(four, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(SortedQuantile(four, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(SortedQuantile(four, 0.5), 2.5);   // rank 1.5
  EXPECT_DOUBLE_EQ(SortedQuantile(four, 0.95), 3.85);  // rank 2.85
  EXPECT_DOUBLE_EQ(SortedQuantile({7.0}, 0.3), 7.0);
  EXPECT_TRUE(std::isnan(SortedQuantile({}, 0.5)));
}

// Wilson (1927): (p + z²/2n ± z·√(p(1−p)/n + z²/4n²)) / (1 + z²/n), z = 1.959964; for 0 of 64 the
// upper end is z²/(n + z²) = 3.8415/67.8415 = 0.056624.
TEST(WilsonProportion, MatchesTheClosedForm) {
  const Proportion none = WilsonProportion(0, 64);
  EXPECT_DOUBLE_EQ(none.share, 0.0);
  EXPECT_NEAR(none.lower, 0.0, 1e-15);
  EXPECT_NEAR(none.upper, 0.056624, 1e-6);
  const Proportion four = WilsonProportion(4, 64);
  EXPECT_NEAR(four.share, 0.0625, 1e-15);
  EXPECT_NEAR(four.lower, 0.024571, 1e-6);
  EXPECT_NEAR(four.upper, 0.149975, 1e-6);
}

}  // namespace
}  // namespace dctsync::sim::metrics
