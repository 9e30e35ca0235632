#pragma once
// Loops that differ only in a numerator factor, L = n·F, e.g. a PID's gains over its fixed poles on
// one plant: the fixed part F (the plant and its delay over the controller's fixed denominator) is
// sampled once on the margin grid, so a member's grid values cost one evaluation of n per point.

#include <complex>
#include <utility>
#include <vector>

#include "design/frequency_function.hpp"
#include "design/margins.hpp"
#include "design/polynomial.hpp"

namespace dctsync::design {

/// The loops n·F for any numerator n over one fixed part F (num: F's numerator, den: everything
/// below the line, delay and sample time: the loop's). Thread-safe to share once built.
class LoopFamily {
 public:
  /// Samples F on the margin grid of its poles' and delay's natural range (`options` as for ComputeMargins).
  explicit LoopFamily(FrequencyFunction fixed, MarginOptions options = {});
  /// Returns the member loop {n·F.num, F.den}, the polynomials as a series connection multiplies them.
  FrequencyFunction Member(const Polynomial& numerator) const;
  /// Returns ComputeMargins(Member(numerator), options): on the same grid, every crossover refined
  /// on the member loop itself; only the grid values are formed as n·F, which can differ from the
  /// direct route in their rounding (and so in crossovers that exist only by rounding, where |L|
  /// has no significant digit). A member whose zeros widen the grid's range, or a gated grid
  /// (delay_points_min_gain > 0), takes the direct route.
  Margins ComputeMargins(const Polynomial& numerator) const;
  /// Returns true when the member's margin grid is the family's (ComputeMargins forms its grid
  /// values as n·F; otherwise it takes the direct route).
  bool SharesGrid(const Polynomial& numerator) const;
  /// Returns the fixed part F.
  const FrequencyFunction& fixed() const { return fixed_; }

 private:
  FrequencyFunction fixed_;
  MarginOptions options_;
  std::vector<std::complex<double>> poles_;  // DynamicsRoots(F.den): every member's poles
  std::pair<double, double> range_;          // natural range of the poles and the delay alone
  std::vector<double> grid_;                 // MarginGrid over range_
  std::vector<std::complex<double>> point_;  // z = e^{jωT} or s = jω at each grid point
  std::vector<std::complex<double>> fixed_value_;  // F there, delay included
  std::vector<double> fixed_norm_;                 // |F|² there
};

}  // namespace dctsync::design
