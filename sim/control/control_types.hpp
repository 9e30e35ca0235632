#pragma once
// Signals of the control software (table 4.1) and its state numbering (fig. 4.2, appendix C).

#include "sim/params/scenario_params.hpp"

namespace dctsync::sim {

/// State of the state machine; the value is the thesis' number (fig. 4.2). Negative states are the
/// counterparts in the negative fork direction.
enum class ControlState : int {
  kNeutral = 0,
  kBeforeSyncPositive = 1,
  kSyncPositive = 2,
  kAfterSyncPositive = 3,
  kEngagingPositive = 4,
  kBeforeSyncNegative = -1,
  kSyncNegative = -2,
  kAfterSyncNegative = -3,
  kEngagingNegative = -4,
  kEngaged = 5,
  kDisengaging = 10,
};

/// Returns the thesis' number of `state` (0, ±1 … ±4, 5, 10).
constexpr int StateNumber(ControlState state) { return static_cast<int>(state); }

/// Returns the interval of a directional state (1 … 4), or the number itself for 0, 5 and 10.
constexpr int StatePhase(ControlState state) {
  const int n = StateNumber(state);
  return n < 0 ? -n : n;
}

/// Returns +1 for states 1…4, -1 for -1…-4, 0 otherwise.
constexpr int StateDirection(ControlState state) {
  const int n = StateNumber(state);
  return (n >= 1 && n <= 4) ? 1 : (n <= -1 ? -1 : 0);
}

/// Returns the directional state of `phase` (1 … 4) on side `direction` (+1/-1).
constexpr ControlState DirectionalState(int phase, int direction) {
  return static_cast<ControlState>(direction < 0 ? -phase : phase);
}

/// Controller selected by the state machine (ControllerSwitch of tables 4.2/4.4/4.6).
enum class ControllerSwitch : int { kNone = 0, kTransport = 1, kSynchronization = 2 };

/// Returns +1, -1 or 0 for a gear.
constexpr int GearDirection(Gear g) { return static_cast<int>(g); }

/// What the control software sees each sample (table 4.1 plus the oil temperature, 4.2.3).
struct ControlInputs {
  double y1_m = 0.0;                 // fork position measurement l_f
  double y2_rad_per_s = 0.0;         // input shaft speed ω_i
  double y3_rad_per_s = 0.0;         // output shaft speed ω_o (positive in driving direction)
  Gear gear_request = Gear::kNeutral;
  double oil_temperature_C = 60.0;
};

/// What the control software computes each sample: the two pressure requests and diagnostics.
struct ControlOutputs {
  double p1_req_Pa = 0.0;
  double p2_req_Pa = 0.0;
  ControlState state = ControlState::kNeutral;
  Gear actual_gear = Gear::kNeutral;  // ActualGearRequest of fig. C.1
  ControllerSwitch controller_switch = ControllerSwitch::kNone;
  double position_reference_m = 0.0;
  double rot_speed_reference_rad_per_s = 0.0;  // RotSpeedReference = i·ω_o of the state's gear
  double slip_rad_per_s = 0.0;                 // ω_i − RotSpeedReference (erratum 5)
  double controller_force_N = 0.0;             // u_t or u_s
  double position_feedback_m = 0.0;            // y1 or its prediction (prediction_for_feedback)
  double position_prediction_m = 0.0;          // eqs. 4.2–4.5 over T_ad + T_cd (NaN when not reported)
  double velocity_estimate_m_per_s = 0.0;      // eq. 4.5
  double detent_estimate_N = 0.0;
  double friction_estimate_N = 0.0;            // static/Coulomb, eq. 2.3
  double drag_estimate_N_m = 0.0;              // eq. 2.16 with eq. 4.6
  double drag_compensation_N = 0.0;            // eq. 4.16
  double force_request_N = 0.0;                // F_req of eq. 4.15
  int active_line = 0;                         // 1 or 2, 0 when no pressure is requested
  double back_pressure_Pa = 0.0;               // idle-line request
  bool active_line_saturated = false;          // active request clipped at p_max
  bool state_shift = false;                    // StateShift of HandleCounter()
  bool integral_enabled = false;               // CalcControlParams(): integral part active
};

}  // namespace dctsync::sim
