// Stabilizing (K, K_i) regions: the boundary against a Routh–Hurwitz closed form, every
// boundary piece confirmed by the closed-loop poles on it and just either side of it, and every
// stability change found by scanning the poles lying on a boundary piece.

#include "design/stability_region.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "design/root_locus.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"
#include "dct_like_plant.hpp"

namespace dctsync::design {
namespace {

// Largest closed-loop pole radius of the discrete PID loop at (K, K_i, K_d) on `path`.
double MaxPoleRadius(const DiscreteTransferFunction& path, double K, double Ki, double Kd) {
  double r = 0.0;
  for (const auto& p : ClosedLoopPoles(Series(DiscretePid({K, Ki, Kd}, path.sample_time_s), path)))
    r = std::max(r, std::abs(p));
  return r;
}

// Largest real part of the closed-loop poles of the continuous (delay-free) PID loop.
double MaxRealPart(const TransferFunction& plant, double K, double Ki, double Kd) {
  double r = -INFINITY;
  for (const auto& p : ClosedLoopPoles(Series(ContinuousPid({K, Ki, Kd}), plant))) r = std::max(r, p.real());
  return r;
}

// PI on 1/(s + 1): s² + (1 + K)s + K·K_i is Hurwitz for every K > 0, K_i > 0, so the stabilizing
// K interval along K_i has no upper end (written null in design.json, as k_max is).
TEST(StabilityRegion, UnboundedKIntervalEndsAtInfinity) {
  const TransferFunction plant{{1.0}, {1.0, 1.0}, 0.0};
  const StabilityRegion r = ComputeStabilityRegion(plant, {1.0, 0.5, 0.0});
  ASSERT_EQ(r.K_intervals.size(), 1u);
  EXPECT_TRUE(std::isinf(r.K_intervals.front().second));
  EXPECT_EQ(LargestStableGain(Series(ContinuousPid({1.0, 0.5, 0.0}), plant)).status, GainLimitStatus::kUnlimited);
}

// PI on 1/(s + 1)³: s⁴ + 3s³ + 3s² + (1 + K)s + K·K_i. Routh: K < 8 and (8 − K)(1 + K) > 9K·K_i;
// at K_i = 0.1, K² − 6.1K − 8 < 0, K < (6.1 + √69.21)/2 = 7.20965... The interval ends there even
// when the loop's own K (0.05) puts the traced window far below it.
TEST(StabilityRegion, KIntervalBeyondTheWindowEndsAtTheRouthLimit) {
  const TransferFunction plant{{1.0}, {1.0, 3.0, 3.0, 1.0}, 0.0};
  const StabilityRegion r = ComputeStabilityRegion(plant, {0.05, 0.1, 0.0});
  ASSERT_FALSE(r.K_intervals.empty());
  EXPECT_NEAR(r.K_intervals.back().second, (6.1 + std::sqrt(6.1 * 6.1 + 32.0)) / 2.0, 1e-6);
}

// PI on 1/(s + 1)²: s³ + 2s² + (1 + K)s + K·K_i. Routh: stable iff K·K_i > 0 and
// 2(1 + K) > K·K_i, so the complex-root boundary is K_i = 2(1 + K)/K (ω² = 1 + K) and K_i = 0
// the real-root one; the margin copies of the first are K_i = 2(1 + γK)/(γK), γ = 10^{GM/20}.
TEST(StabilityRegion, PiOnDoubleLagMatchesRouthHurwitz) {
  const TransferFunction plant{{1.0}, {1.0, 2.0, 1.0}, 0.0};
  const StabilityRegion r = ComputeStabilityRegion(plant, {1.0, 1.0, 0.0});
  bool complex_seen = false, real_seen = false;
  for (const auto& piece : r.boundary) {
    for (std::size_t i = 0; i < piece.K.size(); ++i) {
      const double K = piece.K[i], Ki = piece.Ki_per_s[i];
      if (piece.kind == "complex_root") { EXPECT_NEAR(Ki, 2 * (1 + K) / K, 1e-9 * Ki) << "K = " << K; }
      if (piece.kind == "real_root_s_0") { EXPECT_EQ(Ki, 0.0); }
    }
    complex_seen |= piece.kind == "complex_root";
    real_seen |= piece.kind == "real_root_s_0";
  }
  EXPECT_TRUE(complex_seen && real_seen);
  EXPECT_TRUE(r.loop_inside);  // K_i = 1 < 2·2/1
  // Along K_i = 1 the loop is stable for every K > 0 (2(1 + K) > K): one interval from 0.
  ASSERT_EQ(r.K_intervals.size(), 1u);
  EXPECT_EQ(r.K_intervals[0].first, 0.0);
  const double gamma = std::pow(10.0, 6.0 / 20.0);
  for (const auto& piece : r.margin_boundary) {
    if (piece.kind != "gain_margin") continue;
    for (std::size_t i = 0; i < piece.K.size(); ++i) {
      const double gK = gamma * piece.K[i];
      EXPECT_NEAR(piece.Ki_per_s[i], 2 * (1 + gK) / gK, 1e-9 * piece.Ki_per_s[i]);
    }
  }
}

// Checks each boundary piece of a discrete region: a pole on the unit circle at every vertex,
// and at the middle of every segment all poles inside on one side and one outside on the other.
void ExpectDiscreteBoundaryConfirmedByPoles(const DiscreteTransferFunction& path, const StabilityRegion& r) {
  ASSERT_FALSE(r.boundary.empty());
  const double sK = r.K_range->second, sKi = std::max(*r.Ki_max_per_s, 1e-9);
  for (const auto& piece : r.boundary) {
    for (std::size_t i = 0; i < piece.K.size(); ++i) {
      // K_i = 0 is the PD loop (z = 1 cancels there); K_i < 0 lies outside the plane studied.
      if (piece.kind == "real_root_z_1" || piece.Ki_per_s[i] < 0.0) continue;
      double nearest = INFINITY;
      for (const auto& p : ClosedLoopPoles(Series(DiscretePid({piece.K[i], piece.Ki_per_s[i], r.Kd_s}, path.sample_time_s), path)))
        nearest = std::min(nearest, std::abs(std::abs(p) - 1.0));
      EXPECT_LT(nearest, 1e-6) << piece.kind << " K = " << piece.K[i] << " Ki = " << piece.Ki_per_s[i];
    }
    for (std::size_t i = 1; i < piece.K.size(); ++i) {
      const double mK = 0.5 * (piece.K[i - 1] + piece.K[i]), mKi = 0.5 * (piece.Ki_per_s[i - 1] + piece.Ki_per_s[i]);
      const double dK = (piece.K[i] - piece.K[i - 1]) / sK, dKi = (piece.Ki_per_s[i] - piece.Ki_per_s[i - 1]) / sKi;
      const double len = std::hypot(dK, dKi);
      if (len < 1e-6) continue;
      const double d = 2e-3;  // window units: well beyond the chord's sagitta
      const double aK = mK - d * dKi / len * sK, aKi = mKi + d * dK / len * sKi;
      const double bK = mK + d * dKi / len * sK, bKi = mKi - d * dK / len * sKi;
      if (aKi < 0.0 || bKi < 0.0 || aK <= 0.0 || bK <= 0.0) {
        if (piece.kind == "real_root_z_1") {
          EXPECT_LT(MaxPoleRadius(path, mK, std::max(aKi, bKi), r.Kd_s), 1.0) << mK;
        }
        continue;
      }
      const double a = MaxPoleRadius(path, aK, aKi, r.Kd_s), b = MaxPoleRadius(path, bK, bKi, r.Kd_s);
      EXPECT_TRUE((a < 1.0) != (b < 1.0)) << piece.kind << " at K = " << mK << ", K_i = " << mKi << ": " << a << ", " << b;
    }
  }
}

// Distance, in units of the region's extent, from (K, K_i) to the nearest boundary polyline.
double DistanceToBoundary(const StabilityRegion& r, double K, double Ki) {
  const double sK = r.K_range->second, sKi = std::max(*r.Ki_max_per_s, 1e-9);
  double best = INFINITY;
  for (const auto& piece : r.boundary)
    for (std::size_t i = 1; i < piece.K.size(); ++i) {
      const double ax = piece.K[i - 1] / sK, ay = piece.Ki_per_s[i - 1] / sKi;
      const double bx = piece.K[i] / sK - ax, by = piece.Ki_per_s[i] / sKi - ay;
      const double px = K / sK - ax, py = Ki / sKi - ay;
      const double t = std::clamp((px * bx + py * by) / std::max(bx * bx + by * by, 1e-300), 0.0, 1.0);
      best = std::min(best, std::hypot(px - t * bx, py - t * by));
    }
  return best;
}

// Completeness: along horizontal lines K_i = const, every K where the closed-loop poles leave or
// enter the unit disk (found by a fine scan and bisection, independently of the region code)
// lies on a reported boundary piece.
void ExpectEveryStabilityChangeOnTheBoundary(const DiscreteTransferFunction& path, const StabilityRegion& r) {
  ASSERT_TRUE(r.K_range && r.Ki_max_per_s);
  const double K_top = 1.1 * r.K_range->second;
  auto stable = [&](double K, double Ki) { return MaxPoleRadius(path, K, Ki, r.Kd_s) < 1.0; };
  int changes = 0;
  for (double fraction : {0.05, 0.2, 0.4, 0.6, 0.8, 0.95}) {
    const double Ki = fraction * *r.Ki_max_per_s;
    constexpr int kSamples = 3000;
    double previous_K = 2e-3 * K_top;
    bool previous = stable(previous_K, Ki);
    for (int i = 1; i <= kSamples; ++i) {
      const double K = 2e-3 * K_top + (K_top - 2e-3 * K_top) * i / kSamples;
      const bool now = stable(K, Ki);
      if (now != previous) {
        double lo = previous_K, hi = K;
        for (int b = 0; b < 60; ++b) {
          const double mid = 0.5 * (lo + hi);
          (stable(mid, Ki) == previous ? lo : hi) = mid;
        }
        ++changes;
        EXPECT_LT(DistanceToBoundary(r, lo, Ki), 3e-3) << "stability changes at K = " << lo << ", K_i = " << Ki;
      }
      previous = now;
      previous_K = K;
    }
  }
  EXPECT_GT(changes, 0);
}

TEST(StabilityRegion, DctLikeDiscretePidBoundaryConfirmedByPoles) {
  const double T = 3.125e-3, Kd = 4.81e-3, Ki = 52.0;
  const DiscreteTransferFunction path = Series(Discretize(testing::FifthOrderPlant(), T), PureDelay(1, T));
  const StabilityRegion r = ComputeStabilityRegion(path, {1.1e4, Ki, Kd});
  ExpectDiscreteBoundaryConfirmedByPoles(path, r);
  ExpectEveryStabilityChangeOnTheBoundary(path, r);
  // The stabilizing K along the loop's K_i starts at 0 and ends at k_max of the PID shape.
  const GainLimit g = LargestStableGain(Series(DiscretePid({1.0, Ki, Kd}, T), path));
  ASSERT_TRUE(g.k_max);
  ASSERT_FALSE(r.K_intervals.empty());
  EXPECT_EQ(r.K_intervals[0].first, 0.0);
  EXPECT_NEAR(r.K_intervals[0].second, *g.k_max, 1e-7 * *g.k_max);
  EXPECT_TRUE(r.loop_inside);
  // The margin part lies inside the stabilizing set.
  ASSERT_TRUE(r.margin_K_range);
  EXPECT_LT(r.margin_K_range->second, r.K_range->second);
  EXPECT_LE(*r.margin_Ki_max_per_s, *r.Ki_max_per_s);
}

TEST(StabilityRegion, OpenLoopUnstableAndNonMinimumPhasePlantsConfirmedByPoles) {
  const double T = 0.05;
  // Unstable pole at s = 0.5, right-half-plane zero at s = 4, one sample of control delay.
  const DiscreteTransferFunction unstable =
      Series(Discretize({{-0.25, 1.0}, {1.0, 0.5, -0.5}, 0.0}, T), PureDelay(1, T));
  const StabilityRegion r = ComputeStabilityRegion(unstable, {1.0, 0.005, 0.05});
  ExpectDiscreteBoundaryConfirmedByPoles(unstable, r);
  ExpectEveryStabilityChangeOnTheBoundary(unstable, r);
  EXPECT_TRUE(r.loop_inside);
  // Continuous P control needs 0.5 < K < 2 (s² + (0.5 − 0.25K)s + K − 0.5); the region stays near it.
  EXPECT_GT(r.K_range->first, 0.45);
  EXPECT_LT(r.K_range->second, 2.0);
  // Type 2 with a fractional delay (the ZOH adds a zero near z = −1). Continuous Routh of
  // s⁴ + s³ + K·K_d s² + K s + K·K_i with K_d = 2: stable iff K_i < K; the discrete loop at
  // T = 50 ms keeps the loop (0.5, 0.05) inside.
  const DiscreteTransferFunction type2 = Series(Discretize({{1.0}, {1.0, 1.0, 0.0, 0.0}, 0.013}, T), PureDelay(0, T));
  const StabilityRegion r2 = ComputeStabilityRegion(type2, {0.5, 0.05, 2.0});
  EXPECT_TRUE(r2.loop_inside);
  ExpectDiscreteBoundaryConfirmedByPoles(type2, r2);
  ExpectEveryStabilityChangeOnTheBoundary(type2, r2);
}

TEST(StabilityRegion, ContinuousBoundaryConfirmedByPoles) {
  // 2/((s + 1)(s + 2)(s + 3)) with PID at K_d = 0.3: no delay, so poles decide exactly.
  const TransferFunction plant{{2.0}, {1.0, 6.0, 11.0, 6.0}, 0.0};
  const StabilityRegion r = ComputeStabilityRegion(plant, {3.0, 1.0, 0.3});
  ASSERT_FALSE(r.boundary.empty());
  for (const auto& piece : r.boundary) {
    if (piece.kind != "complex_root") continue;
    for (std::size_t i = 0; i < piece.K.size(); ++i)
      EXPECT_NEAR(MaxRealPart(plant, piece.K[i], piece.Ki_per_s[i], 0.3), 0.0, 1e-7 * (1 + piece.K[i]));
    const std::size_t mid = piece.K.size() / 2;
    const double K = piece.K[mid], Ki = piece.Ki_per_s[mid];
    EXPECT_TRUE((MaxRealPart(plant, K, Ki * 0.999, 0.3) < 0) != (MaxRealPart(plant, K, Ki * 1.001, 0.3) < 0));
  }
}

}  // namespace
}  // namespace dctsync::design
