#pragma once
// Stability margins of unity-feedback loops: gain, phase and delay margins, Ms and Mt.

#include <optional>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/frequency_function.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Search settings; the defaults suit loops whose dynamics lie inside NaturalRange().
struct MarginOptions {
  int grid_points = 2000;              ///< log-spaced bracketing points over the range
  double max_phase_step_rad = 0.2;     ///< extra points so the delay phase moves at most this per step
  std::optional<double> low_rad_per_s;   ///< default: NaturalRange().first / 10
  std::optional<double> high_rad_per_s;  ///< default: NaturalRange().second (π/T for discrete)
  bool peaks = true;                     ///< also Ms, Mt and the disk margin (false: crossovers only)
  bool crossover_roots = true;           ///< join the polynomial-root crossovers (false: the grid's only, faster)
  /// Delay points only between grid points where |L| exceeds this at either end (0: everywhere);
  /// a screening that only asks whether |GM| reaches a limit needs no crossover far below it.
  double delay_points_min_gain = 0.0;
};

/// Symmetric disk margin (Seiler, Packard & Gahinet 2020, skew σ = 0): the loop stays stable
/// for every multiplicative perturbation f = (1 + δ/2)/(1 − δ/2) with |δ| < alpha, where
/// alpha = 1/max_ω |S − 1/2| = 1/max_ω |(1 − L)/(2(1 + L))|; meaningful for a stable loop.
struct DiskMargin {
  double alpha = 0.0;
  double frequency_rad_per_s = 0.0;   ///< where |S − 1/2| peaks
  double gain_lower = 1.0;            ///< (1 − α/2)/(1 + α/2), clipped at 0
  std::optional<double> gain_upper;   ///< (1 + α/2)/(1 − α/2); nullopt (unbounded) for α >= 2
  double phase_deg = 0.0;             ///< ±2·atan(α/2)
};

/// Returns the disk margin of a loop from alpha and its frequency (0 alpha: no margin).
DiskMargin DiskMarginFromAlpha(double alpha, double frequency_rad_per_s);

/// One crossing: phase crossover (value = gain margin, absolute) or gain crossover
/// (value = phase margin in degrees).
struct Crossing {
  double frequency_rad_per_s = 0.0;
  double value = 0.0;
};

/// Margins of the loop; the top-level fields are the critical crossing (smallest |GM| in dB,
/// smallest |PM|, smallest delay margin); every crossing found is listed. Missing = nullopt.
struct Margins {
  std::optional<double> gain_margin;                ///< absolute factor
  std::optional<double> gain_margin_dB;
  std::optional<double> phase_crossover_rad_per_s;  ///< where the critical GM is taken
  /// 180° + arg L wrapped to (−180, 180] at the gain crossover with the smallest |value|: for a
  /// stable closed loop |PM| is the smallest phase change that makes it critical — a lag when
  /// PM > 0, a lead when PM < 0 — whether or not the open loop is stable (Nyquist: stability
  /// changes only where the rotated curve passes −1).
  std::optional<double> phase_margin_deg;
  std::optional<double> gain_crossover_rad_per_s;   ///< where the critical PM is taken
  std::optional<double> delay_margin_s;             ///< min over gain crossovers of (PM mod 360°)/ω
  std::optional<double> delay_margin_samples;       ///< discrete loops only
  double ms = 0.0;                                  ///< max |S| over the range
  double ms_frequency_rad_per_s = 0.0;
  double mt = 0.0;                                  ///< max |T| over the range
  double mt_frequency_rad_per_s = 0.0;
  DiskMargin disk;                                  ///< symmetric disk margin (stable loops)
  std::vector<Crossing> phase_crossovers;           ///< all, ascending frequency
  std::vector<Crossing> gain_crossovers;            ///< all, ascending frequency
};

/// Returns the bracketing grid (rad/s) used for a loop: log spacing plus delay-phase refinement.
std::vector<double> MarginGrid(const FrequencyFunction& loop, const MarginOptions& options = {});
/// Returns the bracketing grid for a loop whose natural range is already known (`natural_range`:
/// loop.NaturalRange()); the same points as MarginGrid(loop, options).
std::vector<double> MarginGrid(const FrequencyFunction& loop, std::pair<double, double> natural_range,
                               const MarginOptions& options);

/// A loop sampled on its margin grid: what ComputeMargins brackets the crossovers and the peaks with.
struct MarginGridSamples {
  std::vector<double> frequency_rad_per_s;   ///< MarginGrid(loop, options)
  std::vector<std::complex<double>> value;   ///< L there, delay included
  std::vector<char> gain_above_one;          ///< |L| > 1 there
};
/// Returns the loop sampled on MarginGrid(loop, options), each value as loop(w) computes it.
MarginGridSamples SampleOnMarginGrid(const FrequencyFunction& loop, const MarginOptions& options = {});
/// Returns the same samples for a loop whose natural range is already known (loop.NaturalRange()).
MarginGridSamples SampleOnMarginGrid(const FrequencyFunction& loop, std::pair<double, double> natural_range,
                                     const MarginOptions& options);
/// Computes the margins of the loop from its samples on the margin grid (SampleOnMarginGrid's, or
/// the same values computed another way, e.g. LoopFamily's); every refinement evaluates `loop`.
Margins ComputeMargins(const FrequencyFunction& loop, const MarginGridSamples& samples, const MarginOptions& options);
/// Computes the margins of the loop: crossovers by bracketing on MarginGrid and Brent refinement,
/// joined by the exact roots of |num|² − |den|² (gain) and, without a continuous delay,
/// Im(num·conj den) (phase) on the jω axis / unit circle, so none is missed between grid points.
Margins ComputeMargins(const FrequencyFunction& loop, const MarginOptions& options = {});
/// Computes the margins of a continuous loop (input delay included); throws like ValidateStructure.
Margins ComputeMargins(const TransferFunction& loop, const MarginOptions& options = {});
/// Computes the margins of a discrete loop (delay_samples included); throws like ValidateStructure.
Margins ComputeMargins(const DiscreteTransferFunction& loop, const MarginOptions& options = {});

}  // namespace dctsync::design
