#pragma once
// Gain-limit search and root locus for loops K·L0 (controller zeros fixed, gain K > 0 varied).

#include <complex>
#include <optional>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Outcome of the largest-stable-gain search.
enum class GainLimitStatus {
  kLimited,               ///< stable on (0, k_max), unstable just above
  kUnlimited,             ///< stable for every K > 0 (k_max = nullopt)
  kUnstableForSmallGain,  ///< unstable for small K > 0: k_max is meaningless (nullopt)
};

/// Largest stable gain of the unity-feedback loop K·L0.
struct GainLimit {
  GainLimitStatus status = GainLimitStatus::kUnstableForSmallGain;
  std::optional<double> k_max;
  /// Frequency at which the loop crosses the stability boundary at k_max (0 for a real root
  /// through s = 0 / z = 1; π/T for z = −1); the ultimate frequency for P control.
  std::optional<double> crossing_frequency_rad_per_s;
  std::vector<double> boundary_gains;  ///< every gain where a root is on the boundary, ascending
};

/// Closed-loop poles along a gain grid; poles[i] holds the poles at gains[i] in branch order.
struct RootLocus {
  std::vector<double> gains;
  std::vector<std::vector<std::complex<double>>> poles;
};

/// Settings of ComputeRootLocus.
struct RootLocusOptions {
  double min_gain = 0.0;      ///< 0: 1e-3 of the reference gain (k_max if finite, else 1)
  double max_gain = 0.0;      ///< 0: 10× the reference gain
  int initial_points = 60;    ///< log-spaced starting grid
  int max_points = 1500;      ///< refinement stops here
  double max_pole_step = 0.03;  ///< max pole movement between grid gains, relative to the pole scale
};

/// Finds k_max of the discrete loop K·L0 exactly: unit-circle crossings are the unit-circle
/// roots of the self-reciprocal polynomial D(z)·z^n N(1/z) − z^n D(1/z)·N(z) (plus z = ±1) with
/// real K = −D/N > 0; each interval between boundary gains is checked at its midpoint.
GainLimit LargestStableGain(const DiscreteTransferFunction& loop_shape);
/// Finds k_max of the continuous loop K·L0 (any input delay): boundary gains are 1/|L0(jω)| at
/// the phase crossovers (bracketed and Brent-refined) plus the real-root crossing at s = 0;
/// each interval is checked with the exact Nyquist/argument-principle test.
GainLimit LargestStableGain(const TransferFunction& loop_shape);
/// Returns the root locus of the discrete loop K·L0 on an adaptive gain grid (refined where
/// poles move fast; k_max included exactly); throws like ValidateStructure.
RootLocus ComputeRootLocus(const DiscreteTransferFunction& loop_shape, const RootLocusOptions& options = {});
/// Returns the root locus of a continuous loop without delay; throws std::invalid_argument if
/// input_delay_s > 0 (infinitely many poles).
RootLocus ComputeRootLocus(const TransferFunction& loop_shape, const RootLocusOptions& options = {});

}  // namespace dctsync::design
