#include "design/root_locus.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "design/stability.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

constexpr double kPi = std::numbers::pi;

double MaxPoleRadius(const DiscreteTransferFunction& shape, double k) {
  double r = 0.0;
  for (auto p : ClosedLoopPoles(DiscreteTransferFunction{k * shape.num, shape.den, shape.sample_time_s, shape.delay_samples}))
    r = std::max(r, std::abs(p));
  return r;
}

// K/(z − a)·z^{-1}: z² − a z + K = 0. Jury: stable iff K < 1 and |a| < 1 + K, so for
// 0 < a < 1 k_max = 1, where the poles are e^{±jθ} with 2cos θ = a.
TEST(RootLocus, DiscreteLagWithOneSampleDelayClosedForm) {
  const double a = 0.5, T = 0.01;
  const GainLimit g = LargestStableGain(DiscreteTransferFunction{{1.0}, {1.0, -a}, T, 1});
  ASSERT_EQ(g.status, GainLimitStatus::kLimited);
  EXPECT_NEAR(*g.k_max, 1.0, 1e-12);
  EXPECT_NEAR(*g.crossing_frequency_rad_per_s, std::acos(a / 2) / T, 1e-7);
}

// Without delay: z − a + K = 0 leaves through z = −1 at K = 1 + a.
TEST(RootLocus, DiscreteLagWithoutDelayLeavesThroughMinusOne) {
  const GainLimit g = LargestStableGain(DiscreteTransferFunction{{1.0}, {1.0, -0.3}, 0.1, 0});
  ASSERT_TRUE(g.k_max);
  EXPECT_NEAR(*g.k_max, 1.3, 1e-12);
  EXPECT_NEAR(*g.crossing_frequency_rad_per_s, kPi / 0.1, 1e-9);
}

TEST(RootLocus, KmaxOfPidLoopBracketedByPoleRadius) {
  // Delayed 5th-order-like plant, ZOH with fractional delay, PID shape, one-sample control delay.
  const TransferFunction plant{{0.25, 300.0, 1e5}, Polynomial{1e-3, 1.0} * Polynomial{1.0, 0.0} *
                                                       Polynomial{0.0875, 87.5, 1.2e5, 3e7}, 6.5e-3};
  const double T = 3.125e-3, Ki = 52.0, Kd = 4.81e-3;
  const DiscreteTransferFunction pid{{T + Ki * T * T + Kd, -(T + 2 * Kd), Kd}, {T, -T, 0.0}, T, 0};
  const DiscreteTransferFunction shape = Series(Series(pid, Discretize(plant, T)), PureDelay(1, T));
  const GainLimit g = LargestStableGain(shape);
  ASSERT_EQ(g.status, GainLimitStatus::kLimited);
  EXPECT_LT(MaxPoleRadius(shape, *g.k_max * (1 - 1e-6)), 1.0);
  EXPECT_GT(MaxPoleRadius(shape, *g.k_max * (1 + 1e-6)), 1.0);
}

TEST(RootLocus, DelayedIntegratorAnalyticLimit) {
  // P control of b/s·e^{−sL}: k_max = π/(2bL), ultimate frequency π/(2L).
  const double b = 3.3e-3, L = 9.62e-3;
  const GainLimit g = LargestStableGain(TransferFunction{{b}, {1.0, 0.0}, L});
  ASSERT_EQ(g.status, GainLimitStatus::kLimited);
  EXPECT_NEAR(*g.k_max, kPi / (2 * b * L), 1e-9 * *g.k_max);
  EXPECT_NEAR(*g.crossing_frequency_rad_per_s, kPi / (2 * L), 1e-8);
}

TEST(RootLocus, ContinuousStatuses) {
  // 1/(s + 1)³: k_max = 8 at ω = √3.
  const GainLimit cubic = LargestStableGain(TransferFunction{{1.0}, {1.0, 3.0, 3.0, 1.0}, 0.0});
  ASSERT_TRUE(cubic.k_max);
  EXPECT_NEAR(*cubic.k_max, 8.0, 1e-10);
  EXPECT_NEAR(*cubic.crossing_frequency_rad_per_s, std::sqrt(3.0), 1e-10);
  // 1/(s + 1): stable for all K > 0.
  const GainLimit lag = LargestStableGain(TransferFunction{{1.0}, {1.0, 1.0}, 0.0});
  EXPECT_EQ(lag.status, GainLimitStatus::kUnlimited);
  EXPECT_FALSE(lag.k_max);
  // 1/((s − 1)(s + 2)): s² + s − 2 + K needs K > 2: unstable for small gains.
  const GainLimit unstable = LargestStableGain(TransferFunction{{1.0}, {1.0, 1.0, -2.0}, 0.0});
  EXPECT_EQ(unstable.status, GainLimitStatus::kUnstableForSmallGain);
  EXPECT_FALSE(unstable.k_max);
  EXPECT_NEAR(unstable.boundary_gains.front(), 2.0, 1e-12);
}

TEST(RootLocus, BranchesAreContinuousAndIncludeKmax) {
  const DiscreteTransferFunction shape{{1.0, 0.5}, {1.0, -1.6, 0.64}, 0.01, 2};
  const GainLimit g = LargestStableGain(shape);
  const RootLocus r = ComputeRootLocus(shape);
  ASSERT_TRUE(g.k_max);
  EXPECT_NE(std::find(r.gains.begin(), r.gains.end(), *g.k_max), r.gains.end());
  EXPECT_TRUE(std::is_sorted(r.gains.begin(), r.gains.end()));
  double worst = 0.0;
  for (std::size_t i = 1; i < r.gains.size(); ++i)
    for (std::size_t b = 0; b < r.poles[i].size(); ++b) worst = std::max(worst, std::abs(r.poles[i][b] - r.poles[i - 1][b]));
  EXPECT_LT(worst, 0.031);
  // At k_max the largest pole is on the unit circle.
  const auto at = std::find(r.gains.begin(), r.gains.end(), *g.k_max) - r.gains.begin();
  double radius = 0.0;
  for (auto p : r.poles[static_cast<std::size_t>(at)]) radius = std::max(radius, std::abs(p));
  EXPECT_NEAR(radius, 1.0, 1e-9);
  EXPECT_THROW(ComputeRootLocus(TransferFunction{{1.0}, {1.0, 1.0}, 0.1}), std::invalid_argument);
}

TEST(RootLocus, ContinuousLocusCrossesTheAxisAtKmax) {
  // 1/(s + 1)³: at K = 8 the pair sits at ±j√3; the third pole at −3.
  const RootLocus r = ComputeRootLocus(TransferFunction{{1.0}, {1.0, 3.0, 3.0, 1.0}, 0.0});
  const auto at = std::find(r.gains.begin(), r.gains.end(), 8.0);
  ASSERT_NE(at, r.gains.end());
  double max_real = -1e9;
  for (auto p : r.poles[static_cast<std::size_t>(at - r.gains.begin())]) max_real = std::max(max_real, p.real());
  EXPECT_NEAR(max_real, 0.0, 1e-9);
  EXPECT_NEAR(r.gains.front(), 8e-3, 1e-12);  // default range starts 1e-3·k_max
  EXPECT_NEAR(r.gains.back(), 80.0, 1e-9);
}

}  // namespace
}  // namespace dctsync::design
