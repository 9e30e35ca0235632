#pragma once
// Manual synchronization controller (section 4.3.2, appendix B).

#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Constants of the manual controller, resolved from the controller and nominal plant parameters.
struct ManualSyncSettings {
  double f_0_N = 15.0;
  double f_ss_N = 75.0;
  double f_max_positive_N = 300.0;  // f_maxPos
  double f_max_negative_N = 225.0;  // f_maxNeg = f_max·A_2/A_1 (the smaller piston side)
  double f_end_N = 35.0;
  double k_s_lo_N_per_s = 4.0e3;
  double k_s_hi_N_per_s = 2.0e4;
  double omega_end_rad_per_s = 5.0;
  double sample_time_s = 3.125e-3;
  double delay_s = 11.325e-3;  // T_d = T_ad + T_cd + force dynamics
  // r_m n_r μ_cone / (J_input sin θ_cone): shaft deceleration per newton of synchronization
  // force (eq. 4.11; appendix B's Constant without the sign; n_r = 1 there).
  double shaft_gain_rad_per_s2_per_N = 0.0;
};

/// Returns the settings for `controller` believing `nominal`.
ManualSyncSettings MakeManualSyncSettings(const ControllerParams& controller, const PlantParams& nominal);

/// One sample's inputs of appendix B's function.
struct ManualSyncInputs {
  bool first_sample = false;          // FirstSample (ControllerSenable rising)
  int direction = 1;                  // sign of the state S (+1 positive gear, -1 negative)
  double start_force_N = 0.0;         // first sample only: |u_t(k−1)| from the transport PID
  double input_speed_rad_per_s = 0.0; // w_i
  double rot_speed_reference_rad_per_s = 0.0;
};

/// Internals of the last sample, for traces and tests.
struct ManualSyncDiagnostics {
  double a_minus_N_s = 0.0;      // A_-: requested force integrated over the last T_d
  double a_plus_N_s = 0.0;       // A_+: force to come until f_end on the nominal decrease
  double omega_searched_rad_per_s = 0.0;
  double area_desired_N_s = 0.0;
  bool decrease_started = false;  // DecStart
  double turning_force_N = 0.0;   // F_turn
  int counter = 0;                // samples at f_max (T_clock = counter·T_s)
};

/// The synchronization force algorithm of appendix B, on force magnitudes; the caller multiplies
/// by the direction (table 4.6: the output is negative for the gear g_n).
///
/// Errata 6: `ForceArea = A_a + A_b` is A_- + A_+ and `F_TurningValue` is F_turn. F_turn is the
/// request of the sample before the decrease starts (the value the decrease turns from). On the
/// first sample F_reqOld is max(f_0, start force): the ramp starts from the last transport output
/// if it is larger than f_0, else from f_0 (4.3.2).
class ManualSyncController {
 public:
  explicit ManualSyncController(const ManualSyncSettings& settings);

  /// Returns the requested synchronization force magnitude in N for this sample.
  double Step(const ManualSyncInputs& in);
  /// Returns what the last Step computed.
  const ManualSyncDiagnostics& diagnostics() const { return diag_; }
  const ManualSyncSettings& settings() const { return s_; }

 private:
  ManualSyncSettings s_;
  bool dec_start_ = false;
  double f_turn_ = 0.0;
  double f_req_old_ = 0.0;
  int counter_ = 0;
  ManualSyncDiagnostics diag_;
};

}  // namespace dctsync::sim
