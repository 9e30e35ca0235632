#pragma once
// Actuator piston and fork as one mass (thesis 2.1.2, eqs. 2.3, 2.4, 2.6) with an exact
// stick/slip mode: while stuck the fork does not move at all (no creep), while sliding the
// Coulomb force has the sign of the sliding direction; the switching instants are located by
// the integrator (velocity zero, |F_a,r| = f_static).
//
// The breakaway force is max(f_static, f_coulomb). Validated parameters have f_coulomb ≤ f_static,
// but the truth factors of table 5.1 can invert them (simulation one: 1.4·5 N > 0.87·8 N). A fork
// at rest under f_static < |F_a,r| ≤ f_coulomb cannot slide (Coulomb friction alone stops it at
// once), so it stays stuck; breaking away at f_static instead gave an endless zero-length
// slide/stop sequence.

#include "sim/params/plant_params.hpp"
#include "sim/plant/plant_state.hpp"

namespace dctsync::sim::plant {

/// The piston and fork.
class Fork {
 public:
  /// Builds the fork from validated parameters.
  explicit Fork(const ForkParams& params);

  /// Returns the fork acceleration in m/s² given its mode, velocity and the other forces F_a,r (N).
  double Acceleration(const PlantModes& mode, double velocity_m_per_s, double other_N) const;
  /// Returns the friction force F_a,sc + F_a,vf in N acting on the fork (eqs. 2.3–2.4).
  double Friction(const PlantModes& mode, double velocity_m_per_s, double other_N) const;
  /// Returns true when friction can hold the fork at rest against `other_N` (eq. 2.3).
  bool Holds(double other_N) const { return other_N <= static_N_ && -other_N <= static_N_; }

  /// Returns the breakaway force max(f_static, f_coulomb) in N.
  double static_friction_N() const { return static_N_; }

 private:
  double per_mass_;  // 1/m_f (a product instead of a division per evaluation)
  double viscous_N_s_per_m_;
  double static_N_;  // breakaway force, max(f_static, f_coulomb)
  double coulomb_N_;
};

}  // namespace dctsync::sim::plant
