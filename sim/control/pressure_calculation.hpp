#pragma once
// Pressure calculation block (section 4.4): compensation (eqs. 4.15–4.16) and line pressures (4.17).

#include "sim/control/control_types.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Constants of the block from the nominal plant.
struct PressureSettings {
  double area_1_m2 = 3.1416e-4;
  double area_2_m2 = 2.3562e-4;
  double max_pressure_Pa = 15.0e5;
  // sin θ_cone / (r_m μ_cone n_r): synchronization force per newton metre of cone torque
  // (eq. 2.15 inverted; eq. 4.16 has n_r = 1).
  double force_per_torque_per_m = 0.0;
  bool drag_compensation = true;
};

/// Returns the settings for the nominal plant; `drag_compensation` is observer.drag_compensation.
PressureSettings MakePressureSettings(const PlantParams& nominal, bool drag_compensation);

/// One sample's inputs (table 4.8).
struct PressureInputs {
  double controller_force_N = 0.0;  // u_i
  ControllerSwitch controller_switch = ControllerSwitch::kNone;
  ControlState state = ControlState::kNeutral;
  int direction = 0;                 // +1: line 1 preferred active, -1: line 2 (4.4)
  double back_pressure_Pa = 0.0;     // BackPressure requested now
  double nominal_back_pressure_Pa = 0.0;  // the back pressure when not dropped (for saturation)
  double detent_estimate_N = 0.0;
  double friction_estimate_N = 0.0;
  double drag_estimate_N_m = 0.0;    // M_drag estimate, negative for positive ω_i
  double slip_rad_per_s = 0.0;       // ω_s = ω_i − RotSpeedReference
};

/// One sample's outputs.
struct PressureOutputs {
  double p1_req_Pa = 0.0;
  double p2_req_Pa = 0.0;
  double force_request_N = 0.0;     // F_req of eq. 4.15
  double drag_compensation_N = 0.0; // eq. 4.16
  int active_line = 0;              // 1 or 2; 0 when no controller is active
  bool active_line_saturated = false;           // the active request was clipped at p_max
  bool saturated_at_nominal_back_pressure = false;  // it would be with the nominal back pressure
};

/// Returns DragCompensation of eq. 4.16 (0 outside states ±2).
double DragCompensation(const PressureSettings& s, ControlState state, double controller_force_N,
                        double drag_estimate_N_m, double slip_rad_per_s);

/// Returns the pressure requests for one sample: F_req = u − detent − friction − drag
/// compensation (eq. 4.15); the preferred active line gets eq. 4.17 with the idle line at the back
/// pressure; when that request would be negative the other line becomes active; both requests are
/// clamped to [0, p_max]. With ControllerSwitch 0 (states 0 and 5) both requests are zero and no
/// compensation is applied (a choice: the thesis leaves the pressures of those states open, and a
/// detent "compensation" in the engaged state would pull the sleeve out of the end stop).
PressureOutputs CalculatePressures(const PressureSettings& s, const PressureInputs& in);

}  // namespace dctsync::sim
