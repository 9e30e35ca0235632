#pragma once
// What the parts of the plant (plant.cpp: assembly and signals; plant_integrator.cpp: steps, event
// location and Advance; plant_events.cpp: guards and the handling of each located event) share.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/plant/plant.hpp"

namespace dctsync::sim::plant {

namespace internal {

constexpr double kInactive = -1.0;         // guard value of a guard that cannot fire in this mode
constexpr double kLocateTolerance_s = 2e-13;
constexpr std::size_t kPendingReserve = 64;
constexpr std::uint64_t kStallSteps = 20000;  // steps beyond the regular ones before an Advance is stalled
// A step with the sleeve held (Plant::Held, Plant::Anchored) or free in closed form (Plant::ExactFree)
// may be this many times max_step_s: fork and sleeve are at rest or in closed form, and only ω_i is
// integrated, whose rate varies with the drag law alone (relative change < 1e-3 over 3.2 ms at the
// default step); the accuracy gate (tests/sim/closed_loop/accuracy_gate_test.cpp) checks the result.
constexpr double kHeldStepFactor = 32.0;
// Bisections locating the sync-force maximum inside a long blocked step (to dt·2⁻²⁴ ≈ 0.2 ns).
constexpr int kPeakBisections = 24;
// The search for a guard's maximum inside a step (a double crossing): at most this many evaluations,
// ending once the bracket is below dt·2⁻²⁰ (3 ns at 3.2 ms; a maximum within ½|g''|·(3 ns)² of zero,
// < 1e-14 m for the positions, may pass unseen).
constexpr int kHiddenIterations = 24;
constexpr double kHiddenResolution = 0x1.0p-20;

// A guard fires when it reaches zero from below, or leaves zero upwards (a contact that was
// released exactly at its boundary and is pushed back into it).
inline bool Fires(double g_start, double g_end) { return (g_start < 0.0 && g_end >= 0.0) || (g_start == 0.0 && g_end > 0.0); }

// True when a guard that has fired with value g ≥ 0 and slope d crossed zero less than the location
// tolerance ago (its linear extrapolation back; the curvature's share is of order (g/d)², negligible).
inline bool WithinToleranceOfRoot(double g, double d) { return d > 0.0 && g <= d * kLocateTolerance_s; }

inline int SideOf(double position_m) { return position_m >= 0.0 ? 1 : -1; }
inline std::size_t Index(int side) { return side > 0 ? 0 : 1; }
inline Gear GearOf(int side) { return side > 0 ? Gear::kPositive : Gear::kNegative; }
inline int SideOf(Gear gear) { return gear == Gear::kPositive ? 1 : gear == Gear::kNegative ? -1 : 0; }
// The sleeve rests: blocked, on the tooth tips, held on a flank or at an end stop.
inline bool SleeveHeld(const PlantModes& m) {
  return m.sleeve == SleeveMode::kBlocked || m.sleeve == SleeveMode::kAtEndStop || m.sleeve == SleeveMode::kOnTip ||
         (m.sleeve == SleeveMode::kOnFlank && m.slide == 0);
}
// The input shaft turns with the gear: locked to it, or held by a tooth contact's friction.
inline bool ShaftHeld(const PlantModes& m) {
  return m.locked_gear != Gear::kNeutral ||
         ((m.sleeve == SleeveMode::kOnFlank || m.sleeve == SleeveMode::kOnTip) && m.slide == 0);
}

// splitmix64: a small, fast generator whose whole state is one integer in PlantState.
inline double NextUniform(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// An Illinois regula-falsi bracket [lo, hi] of a root of f, f(lo) on the one side and f(hi) on the other.
struct IllinoisBracket {
  double lo, hi, f_lo, f_hi;
  int last = 0;
  static constexpr double kNoGuess = -1.0;  // a guess never inside a bracket of step lengths
  // The latest trial and how far the latest two trials moved (for the safeguard on guesses).
  double previous = kNoGuess;
  double last_move = std::numeric_limits<double>::infinity();
  double move_before = std::numeric_limits<double>::infinity();
  // Returns the next trial point: `guess` (an interpolation's root) when it lies in the bracket and
  // moves less than half as far from the latest trial as the trial before last moved (Brent's
  // safeguard: a guess creeping along a flat function gives way to the midpoint), else the secant's
  // root (no guess), else the midpoint; a point closer than `min_step` to an end (or on it) is tried
  // at that distance instead, so that once the estimates have converged one trial closes the bracket
  // to 2·min_step.
  double Next(double min_step, double guess) const {
    double t = guess;
    if (t >= lo && t <= hi && previous != kNoGuess && std::abs(t - previous) > 0.5 * move_before) t = 0.5 * (lo + hi);
    if (!(t >= lo && t <= hi)) t = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    if (!(t >= lo && t <= hi) || hi - lo <= 2.0 * min_step) return 0.5 * (lo + hi);
    return std::clamp(t, lo + min_step, hi - min_step);
  }
  // Moves the end on `t`'s side (`beyond`: the side of hi), halving the other end's value when the same end moves twice.
  void Update(double t, double f, bool beyond) {
    move_before = last_move;
    last_move = previous != kNoGuess ? std::abs(t - previous) : std::numeric_limits<double>::infinity();
    previous = t;
    if (beyond) {
      hi = t;
      f_hi = f;
      if (last == 1) f_lo *= 0.5;
      last = 1;
    } else {
      lo = t;
      f_lo = f;
      if (last == -1) f_hi *= 0.5;
      last = -1;
    }
  }
};

// The cubic Hermite interpolant on [0, h] of the values f0, f1 and slopes s0, s1 at the ends, in u = t/h.
class CubicHermite {
 public:
  CubicHermite(double h, double f0, double s0, double f1, double s1)
      : a_(f0), b_(h * s0), c_(3.0 * (f1 - f0) - h * (2.0 * s0 + s1)), d_(2.0 * (f0 - f1) + h * (s0 + s1)) {}
  // Returns u of a root in [0, 1] where the cubic rises through zero (for f0 ≤ 0 < f1), to `tolerance` in u.
  double Root(double tolerance) const {
    return Crossing([this](double u) { return Value(u); }, [this](double u) { return Slope(u); },
                    [this](double u) { return Curvature(u); }, a_, Value(1.0), tolerance);
  }
  // True when the cubic curves downwards on all of [0, 1].
  bool Concave() const { return Curvature(0.0) < 0.0 && Curvature(1.0) < 0.0; }
  // Returns u of the maximum in [0, 1] (for s0 > 0 > s1), to `tolerance` in u.
  double Peak(double tolerance) const {
    return Crossing([this](double u) { return -Slope(u); }, [this](double u) { return -Curvature(u); },
                    [this](double) { return -6.0 * d_; }, -b_, -Slope(1.0), tolerance);
  }

 private:
  double Value(double u) const { return a_ + u * (b_ + u * (c_ + u * d_)); }
  double Slope(double u) const { return b_ + u * (2.0 * c_ + 3.0 * u * d_); }
  double Curvature(double u) const { return 2.0 * c_ + 6.0 * u * d_; }
  // Safeguarded Halley iteration on f (f(0) = f_0 ≤ 0 < f(1) = f_1, first and second derivatives df,
  // d2f) from the chord's root, to a step or bracket below `tolerance` (the caller's location
  // tolerance in u: a guess for the next trial needs no more). Cubic convergence: about half of
  // Newton's iterations from the chord, each bound by the latency of its division.
  template <class F, class DF, class D2F>
  static double Crossing(F f, DF df, D2F d2f, double f_0, double f_1, double tolerance) {
    // (From a zero start, f_0 = 0, the chord's root is the start itself, not the root sought: the midpoint.)
    double lo = 0.0, hi = 1.0, u = f_0 < 0.0 ? f_0 / (f_0 - f_1) : 0.5;
    for (int iteration = 0; iteration < 40; ++iteration) {
      const double value = f(u), slope = df(u);
      if (value == 0.0) return u;
      (value > 0.0 ? hi : lo) = u;
      const double denominator = slope * slope - 0.5 * value * d2f(u);
      double next = u - value * slope / denominator;
      // Converged: the step is below the tolerance and stays in the bracket (ends included: a root
      // within rounding of an end lands on it).
      if (std::abs(next - u) <= tolerance && next >= lo && next <= hi) return next;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (hi - lo <= tolerance) return next;
      u = next;
    }
    return u;
  }
  double a_, b_, c_, d_;  // p(u) = a + b·u + c·u² + d·u³
};

// A guard's value and slope at both ends of a bracket, and the cubic Hermite through them.
struct GuardEnds {
  double value_lo, slope_lo, value_hi, slope_hi;
  // Sets the end on the side of hi (`hi`) or of lo to `value` and `slope`.
  void Set(bool hi, double value, double slope) {
    (hi ? value_hi : value_lo) = value;
    (hi ? slope_hi : slope_lo) = slope;
  }
  CubicHermite Cubic(double width) const { return CubicHermite(width, value_lo, slope_lo, value_hi, slope_hi); }
  // True when a guard rising at lo (slope_lo > 0) and falling at hi (slope_hi ≤ 0), a bracket `width`
  // apart, stays below zero between them as a concave function must: its tangents at both ends meet
  // below zero, and the cubic through the ends is concave too (the curvature the ends imply).
  bool StaysBelowZero(double width) const {
    const double meet = (value_hi - value_lo - slope_hi * width) / (slope_lo - slope_hi);
    return value_lo + slope_lo * meet < 0.0 && Cubic(width).Concave();
  }
};

}  // namespace internal

struct Plant::Located {
  double dt = 0.0;       // the step length (the full step's when the guard fires only at its end)
  bool inside = false;   // dt is shorter than the full step, and x, e, g hold the state there
  Kinematics x;
  Evaluation e;
  GuardValues g{};
};

enum Plant::Guard : int {
  kForkStop,
  kForkBreakaway,
  kSyncPositive,
  kSyncNegative,
  kSynchronized,
  kBlockRelease,
  kToothPlane,      // the free sleeve reaches the tooth tips' plane q_tip
  kFlankPositive,   // the free sleeve tooth in the gap funnel meets the flank at y > 0
  kFlankNegative,   // ... or the one at y < 0
  kToothRetreat,    // the sleeve withdraws behind the tooth tips
  kContactRelease,  // a tooth contact's normal force would pull
  kContactSlide,    // a sliding tooth contact stops (or a held one breaks away)
  kLandEdge,        // on the tip land the sleeve tooth reaches a chamfer's upper edge: it drops into the gap
  kRidge,           // on the tip land it reaches a ridge: a tip-over into the next gap
  kGearLock,        // the sleeve tooth enters the gap at l_dogg,end: the teeth mesh
  kGearUnlock,
  kEndStop,
  kEndStopRelease,
  kDetentBreakpoint,  // the free sleeve leaves the detent segment its closed form holds for
};

}  // namespace dctsync::sim::plant
