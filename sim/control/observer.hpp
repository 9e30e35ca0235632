#pragma once
// Observer block (section 4.2): fork velocity/position prediction (eqs. 4.2–4.5), detent and
// static/Coulomb friction estimation (4.2.2, eq. 2.3), input-shaft drag estimation (4.2.3).

#include <limits>
#include <optional>

#include "sim/control/drag_estimation.hpp"
#include "sim/control/ring_buffer.hpp"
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

/// Fork position and velocity.
struct ForkMotion {
  double position_m = 0.0;
  double velocity_m_per_s = 0.0;
};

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
  ForkMotion prediction;                   // at k + (T_ad + T_cd)/T_s
  double feedback_position_m = 0.0;        // y1, or the prediction if prediction_for_feedback
  double detent_estimate_N = 0.0;
  double friction_estimate_N = 0.0;
  double drag_estimate_N_m = 0.0;
};

/// The observer, built from the nominal plant (its beliefs) and the controller parameters.
class Observer {
 public:
  /// Builds the prediction model and fits the drag model (allocates; Step does not).
  Observer(const PlantParams& nominal, const ControllerParams& params);

  /// Returns the estimates for measurements `y1_m`, `y2_rad_per_s` at oil temperature `temperature_C`.
  ObserverOutputs Estimate(double y1_m, double y2_rad_per_s, double temperature_C);
  /// Stores this sample's pressure requests and controller force (after the pressure calculation).
  void Record(double p1_req_Pa, double p2_req_Pa, double controller_force_N);
  /// Forgets the stored requests and measurements; keeps the fitted drag model (no allocation).
  void Reset();

  /// Number of stored requests the prediction iterates over: T_cd/T_s + round(T_ad/T_s).
  int horizon_samples() const { return static_cast<int>(requests_.capacity()); }
  const DragModel& drag_model() const { return drag_; }
  const ForkModel& fork_model() const { return model_; }

 private:
  ControllerParams params_;
  ForkModel model_;
  DragModel drag_;
  RingBuffer<PressureRequest> requests_;
  double last_y1_ = 0.0;
  bool has_last_y1_ = false;
  double last_controller_force_N_ = 0.0;
  // k(τ), m(τ) of eq. 4.6 at the last oil temperature seen (the quartics change only with it).
  double drag_temperature_C_ = std::numeric_limits<double>::quiet_NaN();
  double drag_k_N_m_s_ = 0.0;
  double drag_m_N_m_ = 0.0;
};

}  // namespace dctsync::sim
