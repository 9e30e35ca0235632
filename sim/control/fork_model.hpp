#pragma once
// The fork-and-sleeve model the observer's predictions believe (eq. 4.1/4.2).

#include <optional>

#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// The fork-and-sleeve model the prediction believes (eq. 4.1/4.2; spring and damper omitted).
struct ForkModel {
  double mass_kg = 0.6;                  // m_f + m_s
  double viscous_N_s_per_m = 300.0;      // μ_a,vf + μ_s,df
  double static_friction_N = 8.0;        // f_a,static
  double coulomb_friction_N = 5.0;       // f_a,coulomb
  double area_1_m2 = 3.1416e-4;
  double area_2_m2 = 2.3562e-4;
  double standstill_speed_m_per_s = 1.0e-3;
  double sample_time_s = 3.125e-3;
  std::optional<DetentTable> detent;     // the controller's detent table, or none

  /// Returns the detent estimate at `position_m` (0 without a table).
  double Detent(double position_m) const { return detent ? detent->ForceAt(position_m) : 0.0; }
  /// Returns F_a,sc of eq. 2.3 at fork speed `velocity` with `other_forces_N` (F_a,r) acting.
  double Friction(double velocity_m_per_s, double other_forces_N) const;
};

/// Returns the fork model the observer builds from the nominal plant and the controller settings
/// (the detent table chosen by observer.detent_compensation, m_f + m_s, μ_a,vf + μ_s,df, T_s).
ForkModel MakeForkModel(const PlantParams& nominal, const ControllerParams& params);

/// Fork position and velocity.
struct ForkMotion {
  double position_m = 0.0;
  double velocity_m_per_s = 0.0;
};

}  // namespace dctsync::sim
