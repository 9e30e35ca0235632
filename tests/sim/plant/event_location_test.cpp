// The root finders of the plant's event location (sim/plant/plant_internal.hpp): the cubic Hermite
// interpolant's root and maximum against cubics whose roots are known (the interpolant of a cubic is
// the cubic itself), the bracket's trial points near its ends, the bound that ends a double-crossing
// search and the test that ends a location.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/plant/plant_internal.hpp"

namespace dctsync::sim::plant::internal {
namespace {

// The cubic q(t) = k·(t − r1)(t − r2)(t − r3) and its derivative.
struct Cubic {
  double k, r1, r2, r3;
  double Value(double t) const { return k * (t - r1) * (t - r2) * (t - r3); }
  double Slope(double t) const {
    return k * ((t - r2) * (t - r3) + (t - r1) * (t - r3) + (t - r1) * (t - r2));
  }
  CubicHermite On(double h) const { return {h, Value(0.0), Slope(0.0), Value(h), Slope(h)}; }
};

TEST(CubicHermite, RootOfACubicIsItsRootInTheInterval) {
  // Rising through r2 = 1.3e-3 s inside [0, 2e-3] s (q < 0 at 0, > 0 at h), the other roots outside.
  const double h = 2e-3;
  const Cubic q{-1e9, -1e-3, 1.3e-3, 4e-3};
  ASSERT_LT(q.Value(0.0), 0.0);
  ASSERT_GT(q.Value(h), 0.0);
  EXPECT_NEAR(h * q.On(h).Root(1e-13), 1.3e-3, 1e-15);
}

TEST(CubicHermite, RootAfterADipBelowAZeroStart) {
  // q(0) = 0 and falling (a contact left at its boundary that comes back): the root sought is the
  // one where q rises through zero again, r3 = 0.7·h.
  const double h = 1.0;
  const Cubic q{1.0, 0.0, -0.5, 0.7};
  ASSERT_LT(q.Slope(0.0), 0.0);
  EXPECT_NEAR(q.On(h).Root(1e-14), 0.7, 1e-14);
}

TEST(CubicHermite, RootNextToTheEndAndToACoarseTolerance) {
  // A root 2.5e-9 before the end of the interval (a guard that fired just at the step's end): found
  // to the tolerance asked, however close to the end.
  const Cubic q{-1.0, -1.0, 1.0 - 2.5e-9, 3.0};
  ASSERT_LT(q.Value(0.0), 0.0);
  ASSERT_GT(q.Value(1.0), 0.0);
  EXPECT_NEAR(q.On(1.0).Root(1e-15), 1.0 - 2.5e-9, 1e-15);
  // A coarse tolerance gives a coarse answer, within it.
  const Cubic r{-1e9, -1e-3, 1.3e-3, 4e-3};
  EXPECT_NEAR(r.On(2e-3).Root(1e-3), 0.65, 1e-3);
}

TEST(CubicHermite, PeakOfACubicIsWhereItsSlopeVanishes) {
  // q = −(t − 0.2)(t − 0.9)(t + 0.4) on [0, 1]: slope > 0 at 0 and < 0 at 1; the maximum is the root
  // of q' = −(3t² − 1.4t − 0.26) in (0, 1): t = (1.4 + √(1.96 + 3.12)) / 6.
  const Cubic q{-1.0, 0.2, 0.9, -0.4};
  ASSERT_GT(q.Slope(0.0), 0.0);
  ASSERT_LT(q.Slope(1.0), 0.0);
  EXPECT_NEAR(q.On(1.0).Peak(1e-14), (1.4 + std::sqrt(5.08)) / 6.0, 1e-14);
  // The same on a 3 ms interval (the scaling by h).
  const double h = 3e-3;
  const Cubic s{-1.0 / (h * h * h), 0.2 * h, 0.9 * h, -0.4 * h};
  EXPECT_NEAR(s.On(h).Peak(1e-14), (1.4 + std::sqrt(5.08)) / 6.0, 1e-13);
}

TEST(IllinoisBracket, TrialsKeepTheirDistanceFromTheEnds) {
  IllinoisBracket b{0.0, 1.0, -1.0, 1.0};
  EXPECT_DOUBLE_EQ(b.Next(1e-3, 0.25), 0.25);                          // a guess inside is tried
  EXPECT_DOUBLE_EQ(b.Next(1e-3, 1e-5), 1e-3);                          // too near the lower end
  EXPECT_DOUBLE_EQ(b.Next(1e-3, 1.0), 1.0 - 1e-3);                     // on the upper end
  EXPECT_DOUBLE_EQ(b.Next(1e-3, IllinoisBracket::kNoGuess), 0.5);      // no guess: the secant's root
  EXPECT_DOUBLE_EQ(b.Next(0.6, 0.25), 0.5);                            // narrower than 2·min_step: the midpoint
  // Once the secant has converged next to an end, one trial closes the bracket to 2·min_step.
  IllinoisBracket c{0.0, 1.0, -1e-12, 1.0};
  const double t = c.Next(1e-3, IllinoisBracket::kNoGuess);
  EXPECT_DOUBLE_EQ(t, 1e-3);
  c.Update(t, 1e-3, true);
  EXPECT_LE(c.hi - c.lo, 2e-3);
}

TEST(IllinoisBracket, AGuessCreepingAlongAFlatFunctionGivesWayToTheMidpoint) {
  // A guard flat just below zero at the start (a fork resting within roundings): an interpolation
  // keeps predicting its root a little beyond the latest trial.
  IllinoisBracket b{0.0, 1.0, -1e-15, 1.0};
  double guess = 1e-9;
  b.Update(b.Next(1e-13, guess), -1e-15, false);
  for (int i = 0; i < 2; ++i) {
    guess += 4e-11;
    ASSERT_DOUBLE_EQ(b.Next(1e-13, guess), guess);  // no move before last to compare with yet
    b.Update(guess, -1e-15, false);
  }
  guess += 3.9e-11;  // moves more than half as far as the trial before last: the midpoint instead
  EXPECT_DOUBLE_EQ(b.Next(1e-13, guess), 0.5 * (b.lo + b.hi));
  // Moves that shrink as fast as a converging interpolation's are tried as given.
  IllinoisBracket c{0.0, 1.0, -1.0, 1.0};
  c.Update(c.Next(1e-13, 0.3), -0.1, false);
  c.Update(c.Next(1e-13, 0.4), -0.001, false);
  c.Update(c.Next(1e-13, 0.401), -1e-6, false);
  EXPECT_DOUBLE_EQ(c.Next(1e-13, 0.401001), 0.401001);
}

TEST(GuardEnds, AConcaveGuardIsBoundBelowZeroByItsTangents) {
  // The parabola g(t) = m − c·(t − t*)² on [0, h] peaks at m: its tangents at both ends meet above m,
  // at m + c·(t* − 0)(h − t*) (for these numbers), so the bound holds exactly when that is below zero.
  const double h = 3e-3, peak_at = 1.2e-3, c = 4e3;
  auto ends = [&](double m) {
    auto g = [&](double t) { return m - c * (t - peak_at) * (t - peak_at); };
    auto d = [&](double t) { return -2.0 * c * (t - peak_at); };
    return GuardEnds{g(0.0), d(0.0), g(h), d(h)};
  };
  const double tangent_excess = c * peak_at * (h - peak_at);  // 8.64e-3
  EXPECT_TRUE(ends(-1e-4 - tangent_excess).StaysBelowZero(h));
  EXPECT_FALSE(ends(1e-4 - tangent_excess).StaysBelowZero(h));  // peak below zero, but the bound cannot tell
  EXPECT_FALSE(ends(1e-4).StaysBelowZero(h));                   // the guard crosses zero twice
}

TEST(GuardEnds, AGuardWithAConvexStretchIsNotBound) {
  // g(t) = −1 + 3·t·e^(−2t) − 0.2·t on [0, 3] (a transient, then a slow decline that flattens): rises
  // at 0 and falls at 3; its cubic through the ends curves upwards at 3, so no tangent bound is claimed.
  auto g = [](double t) { return -1.0 + 3.0 * t * std::exp(-2.0 * t) - 0.2 * t; };
  auto d = [](double t) { return 3.0 * std::exp(-2.0 * t) * (1.0 - 2.0 * t) - 0.2; };
  const GuardEnds ends{g(0.0), d(0.0), g(3.0), d(3.0)};
  ASSERT_GT(d(0.0), 0.0);
  ASSERT_LT(d(3.0), 0.0);
  // Its tangents meet below its maximum (≈ −0.540 near t = 0.45), so they alone would bound it wrongly.
  const double meet = (g(3.0) - g(0.0) - d(3.0) * 3.0) / (d(0.0) - d(3.0));
  double maximum = g(0.0);
  for (int i = 1; i <= 3000; ++i) maximum = std::max(maximum, g(i * 1e-3));
  ASSERT_LT(g(0.0) + d(0.0) * meet, maximum);
  EXPECT_FALSE(ends.Cubic(3.0).Concave());
  EXPECT_FALSE(ends.StaysBelowZero(3.0));
}

TEST(EventLocation, AFiredGuardIsWithinToleranceWhenItsLinearExtrapolationSaysSo) {
  // Slope 2 (per s): fired by 2·kLocateTolerance_s·0.9 is within, by 2·kLocateTolerance_s·1.1 not.
  EXPECT_TRUE(WithinToleranceOfRoot(2.0 * kLocateTolerance_s * 0.9, 2.0));
  EXPECT_FALSE(WithinToleranceOfRoot(2.0 * kLocateTolerance_s * 1.1, 2.0));
  EXPECT_FALSE(WithinToleranceOfRoot(0.0, -1.0));  // falling: the crossing was not from below
}

}  // namespace
}  // namespace dctsync::sim::plant::internal
