#pragma once
// Observer block (section 4.2): fork velocity/position prediction (eqs. 4.2–4.5), detent and
// static/Coulomb friction estimation (4.2.2, eq. 2.3), input-shaft drag estimation (4.2.3).

#include <limits>
#include <optional>

#include "sim/control/drag_estimation.hpp"
#include "sim/control/fork_model.hpp"
#include "sim/control/kalman_predictor.hpp"
#include "sim/control/smith_predictor.hpp"
#include "sim/control/control_types.hpp"
#include "sim/control/ring_buffer.hpp"
#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// A pair of stored pressure requests.
struct PressureRequest {
  double p1_Pa = 0.0;
  double p2_Pa = 0.0;
};

/// Iterates eqs. 4.2–4.4 once per stored request, oldest first: F_Σ = (A_1 p_1 − A_2 p_2 −
/// (μ_a,vf + μ_s,df) v + F_sc + F_det)/(m_f + m_s); l += T_s v + T_s²/2 F_Σ; v += T_s F_Σ.
ForkMotion PredictForkMotion(const ForkModel& model, ForkMotion start, const RingBuffer<PressureRequest>& requests);

/// Observer outputs of one sample (table 4.3).
struct ObserverOutputs {
  double velocity_estimate_m_per_s = 0.0;  // eq. 4.5
  ForkMotion prediction;                   // at k + (T_ad + T_cd)/T_s (eqs. 4.2–4.4); NaN when not reported
  // The position each transport feedback gives the PID: y1 (the thesis prediction with
  // prediction_for_feedback), y1 with the Smith correction, the Kalman prediction; a predictor no
  // state uses is not built and gives y1.
  double measured_feedback_m = 0.0;
  double smith_position_m = 0.0;
  double kalman_position_m = 0.0;
  double detent_estimate_N = 0.0;
  double friction_estimate_N = 0.0;
  double drag_estimate_N_m = 0.0;

  /// Returns the position the transport PID feeds back with `feedback`.
  double FeedbackPosition(TransportFeedback feedback) const {
    switch (feedback) {
      case TransportFeedback::kSmith: return smith_position_m;
      case TransportFeedback::kKalman: return kalman_position_m;
      case TransportFeedback::kMeasured: break;
    }
    return measured_feedback_m;
  }
};

/// The observer, built from the nominal plant (its beliefs) and the controller parameters.
class Observer {
 public:
  /// Builds the prediction model and fits the drag model (allocates; Step does not).
  Observer(const PlantParams& nominal, const ControllerParams& params);

  /// Returns the estimates for measurements `y1_m`, `y2_rad_per_s` at oil temperature `temperature_C`.
  ObserverOutputs Estimate(double y1_m, double y2_rad_per_s, double temperature_C);
  /// Stores this sample's pressure requests and controller force (after the pressure calculation);
  /// the Smith predictor's model is driven by the force only while `controller_switch` is transport;
  /// the Kalman predictor's force bias (the blocking ring's reaction) is cleared when the
  /// synchronization controller hands over.
  void Record(double p1_req_Pa, double p2_req_Pa, double controller_force_N, ControllerSwitch controller_switch);
  /// Forgets the stored requests and measurements; keeps the fitted drag model (no allocation).
  void Reset();
  /// Sets whether Estimate computes the thesis prediction (eqs. 4.2–4.5) where no estimate uses it,
  /// for the diagnostics (the trace's position_prediction_m); on from construction. Off, such a
  /// sample's `prediction` is NaN.
  void ReportPrediction(bool on) { report_prediction_ = on; }

  /// Number of stored requests the prediction iterates over: T_cd/T_s + round(T_ad/T_s).
  int horizon_samples() const { return static_cast<int>(requests_.capacity()); }
  const DragModel& drag_model() const { return drag_; }
  const ForkModel& fork_model() const { return model_; }

 private:
  ControllerParams params_;
  ForkModel model_;
  DragModel drag_;
  RingBuffer<PressureRequest> requests_;
  std::optional<SmithPredictor> smith_;    // some state feeds back smith
  std::optional<KalmanPredictor> kalman_;  // some state feeds back kalman
  ControllerSwitch last_switch_ = ControllerSwitch::kNone;
  double last_y1_ = 0.0;
  bool has_last_y1_ = false;
  double last_controller_force_N_ = 0.0;
  bool prediction_used_ = false;  // the feedback or the detent estimation reads the thesis prediction
  bool report_prediction_ = true;
  // k(τ), m(τ) of eq. 4.6 at the last oil temperature seen (the quartics change only with it).
  double drag_temperature_C_ = std::numeric_limits<double>::quiet_NaN();
  double drag_k_N_m_s_ = 0.0;
  double drag_m_N_m_ = 0.0;
};

}  // namespace dctsync::sim
