#pragma once
// Stabilizing (K, K_i) regions of PID loops at a fixed K_d by D-decomposition: the closed-loop
// characteristic function A + K·B + K·K_i·E is affine in (K, K·K_i), so every boundary point
// (a root on the unit circle / imaginary axis) is the solution of a 2×2 linear system.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/pid.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Settings of ComputeStabilityRegion.
struct StabilityRegionOptions {
  int curve_points = 150;             ///< initial samples per boundary curve (refined where it bends), >= 8
  double min_gain_margin_dB = 6.0;    ///< the margin-meeting part: |GM| at least this
  double min_phase_margin_deg = 45.0; ///< and PM at least this
};

/// One polyline of a region boundary in the (K, K_i) plane. kind names the D-decomposition
/// curve: "real_root_z_1" / "real_root_s_0" (K_i = 0), "real_root_z_minus_1", "complex_root",
/// "infinite_root"; for the margin part also "gain_margin" and "phase_margin".
struct RegionPiece {
  std::string kind;
  std::vector<double> K;
  std::vector<double> Ki_per_s;
};

/// The stabilizing set {K > 0, K_i >= 0} at K_d, and its part that meets both margins; traced
/// for K above 1e-3 of its extent (closer to K = 0 the poles cluster at z = 1 / s = 0).
struct StabilityRegion {
  double Kd_s = 0.0;
  std::vector<RegionPiece> boundary;         ///< boundary of the stabilizing set
  std::vector<RegionPiece> margin_boundary;  ///< boundary of the part meeting the margins
  /// Extent of each set (min/max K and max K_i over its boundary); nullopt when empty.
  std::optional<std::pair<double, double>> K_range, margin_K_range;
  std::optional<double> Ki_max_per_s, margin_Ki_max_per_s;
  /// Stabilizing K intervals along K_i = the loop's K_i (only for K_i > 0); the last ends at
  /// infinity when the loop is stable for every larger K.
  std::vector<std::pair<double, double>> K_intervals;
  bool loop_inside = false;         ///< the loop's own (K, K_i) is stabilizing
  bool loop_meets_margins = false;  ///< and meets both margins
};

/// Returns the region of the discrete loop DiscretePid(K, K_i, loop.Kd_s)·path, path being the
/// plant with its delays (control delay included); throws like ValidatePlant / Validate.
StabilityRegion ComputeStabilityRegion(const DiscreteTransferFunction& path, const PidController& loop,
                                       const StabilityRegionOptions& options = {});
/// Returns the region of the continuous loop ContinuousPid(K, K_i, loop.Kd_s)·plant (input delay
/// included); throws like ValidatePlant / Validate and std::invalid_argument for an improper loop.
StabilityRegion ComputeStabilityRegion(const TransferFunction& plant, const PidController& loop,
                                       const StabilityRegionOptions& options = {});
/// The regions of several loops that share one K_d (a PID and its PD), traced once over a window
/// holding all of them and located for each; throws std::invalid_argument if K_d differs.
std::vector<StabilityRegion> ComputeStabilityRegions(const DiscreteTransferFunction& path,
                                                     const std::vector<PidController>& loops,
                                                     const StabilityRegionOptions& options = {});
/// Continuous counterpart of the above.
std::vector<StabilityRegion> ComputeStabilityRegions(const TransferFunction& plant, const std::vector<PidController>& loops,
                                                     const StabilityRegionOptions& options = {});

}  // namespace dctsync::design
