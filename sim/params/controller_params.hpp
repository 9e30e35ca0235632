#pragma once
// Parameters of the control software (thesis chapter 4, appendices B–C).

#include <optional>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Transport PID of one state (eq. 4.8/4.10): u = K (e + K_i ∫e + K_d de/dt).
struct StatePid {
  // K = gain_factor · K̃ when the gains are derived from the model (section 5: 0.3; 0.05 engaging).
  double gain_factor = 0.3;
  double K_N_per_m = 0.0;
  double Ki_per_s = 0.0;
  double Kd_s = 0.0;
  // The integral part is enabled this long after entering the state (CalcControlParams, table C.1).
  double integral_delay_s = 0.05;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("gain_factor", s.gain_factor, Rule::NonNegative());
    v.Number("K_N_per_m", s.K_N_per_m, Rule::NonNegative(), "N/m");
    v.Number("Ki_per_s", s.Ki_per_s, Rule::NonNegative(), "1/s");
    v.Number("Kd_s", s.Kd_s, Rule::NonNegative(), "s");
    v.Number("integral_delay_s", s.integral_delay_s, Rule::NonNegative(), "s");
  }
};

/// Position the transport PID feeds back: y1 as in the thesis, y1 corrected by a Smith
/// predictor around the PID, or a Kalman predictor's fork position T_ad + T_cd ahead.
enum class TransportFeedback { kMeasured, kSmith, kKalman };

/// Noise model of the Kalman predictor (sim/control/kalman_predictor.hpp): R = position_noise_m²,
/// Q from a white force on the fork and a random-walk force bias.
struct KalmanParams {
  // What the model's fork position may differ from the measured one by, 0.1 mm: the fork–sleeve
  // spring the model omits deflects 0.15 mm under a 150 N synchronization force (k_fs = 1e6 N/m),
  // and table 5.1's sensor backlash is 0.2 mm (±0.1 mm); the 0.01 mm sensor count is far below
  // both. Smaller values trust the sensor more and pass its steps on: at one count (1e-5 m) the
  // loop crosses |L| = 1 again near the Nyquist frequency and turns unstable at 1.5 × T_ad in the
  // model; at 0.1 mm it is stable for 0.5–1.5 × T_ad
  // (docs/studies/2026-12-17-kalman-position-noise.md).
  double position_noise_m = 1.0e-4;
  // Force the model does not know, held over one sample: detent-table and friction errors, the
  // fork–sleeve spring. 5 N is 1/6 of the detent's 30 N peak.
  double force_noise_N = 5.0;
  // Drift rate of the force bias state (it takes up a blocked sleeve, a wrong friction): the
  // per-sample random-walk step is this·sqrt(T_s), 200 N/√s ≈ 11 N per 3.125 ms sample. > 0, so
  // that the position and bias modes are driven by noise and the filter DARE has its stabilizing
  // solution.
  double bias_rate_N_per_sqrt_s = 200.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("position_noise_m", s.position_noise_m, Rule::Positive(), "m");
    v.Number("force_noise_N", s.force_noise_N, Rule::NonNegative(), "N");
    v.Number("bias_rate_N_per_sqrt_s", s.bias_rate_N_per_sqrt_s, Rule::Positive(), "N/sqrt(s)");
  }
};

/// The names of TransportFeedback in JSON.
inline const config::Choices<TransportFeedback>& TransportFeedbackChoices() {
  static const config::Choices<TransportFeedback> choices{{"measured", TransportFeedback::kMeasured},
                                                          {"smith", TransportFeedback::kSmith},
                                                          {"kalman", TransportFeedback::kKalman}};
  return choices;
}

/// Per-state choice of the transport feedback; a state left null follows transport.feedback.
struct FeedbackByState {
  std::optional<TransportFeedback> before_sync, after_sync, engaging, disengaging;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Choice("before_sync", s.before_sync, TransportFeedbackChoices());
    v.Choice("after_sync", s.after_sync, TransportFeedbackChoices());
    v.Choice("engaging", s.engaging, TransportFeedbackChoices());
    v.Choice("disengaging", s.disengaging, TransportFeedbackChoices());
  }
};

/// Transport controller of states ±1, ±3, ±4 and 10 (section 4.3.1).
struct TransportParams {
  // When true, K, K_i, K_d of every state are computed from the controller's model by the
  // Ziegler–Nichols step rule of table 4.5 (K = gain_factor·1.2/(bL), K_i = 1/(2L), K_d = L/2,
  // erratum 1), and the K_N_per_m/Ki_per_s/Kd_s fields show the result; set false to give them.
  bool derive_from_model = true;
  StatePid before_sync{0.3};
  StatePid after_sync{0.3};
  StatePid engaging{0.05};
  StatePid disengaging{0.3};
  // The feedback of every transport state (the single string of the first version, still the
  // way to set all four), and the predictor that feeds the detent estimation with
  // observer.prediction_for_detent. A state's entry in feedback_per_state, when not null,
  // overrides it for that state's PID. A predictor used by any state runs every sample.
  TransportFeedback feedback = TransportFeedback::kMeasured;
  FeedbackByState feedback_per_state;
  KalmanParams kalman;

  /// Returns the feedback of the PID in `state` ("before_sync", "after_sync", "engaging",
  /// "disengaging" as the members of FeedbackByState).
  TransportFeedback FeedbackOf(const std::optional<TransportFeedback> FeedbackByState::*state) const {
    return (feedback_per_state.*state).value_or(feedback);
  }
  /// Returns true when `kind` is the feedback of some state or transport.feedback itself.
  bool Uses(TransportFeedback kind) const {
    return feedback == kind || FeedbackOf(&FeedbackByState::before_sync) == kind ||
           FeedbackOf(&FeedbackByState::after_sync) == kind || FeedbackOf(&FeedbackByState::engaging) == kind ||
           FeedbackOf(&FeedbackByState::disengaging) == kind;
  }

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Flag("derive_from_model", s.derive_from_model);
    v.Choice("feedback", s.feedback, TransportFeedbackChoices());
    v.Group("feedback_per_state", s.feedback_per_state);
    v.Group("kalman", s.kalman);
    v.Group("before_sync", s.before_sync);
    v.Group("after_sync", s.after_sync);
    v.Group("engaging", s.engaging);
    v.Group("disengaging", s.disengaging);
  }
};

/// Synchronization-interval controller (section 4.3.2, appendix B).
enum class SyncMode { kManual, kPid };

/// The seven parameters of the manual synchronization controller (table 4.7) and its PID alternative.
struct SyncControllerParams {
  SyncMode mode = SyncMode::kManual;
  double f_0_N = 15.0;            // section 5
  double f_ss_N = 75.0;           // section 5
  // Section 5 leaves f_max blank (erratum 7). 150 N is the smallest value that admits 5.4's
  // f_ss = 150 N (f_ss ≤ f_max); it gives the normal case a mean deceleration of ≈1240 rad/s² on
  // the cone of plant_params.hpp (5.1: ≈1210 rad/s²) and keeps line 1 far below p_max with the
  // back pressure and compensations (A_1 p_max = 471 N). It was chosen with S1/S2 in view (a
  // guess, not a measurement: it is in the tuner's design vector). The negative side uses
  // f_max·A_2/A_1 (appendix B has f_maxPos, f_maxNeg; A_2 < A_1, section 5.1), which makes its
  // synchronization slower per rad/s, as 5.1 explains.
  double f_max_N = 150.0;
  double f_end_N = 35.0;          // section 5
  double k_s_lo_N_per_s = 4.0e3;  // section 5
  double k_s_hi_N_per_s = 2.0e4;  // section 5
  double omega_end_rad_per_s = 5.0;  // section 5
  // T_d = T_ad + T_cd + this: delay from requested force to synchronization force (4.3.2). The
  // thesis' 10 ms stands for its plant's pressure-to-force dynamics; unset (the default), it is
  // the lag of the controller's own plant model, sim/model/force_lag.hpp (≈1.7 ms here: a_h plus
  // μ_a,vf/k_fs), so that appendix B does not count force that has already arrived.
  std::optional<double> force_dynamics_delay_s;
  StatePid pid{0.0, 0.0, 0.0, 0.0, 0.0};

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Choice("mode", s.mode, config::Choices<SyncMode>{{"manual", SyncMode::kManual}, {"pid", SyncMode::kPid}});
    v.Number("f_0_N", s.f_0_N, Rule::Positive(), "N");
    v.Number("f_ss_N", s.f_ss_N, Rule::Positive(), "N");
    v.Number("f_max_N", s.f_max_N, Rule::Positive(), "N");
    v.Number("f_end_N", s.f_end_N, Rule::Positive(), "N");
    v.Number("k_s_lo_N_per_s", s.k_s_lo_N_per_s, Rule::Positive(), "N/s");
    v.Number("k_s_hi_N_per_s", s.k_s_hi_N_per_s, Rule::Positive(), "N/s");
    v.Number("omega_end_rad_per_s", s.omega_end_rad_per_s, Rule::NonNegative(), "rad/s");
    v.Number("force_dynamics_delay_s", s.force_dynamics_delay_s, Rule::NonNegative(), "s");
    v.Group("pid", s.pid);
  }
  void Check(const config::Checker& c) const;
};

/// Detent compensation source (section 5.4).
enum class DetentCompensation { kModel, kNone, kTable };

/// Grid over which the observer fits the affine-in-speed, quartic-in-temperature drag model
/// (section 4.2.3, eq. 4.6) to the drag it believes (the nominal plant's drag model).
struct DragFitParams {
  // Temperatures: the scenarios of chapter 5 run at 10 and 60 degC. Over 0..120 degC the quartic
  // of eq. 4.6 follows the per-temperature coefficients within a few per cent; it cannot follow
  // the Walther viscosity's steep rise below 0 degC (from -20 degC the fit is 70 % off at 60 degC),
  // so colder oil is an extrapolation of the fit.
  double temperature_min_C = 0.0;
  double temperature_max_C = 120.0;
  int temperature_points = 15;
  // Speeds: the input shaft runs between about 75 and 350 rad/s in chapter 5; the fit starts
  // clear of the smoothed sign of the drag model near standstill (fig. 2.11 is affine there too).
  double speed_min_rad_per_s = 20.0;
  double speed_max_rad_per_s = 400.0;
  int speed_points = 20;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("temperature_min_C", s.temperature_min_C, Rule::Between(-60.0, 200.0), "degC");
    v.Number("temperature_max_C", s.temperature_max_C, Rule::Between(-60.0, 200.0), "degC");
    v.Integer("temperature_points", s.temperature_points, Rule::Between(5, 1000));
    v.Number("speed_min_rad_per_s", s.speed_min_rad_per_s, Rule::NonNegative(), "rad/s");
    v.Number("speed_max_rad_per_s", s.speed_max_rad_per_s, Rule::Positive(), "rad/s");
    v.Integer("speed_points", s.speed_points, Rule::Between(2, 10000));
  }
  void Check(const config::Checker& c) const;
  /// Compares every field exactly (the key of the memoised drag fit).
  bool operator==(const DragFitParams&) const = default;
};

/// Observer options (section 4.2).
struct ObserverParams {
  // Section 5.6: use the fork position prediction as the detent-estimation input.
  bool prediction_for_detent = false;
  // Section 4.2.1: use the prediction as controller feedback (not used in the thesis).
  bool prediction_for_feedback = false;
  DetentCompensation detent_compensation = DetentCompensation::kModel;
  // Used when detent_compensation = "table" (section 5.4, fig. 5.7).
  DetentTable detent_table;
  bool friction_compensation = true;
  bool drag_compensation = true;
  // Eq. 2.3 in the observer: a fork speed estimate below this counts as standstill (static
  // friction). One count of the 0.01 mm sensor per sample is 3.2 mm/s at T_s = 3.125 ms, so a
  // zero backward difference (eq. 4.5) is standstill and any movement of one count is not.
  double standstill_speed_m_per_s = 1.0e-3;
  DragFitParams drag_fit;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Flag("prediction_for_detent", s.prediction_for_detent);
    v.Flag("prediction_for_feedback", s.prediction_for_feedback);
    v.Choice("detent_compensation", s.detent_compensation,
             config::Choices<DetentCompensation>{{"model", DetentCompensation::kModel},
                                                 {"none", DetentCompensation::kNone},
                                                 {"table", DetentCompensation::kTable}});
    v.Group("detent_table", s.detent_table);
    v.Flag("friction_compensation", s.friction_compensation);
    v.Flag("drag_compensation", s.drag_compensation);
    v.Number("standstill_speed_m_per_s", s.standstill_speed_m_per_s, Rule::Positive(), "m/s");
    v.Group("drag_fit", s.drag_fit);
  }
};

/// State machine (section 4.1, appendix C).
struct StateMachineParams {
  // Position reference ramp of ±4, Engaging (section 5: 0.1 mm/ms): the speed the sleeve hits the
  // end stop with.
  double ramp_rate_m_per_s = 0.1;
  // Position reference ramp of 10, Disengaging (section 5: the same 0.1 mm/ms). A parameter of its
  // own: a slower ±4 ramp softens the end-stop impact, but the same ramp out of the gear reaches
  // neutral later and delays the next gear (docs/studies/2026-12-18-disengaging-ramp.md).
  double disengaging_ramp_rate_m_per_s = 0.1;
  // HandleCounter(): band around the reference and the time to stay in it before StateShift.
  // 0.5 mm: the sleeve comes into neutral at ≈0.35 m/s at the end of Disengaging (10) and the
  // detent stops it ≈0.3 mm past neutral (the ±0.3 mm groove of the detent table); with 0.2 mm the
  // fork never settled there, the integral (wound up while the fork lagged the ramp) pushed the
  // sleeve on to −2.4 mm and back, and the negative gear of 5.1 took 464 ms instead of ≈300 ms.
  double settle_band_m = 0.5e-3;
  double settle_time_s = 10.0e-3;
  // dω of fig. 4.2: |slip| below this ends the synchronization state.
  double sync_done_slip_rad_per_s = 2.0;
  // Idle-line pressure (CalcBackPressure): enough braking force without saturating the active line.
  double back_pressure_Pa = 2.0e5;
  // Position reference of ±1 (Before Synchronization): l_synch + this, stepped. Aimed at l_synch
  // itself, the PD part slows the fork as it nears the target while the detent pulls back
  // (30–40 N from 0.8 to 3.5 mm), and the sleeve creeps the last tenths of a millimetre: in the
  // normal case it arrives 75 ms after the request with 0, 60 ms with 0.2 mm, 52 ms with 0.5 mm,
  // at 0.04 m/s (S4: < 0.1 m/s).
  double before_sync_reference_offset_m = 0.5e-3;
  // ±1 -> ±2 when direction·y1 >= l_synch + this (fig. 4.2: the fork has reached the
  // synchronization position), or on StateShift.
  double sync_entry_offset_m = 0.0;
  // ±3 -> ±4 on StateShift (settled at l_dogg,start), or when direction·y1 > l_dogg,start + this:
  // the sleeve has passed the dogging start without stabilising there (section 5, ±3 text).
  double engage_transition_offset_m = 0.5e-3;
  // l_dogg,start as the control software knows it: the thesis' 3.5 mm (fig. 5.1), the ±3 reference.
  // The plant's true tooth tips follow from plant.sleeve.dog_teeth and are not the controller's to read.
  double dogging_start_m = 3.5e-3;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("ramp_rate_m_per_s", s.ramp_rate_m_per_s, Rule::Positive(), "m/s");
    v.Number("disengaging_ramp_rate_m_per_s", s.disengaging_ramp_rate_m_per_s, Rule::Positive(), "m/s");
    v.Number("settle_band_m", s.settle_band_m, Rule::Positive(), "m");
    v.Number("settle_time_s", s.settle_time_s, Rule::NonNegative(), "s");
    v.Number("sync_done_slip_rad_per_s", s.sync_done_slip_rad_per_s, Rule::Positive(), "rad/s");
    v.Number("back_pressure_Pa", s.back_pressure_Pa, Rule::NonNegative(), "Pa");
    v.Number("before_sync_reference_offset_m", s.before_sync_reference_offset_m, Rule::Between(-2.0e-3, 5.0e-3), "m");
    v.Number("sync_entry_offset_m", s.sync_entry_offset_m, Rule::Between(-2.0e-3, 2.0e-3), "m");
    v.Number("engage_transition_offset_m", s.engage_transition_offset_m, Rule::Between(0.0, 5.0e-3), "m");
    v.Number("dogging_start_m", s.dogging_start_m, Rule::Positive(), "m");
  }
};

/// The whole control software.
struct ControllerParams {
  double sample_time_s = 3.125e-3;   // T_s (section 5)
  int control_delay_samples = 1;     // T_cd = T_s (chapter 4)
  TransportParams transport;
  SyncControllerParams sync;
  ObserverParams observer;
  StateMachineParams state_machine;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("sample_time_s", s.sample_time_s, Rule::Above(0.0, 1.0), "s");
    v.Integer("control_delay_samples", s.control_delay_samples, Rule::Between(0, 100), "samples");
    v.Group("transport", s.transport);
    v.Group("sync", s.sync);
    v.Group("observer", s.observer);
    v.Group("state_machine", s.state_machine);
  }
  void Check(const config::Checker& c) const;
};

/// Checks the controller parameters that depend on the plant the controller believes; throws
/// config::InputError naming the field under `path` (e.g. "controller").
///
/// Rules: the synchronization force on each side must be reachable with the idle line at its back
/// pressure (appendix B, erratum 7: f_max is chosen so that the active line does not saturate):
///   f_max <= A_1 p_max - A_2 back_pressure            (positive side, line 1 active)
///   f_max A_2/A_1 <= A_2 p_max - A_1 back_pressure    (negative side, line 2 active)
/// and the back pressure itself must not exceed p_max.
void CheckAgainstPlant(const ControllerParams& controller, const PlantParams& plant,
                       const std::string& path = "controller", const config::SourceMap& sources = {});

}  // namespace dctsync::sim
