#pragma once
// Input and output shafts (thesis 2.3): J_i·dω_i/dt = M_a + M_drag (eq. 2.17) with the
// temperature-dependent truth drag of DragParams (nonlinear in ω and τ; the affine eq. 2.16 is the
// controller's fit, not the plant). The output shaft speed ω_o ≥ 0 is an input: the vehicle
// dominates it. Slip = ω_i − i·ω_o (docs/model.md, erratum 5).

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The input shaft, the gear ratios and the output-shaft speed.
class Shafts {
 public:
  /// Builds the shafts from validated parameters at oil temperature `oil_temperature_C` and
  /// output-shaft speed `output_speed_rad_per_s` (≥ 0 forward).
  Shafts(const ShaftParams& params, double oil_temperature_C, double output_speed_rad_per_s);

  /// Returns RotSpeedReference = i·ω_o in rad/s for the gear on `side` (+1 positive, −1 negative).
  double Reference(int side) const { return side >= 0 ? reference_positive_ : reference_negative_; }
  /// Returns slip = ω_i − RotSpeedReference in rad/s to the gear on `side`.
  double Slip(double input_speed_rad_per_s, int side) const { return input_speed_rad_per_s - Reference(side); }
  /// Returns the truth drag torque in N m at input-shaft speed `input_speed_rad_per_s`.
  double Drag(double input_speed_rad_per_s) const { return drag_.TorqueAt(input_speed_rad_per_s); }

  /// Returns dω_i/dt in rad/s² of the free input shaft under the net torque `torque_Nm`.
  double AngularAcceleration(double torque_Nm) const { return torque_Nm * per_inertia_; }
  double inertia_kg_m2() const { return inertia_kg_m2_; }
  /// Returns 1/J_i in 1/(kg m²): the input shaft's speed change per unit angular impulse.
  double inverse_inertia_per_kg_m2() const { return per_inertia_; }
  double output_speed_rad_per_s() const { return output_speed_rad_per_s_; }

 private:
  double inertia_kg_m2_;
  double per_inertia_;  // 1/J_i
  double output_speed_rad_per_s_;
  double reference_positive_;
  double reference_negative_;
  DragCoefficients drag_;
};

}  // namespace dctsync::sim::plant
