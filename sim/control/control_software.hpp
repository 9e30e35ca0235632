#pragma once
// The control software of fig. 4.1: state machine -> observer -> controller -> pressure calculation.

#include "sim/control/control_types.hpp"
#include "sim/control/controller.hpp"
#include "sim/control/observer.hpp"
#include "sim/control/pressure_calculation.hpp"
#include "sim/control/state_machine.hpp"
#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Fixed-step control software: Step(inputs) -> outputs at its sample time T_s.
///
/// Built from the nominal plant (the controller's beliefs) and the controller parameters; it sees
/// only y1, y2, y3, the gear request and the oil temperature. All storage (the request history of
/// the prediction, the fitted drag model) is allocated at construction; Step does not allocate.
class ControlSoftware {
 public:
  /// Builds the four blocks; throws config::InputError when the parameters are inconsistent with
  /// the nominal plant (CheckAgainstPlant), std::invalid_argument for a non-positive model.
  /// `oil_temperature_C` is the temperature at start (oil_temperature_C()); the drag estimate of
  /// each Step uses the temperature in its ControlInputs, as the real controller reads it.
  ControlSoftware(const PlantParams& nominal, const ControllerParams& params, double oil_temperature_C);

  /// Computes one sample: the pressure requests for lines 1 and 2 and the diagnostics.
  ControlOutputs Step(const ControlInputs& in);
  /// Returns to the initial state (neutral, empty histories).
  void Reset();
  /// Sets whether the thesis prediction is computed for position_prediction_m where the control
  /// does not use it (Observer::ReportPrediction); on from construction.
  void ReportPrediction(bool on) { observer_.ReportPrediction(on); }

  double sample_time_s() const { return params_.sample_time_s; }
  double oil_temperature_C() const { return oil_temperature_C_; }
  /// Returns the parameters in use, transport gains filled in when derived from the model.
  const ControllerParams& params() const { return params_; }
  const Observer& observer() const { return observer_; }
  const ControllerBlock& controller() const { return controller_; }

 private:
  ControllerParams params_;
  double oil_temperature_C_;
  StateMachine state_machine_;
  Observer observer_;
  ControllerBlock controller_;
  PressureSettings pressure_;
  bool saturated_at_nominal_ = false;
};

}  // namespace dctsync::sim
