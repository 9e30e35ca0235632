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

  /// Returns the torque M_a in N m on the input shaft for sync force `force_N` while the slip has
  /// sign `slip_sign` (±1). The sign is the blocking's mode, not the instantaneous slip: the slip
  /// only reaches zero at the located synchronization, so sign(−slip) is constant over a blocking
  /// and the integrator's stages never see the torque flip (which would delay that event).
  double Torque(double force_N, int slip_sign) const {
    return -slip_sign * gain_m_ * (force_N < 0.0 ? -force_N : force_N);
  }
  /// Returns r_m·μ_cone·n_r / sin θ_cone in m (N m of torque per N of axial force).
  double gain_m() const { return gain_m_; }

 private:
  double gain_m_;
};

}  // namespace dctsync::sim::plant
