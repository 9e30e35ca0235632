#pragma once
// State machine block (section 4.1, appendix C, fig. C.1 and table C.1).
//
// Reconstruction of fig. C.1 (the flowchart itself is not in the text; this follows fig. 4.2,
// table C.1 and chapters 4–5). d = ±1 is the side of the actual gear request.
//
//   0  Neutral           -> d·1   GearRequest ≠ neutral (ActualGearRequest := GearRequest)
//   d·1 Before Sync      -> d·2   d·y1 ≥ l_synch + sync_entry_offset, or StateShift
//   d·2 Synchronization  -> d·3   |slip| < dω (sync_done_slip_rad_per_s)
//   d·3 After Sync       -> d·4   StateShift, or d·y1 > l_dogg,start + engage_transition_offset
//   d·4 Engaging         -> 5     StateShift
//   5  Engaged           -> 10    GearRequest ≠ ActualGearRequest
//   10 Disengaging       -> 0     StateShift (settled at neutral); ActualGearRequest := neutral
//   d·1 … d·4            -> 10    GearRequest ≠ ActualGearRequest (changed before engagement)
//
// Position references (CalcPositionReference, stepped unless noted):
//   d·1: d·(l_synch + before_sync_reference_offset)      towards the synchronization position
//   d·2: held at d·l_synch (not used: the synchronization controller is force control)
//   d·3: d·l_dogg,start       "to stabilise the sleeve where dogging may start" (section 5)
//   d·4: ramp at ramp_rate from y1 at entry to d·end_stop (section 5: 0.1 mm/ms)
//   5:   d·end_stop (not used)          10: ramp at disengaging_ramp_rate from y1 at entry to 0
//   0:   0 (not used)
// HandleCounter compares y1 with the state's target (the end of a ramp), so StateShift means the
// fork has settled within settle_band of where the state is taking it for settle_time.
// BackPressure (CalcBackPressure): 0 in 0 and 5; in ±2 0 while the active line would saturate with
// the nominal back pressure (reported by the pressure calculation of the previous sample), the
// nominal value again once it would not; the nominal value elsewhere.
// ControllerSwitch: 0 in 0 and 5, 2 in ±2, 1 elsewhere. Integral part: enabled once the state has
// lasted its integral_delay_s (CalcControlParams), counted from each transition.
// Slip (erratum 5): slip = ω_i − RotSpeedReference with RotSpeedReference = i_gear·ω_o, ω_o
// measured positive in the driving direction (this project's sign of eq. 2.14).

#include "sim/control/control_types.hpp"
#include "sim/control/transport_gains.hpp"
#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Inputs of the state machine for one sample (table 4.2).
struct StateMachineInputs {
  double position_m = 0.0;           // y1 (or its prediction when used as feedback)
  double input_speed_rad_per_s = 0.0;   // y2
  double output_speed_rad_per_s = 0.0;  // y3
  Gear gear_request = Gear::kNeutral;
  bool saturated_at_nominal_back_pressure = false;  // from the pressure calculation, last sample
};

/// Outputs of the state machine for one sample (table 4.2).
struct StateMachineOutputs {
  ControlState state = ControlState::kNeutral;
  Gear actual_gear = Gear::kNeutral;
  int direction = 0;                 // side the fork is working on: +1, -1, 0 in neutral
  bool transition = false;           // the state changed in this sample
  double position_reference_m = 0.0;
  double target_position_m = 0.0;    // where the state's reference is heading
  double rot_speed_reference_rad_per_s = 0.0;
  double slip_rad_per_s = 0.0;
  ControllerSwitch controller_switch = ControllerSwitch::kNone;
  bool transport_enable = false;     // ControllerTenable
  bool sync_first_sample = false;    // first sample with ControllerSenable
  PidGains gains;                    // ControllerParams (K, K_i, K_d) of the state
  TransportFeedback feedback = TransportFeedback::kMeasured;  // what the state's transport PID feeds back
  bool integral_enabled = false;
  double back_pressure_Pa = 0.0;
  bool state_shift = false;
  double time_in_state_s = 0.0;
};

/// Geometry and gear ratios the state machine believes (nominal plant).
struct StateMachineGeometry {
  double sync_position_m = 3.0e-3;
  double end_stop_m = 8.0e-3;
  double gear_ratio_positive = 2.0;
  double gear_ratio_negative = 0.75;
};

/// The state machine of appendix C; one Step per controller sample.
class StateMachine {
 public:
  StateMachine(const StateMachineGeometry& geometry, const ControllerParams& params, const PlantParams& nominal);

  /// Advances one sample: HandleCounter, transitions, then the functions of table C.1.
  StateMachineOutputs Step(const StateMachineInputs& in);
  /// Returns to neutral with every counter cleared.
  void Reset();

  ControlState state() const { return state_; }

 private:
  void Enter(ControlState next, double position_m);
  double Target() const;
  double RatioOf(int direction) const;

  StateMachineGeometry geo_;
  StateMachineParams sm_;
  double ts_;
  PidGains before_sync_, after_sync_, engaging_, disengaging_, sync_pid_;
  double delay_before_sync_, delay_after_sync_, delay_engaging_, delay_disengaging_, delay_sync_;
  TransportFeedback feedback_before_sync_, feedback_after_sync_, feedback_engaging_, feedback_disengaging_;
  bool sync_pid_mode_;
  int settle_samples_;

  ControlState state_ = ControlState::kNeutral;
  Gear actual_gear_ = Gear::kNeutral;
  long samples_in_state_ = 0;
  int settle_count_ = 0;
  double reference_m_ = 0.0;
  bool entered_ = false;
};

/// Returns the geometry of the nominal plant.
StateMachineGeometry MakeStateMachineGeometry(const PlantParams& nominal);

}  // namespace dctsync::sim
