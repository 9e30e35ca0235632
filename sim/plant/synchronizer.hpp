#pragma once
// Synchronizer friction rings (thesis 2.2.2): the cone torque of eq. 2.15,
// M_a = r_m·μ_cone·n_r / sin θ_cone · |F_s,s| · sign(−slip).

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The cone clutch between the blocker ring and the gear.
class Synchronizer {
 public:
  /// Builds the cone from validated parameters.
  explicit Synchronizer(const SynchronizerParams& params);

  /// Returns the torque M_a in N m on the input shaft for sync force `force_N` and `slip_rad_per_s`.
  double Torque(double force_N, double slip_rad_per_s) const {
    const double magnitude = gain_m_ * (force_N < 0.0 ? -force_N : force_N);
    return slip_rad_per_s > 0.0 ? -magnitude : slip_rad_per_s < 0.0 ? magnitude : 0.0;
  }
  /// Returns r_m·μ_cone·n_r / sin θ_cone in m (N m of torque per N of axial force).
  double gain_m() const { return gain_m_; }

 private:
  double gain_m_;
};

}  // namespace dctsync::sim::plant
