// Symmetric disk margins against closed forms and a brute-force peak of |S − 1/2|.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "design/loop_analysis.hpp"
#include "design/margins.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// L = k/(s(s + 1)): with u = ω², |S − T|² = ((u + k)² + u)/((k − u)² + u), stationary at u = k
// where it equals 4k + 1 (the derivative N'D − ND' = (4k + 1)k − (4k² + k) vanishes), so
// α = 2/√(4k + 1) at ω = √k. For k = 2: α = 2/3, gains [0.5, 2], phase ±2·atan(1/3) = ±36.87°.
TEST(DiskMargin, SecondOrderIntegratingLoopClosedForm) {
  const double k = 2.0;
  const Margins m = ComputeMargins(TransferFunction{{k}, {1.0, 1.0, 0.0}, 0.0});
  EXPECT_NEAR(m.disk.alpha, 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.disk.frequency_rad_per_s, std::sqrt(k), 1e-4);
  EXPECT_NEAR(m.disk.gain_lower, 0.5, 1e-9);
  ASSERT_TRUE(m.disk.gain_upper);
  EXPECT_NEAR(*m.disk.gain_upper, 2.0, 1e-8);
  EXPECT_NEAR(m.disk.phase_deg, 2 * std::atan(1.0 / 3.0) * kDegPerRad, 1e-7);
  // The classic margins of this loop are a phase margin only: the disk is the stricter measure.
  EXPECT_FALSE(m.gain_margin);
}

// L = 3(s + 2)/(s + 1): |S − T|² = ((1 − 2k)² + ω²(1 − k)²)/((1 + 2k)² + ω²(1 + k)²) is monotone in
// ω² (a Möbius map), so its peak is at ω = 0: 5/7, α = 14/5 > 2 (a half-plane of gains).
TEST(DiskMargin, BiproperLoopPeakAtZeroFrequency) {
  const Margins m = ComputeMargins(TransferFunction{{3.0, 6.0}, {1.0, 1.0}, 0.0});
  EXPECT_NEAR(m.disk.alpha, 2.8, 1e-6);
  EXPECT_EQ(m.disk.gain_lower, 0.0);
  EXPECT_FALSE(m.disk.gain_upper);
  EXPECT_NEAR(m.disk.phase_deg, 2 * std::atan(1.4) * kDegPerRad, 1e-5);
}

// A discrete delayed loop: α equals 1/max|S − 1/2| found by a dense search on the unit circle,
// and the disk gain interval lies inside the classic gain margin.
TEST(DiskMargin, DiscreteDelayedLoopMatchesDenseSearch) {
  const DiscreteTransferFunction l = Series(Discretize({{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.05}, 0.1),
                                            DiscreteTransferFunction{{0.5}, {1.0}, 0.1, 1});
  ASSERT_TRUE(IsClosedLoopStable(l));
  const Margins m = ComputeMargins(l);
  double peak = 0.0;
  for (int i = 1; i < 400000; ++i) {
    const double w = std::numbers::pi / 0.1 * i / 400000.0;
    const auto v = EvaluateAtFrequency(l, w);
    peak = std::max(peak, std::abs((1.0 - v) / (2.0 * (1.0 + v))));
  }
  EXPECT_NEAR(m.disk.alpha, 1.0 / peak, 1e-6 / peak);
  ASSERT_TRUE(m.gain_margin && m.disk.gain_upper);
  EXPECT_LT(*m.disk.gain_upper, *m.gain_margin);
}

// L = k/(s + 1), k > 0: (1 − L)/(1 + L) = (jω + 1 − k)/(jω + 1 + k), whose magnitude rises
// monotonically from |1 − k|/(1 + k) to 1 as ω → ∞: the supremum of |S − 1/2| is the limit 1/2
// at infinity, α = 2 exactly, never more (the finite grid alone stops short of it).
TEST(DiskMargin, StrictlyProperLoopTakesTheLimitAtInfinity) {
  for (double k : {0.1, 1.0, 3.0, 50.0}) {
    const Margins m = ComputeMargins(TransferFunction{{k}, {1.0, 1.0}, 0.0});
    EXPECT_DOUBLE_EQ(m.disk.alpha, 2.0) << "k = " << k;
    EXPECT_FALSE(m.disk.gain_upper) << "k = " << k;  // α = 2: every gain above 1 is tolerated
  }
  // With an input delay L(j∞) is still 0: α <= 2.
  const Margins delayed = ComputeMargins(TransferFunction{{0.5}, {1.0, 1.0}, 0.2});
  EXPECT_LE(delayed.disk.alpha, 2.0);
}

// L = ℓ·e^{−sτ}, 0 < ℓ < 1: |S − 1/2| = |1 − ℓe^{−jωτ}|/(2|1 + ℓe^{−jωτ}|) peaks where the phase
// is π, at (1 + ℓ)/(2(1 − ℓ)): α = 2(1 − ℓ)/(1 + ℓ), 2/3 for ℓ = 1/2, attained at ω = π/τ and at
// every odd multiple, up to infinity.
TEST(DiskMargin, BiproperDelayedLoopClosedForm) {
  const Margins m = ComputeMargins(TransferFunction{{0.5}, {1.0}, 1.0});
  EXPECT_NEAR(m.disk.alpha, 2.0 / 3.0, 1e-9);
}

TEST(DiskMargin, UnstableLoopHasNone) {
  // 24/((s+1)(s+2)(s+3)) at gain 4 is beyond its gain margin 2.5.
  const LoopAnalysis a = AnalyzeLoop(TransferFunction{{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.0}, PidController{4.0, 0.0, 0.0});
  ASSERT_FALSE(a.closed_loop_stable);
  EXPECT_EQ(a.margins.disk.alpha, 0.0);
  EXPECT_EQ(a.margins.disk.phase_deg, 0.0);
}

}  // namespace
}  // namespace dctsync::design
