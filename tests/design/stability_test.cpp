#include "design/stability.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Stability, DiscreteUsesPolesWithDelayFolded) {
  // K/(z − 0.5)·z^{-1}: z² − 0.5z + K, stable iff K < 1.
  EXPECT_TRUE(IsClosedLoopStable(DiscreteTransferFunction{{0.99}, {1.0, -0.5}, 0.1, 1}));
  EXPECT_FALSE(IsClosedLoopStable(DiscreteTransferFunction{{1.01}, {1.0, -0.5}, 0.1, 1}));
  EXPECT_EQ(ClosedLoopPoles(DiscreteTransferFunction{{0.99}, {1.0, -0.5}, 0.1, 1}).size(), 2u);
}

TEST(Stability, ContinuousWithoutDelayIsHurwitz) {
  // 1/(s + 1)³ with gain K: stable iff K < 8.
  const Polynomial den{1.0, 3.0, 3.0, 1.0};
  EXPECT_TRUE(IsClosedLoopStable(TransferFunction{{7.9}, den, 0.0}));
  EXPECT_FALSE(IsClosedLoopStable(TransferFunction{{8.1}, den, 0.0}));
  EXPECT_THROW(ClosedLoopPoles(TransferFunction{{1.0}, den, 0.1}), std::invalid_argument);
}

TEST(Stability, ArgumentPrincipleCountsMatchKnownRoots) {
  // Without delay the count must equal the number of Hurwitz violations.
  EXPECT_EQ(CountClosedLoopRhpRoots({{0.5}, {1.0, -1.0}, 0.0}).roots, 1);   // s − 0.5
  EXPECT_EQ(CountClosedLoopRhpRoots({{2.0}, {1.0, -1.0}, 0.0}).roots, 0);   // s + 1 (open loop unstable)
  EXPECT_EQ(CountClosedLoopRhpRoots({{9.0}, {1.0, 3.0, 3.0, 1.0}, 0.0}).roots, 2);  // pair beyond K = 8
  EXPECT_EQ(CountClosedLoopRhpRoots({{1.0}, {1.0, -3.0, 2.0}, 0.0}).roots, 2);  // s² − 3s + 3
  EXPECT_TRUE(CountClosedLoopRhpRoots({{1.0}, {1.0, 0.0, 0.0}, 0.0}).root_on_imaginary_axis);  // s² + 1
}

TEST(Stability, DelayedIntegratorLimitIsExact) {
  // K·b/s·e^{−sL} is stable iff K < π/(2bL); above it one complex pair has crossed.
  const double b = 3.0, L = 0.01, k = kPi / (2 * b * L);
  EXPECT_TRUE(IsClosedLoopStable(TransferFunction{{0.999 * k * b}, {1.0, 0.0}, L}));
  const auto above = CountClosedLoopRhpRoots({{1.001 * k * b}, {1.0, 0.0}, L});
  EXPECT_EQ(above.roots, 2);
  EXPECT_FALSE(IsClosedLoopStable(TransferFunction{{1.001 * k * b}, {1.0, 0.0}, L}));
  // Second pair crosses at K = 5π/(2bL).
  EXPECT_EQ(CountClosedLoopRhpRoots({{5.01 * k * b}, {1.0, 0.0}, L}).roots, 4);
}

TEST(Stability, DelayedLagUltimateGainFromLiterature) {
  // e^{−s}/(s + 1): ultimate gain ≈ 2.262 (ω + atan ω = π, ω ≈ 2.029).
  EXPECT_TRUE(IsClosedLoopStable(TransferFunction{{2.25}, {1.0, 1.0}, 1.0}));
  EXPECT_FALSE(IsClosedLoopStable(TransferFunction{{2.28}, {1.0, 1.0}, 1.0}));
  // Open-loop unstable with delay: e^{−0.5s}·K/(s − 1) is stable for 1 < K < ~1.5 (not for K = 0.9).
  EXPECT_FALSE(IsClosedLoopStable(TransferFunction{{0.9}, {1.0, -1.0}, 0.5}));
  EXPECT_TRUE(IsClosedLoopStable(TransferFunction{{1.2}, {1.0, -1.0}, 0.5}));
  EXPECT_FALSE(IsClosedLoopStable(TransferFunction{{3.0}, {1.0, -1.0}, 0.5}));
}

TEST(Stability, NeutralDelayedLoopWithUnitHighFrequencyGainIsUnstable) {
  EXPECT_TRUE(CountClosedLoopRhpRoots({{1.0, 0.0}, {1.0, 1.0}, 0.1}).neutral_unstable);
  EXPECT_TRUE(IsClosedLoopStable(TransferFunction{{0.5, 0.0}, {1.0, 1.0}, 0.1}));
  EXPECT_THROW(CountClosedLoopRhpRoots({{1.0, 0.0, 0.0}, {1.0, 1.0}, 0.1}), std::invalid_argument);
}

// a·s/(s + 1)·e^{−0.1s} has |L(jω)| = aω/√(1 + ω²) < 1 for every ω when a < 1, so the small-gain
// theorem makes it stable. At a = 0.99 the sweep confirms it; at a = 1 − 1e-9 the root chain sits
// within rounding of the axis and the sweep would need ~1e9 frequencies: undetermined, and not
// certified stable.
TEST(Stability, NeutralLoopWithinRoundingOfUnitGainIsUndeterminedNotStable) {
  const RightHalfPlaneCount clear = CountClosedLoopRhpRoots({{0.99, 0.0}, {1.0, 1.0}, 0.1});
  EXPECT_FALSE(clear.undetermined);
  EXPECT_EQ(clear.roots, 0);
  EXPECT_TRUE(IsClosedLoopStable(TransferFunction{{0.99, 0.0}, {1.0, 1.0}, 0.1}));
  EXPECT_TRUE(CountClosedLoopRhpRoots({{1.0 - 1e-9, 0.0}, {1.0, 1.0}, 0.1}).undetermined);
  EXPECT_FALSE(IsClosedLoopStable(TransferFunction{{1.0 - 1e-9, 0.0}, {1.0, 1.0}, 0.1}));
}

}  // namespace
}  // namespace dctsync::design
