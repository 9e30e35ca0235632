// The root finders of the plant's event location (sim/plant/plant_internal.hpp): the cubic Hermite
// interpolant's root and maximum against cubics whose roots are known (the interpolant of a cubic is
// the cubic itself), and the bracket's trial points near its ends.

#include <gtest/gtest.h>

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
  EXPECT_NEAR(h * q.On(h).Root(), 1.3e-3, 1e-15);
}

TEST(CubicHermite, RootAfterADipBelowAZeroStart) {
  // q(0) = 0 and falling (a contact left at its boundary that comes back): the root sought is the
  // one where q rises through zero again, r3 = 0.7·h.
  const double h = 1.0;
  const Cubic q{1.0, 0.0, -0.5, 0.7};
  ASSERT_LT(q.Slope(0.0), 0.0);
  EXPECT_NEAR(q.On(h).Root(), 0.7, 1e-14);
}

TEST(CubicHermite, PeakOfACubicIsWhereItsSlopeVanishes) {
  // q = −(t − 0.2)(t − 0.9)(t + 0.4) on [0, 1]: slope > 0 at 0 and < 0 at 1; the maximum is the root
  // of q' = −(3t² − 1.4t − 0.26) in (0, 1): t = (1.4 + √(1.96 + 3.12)) / 6.
  const Cubic q{-1.0, 0.2, 0.9, -0.4};
  ASSERT_GT(q.Slope(0.0), 0.0);
  ASSERT_LT(q.Slope(1.0), 0.0);
  EXPECT_NEAR(q.On(1.0).Peak(), (1.4 + std::sqrt(5.08)) / 6.0, 1e-14);
  // The same on a 3 ms interval (the scaling by h).
  const double h = 3e-3;
  const Cubic s{-1.0 / (h * h * h), 0.2 * h, 0.9 * h, -0.4 * h};
  EXPECT_NEAR(s.On(h).Peak(), (1.4 + std::sqrt(5.08)) / 6.0, 1e-13);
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

}  // namespace
}  // namespace dctsync::sim::plant::internal
