#include "sim/control/control_software.hpp"

#include "sim/control/transport_gains.hpp"

namespace dctsync::sim {

namespace {
const ControllerParams& Checked(const ControllerParams& params, const PlantParams& nominal) {
  CheckAgainstPlant(params, nominal);
  return params;
}
}  // namespace

ControlSoftware::ControlSoftware(const PlantParams& nominal, const ControllerParams& params, double oil_temperature_C)
    : params_(WithDerivedTransportGains(Checked(params, nominal), nominal)),
      oil_temperature_C_(oil_temperature_C),
      state_machine_(MakeStateMachineGeometry(nominal), params_, nominal),
      observer_(nominal, params_),
      controller_(params_, nominal),
      pressure_(MakePressureSettings(nominal, params_.observer.drag_compensation)) {}

void ControlSoftware::Reset() {
  state_machine_.Reset();
  observer_.Reset();
  controller_.Reset();
  saturated_at_nominal_ = false;
}

ControlOutputs ControlSoftware::Step(const ControlInputs& in) {
  ControlOutputs out;
  const double temperature = in.oil_temperature_C;
  const ObserverOutputs obs = observer_.Estimate(in.y1_m, in.y2_rad_per_s, temperature);

  StateMachineInputs smi;
  smi.position_m = in.y1_m;  // table 4.2: the state machine sees y1
  smi.input_speed_rad_per_s = in.y2_rad_per_s;
  smi.output_speed_rad_per_s = in.y3_rad_per_s;
  smi.gear_request = in.gear_request;
  smi.saturated_at_nominal_back_pressure = saturated_at_nominal_;
  const StateMachineOutputs sm = state_machine_.Step(smi);

  const double feedback_m = obs.FeedbackPosition(sm.feedback);
  const double u = controller_.Step(sm, feedback_m, in.y2_rad_per_s);

  PressureInputs pin;
  pin.controller_force_N = u;
  pin.controller_switch = sm.controller_switch;
  pin.state = sm.state;
  pin.direction = sm.direction;
  pin.back_pressure_Pa = sm.back_pressure_Pa;
  pin.nominal_back_pressure_Pa = params_.state_machine.back_pressure_Pa;
  pin.detent_estimate_N = obs.detent_estimate_N;
  pin.friction_estimate_N = obs.friction_estimate_N;
  pin.drag_estimate_N_m = obs.drag_estimate_N_m;
  pin.slip_rad_per_s = sm.slip_rad_per_s;
  const PressureOutputs pr = CalculatePressures(pressure_, pin);

  observer_.Record(pr.p1_req_Pa, pr.p2_req_Pa, u, sm.controller_switch);
  saturated_at_nominal_ = sm.controller_switch != ControllerSwitch::kNone && pr.saturated_at_nominal_back_pressure;

  out.p1_req_Pa = pr.p1_req_Pa;
  out.p2_req_Pa = pr.p2_req_Pa;
  out.state = sm.state;
  out.actual_gear = sm.actual_gear;
  out.controller_switch = sm.controller_switch;
  out.position_reference_m = sm.position_reference_m;
  out.rot_speed_reference_rad_per_s = sm.rot_speed_reference_rad_per_s;
  out.slip_rad_per_s = sm.slip_rad_per_s;
  out.controller_force_N = u;
  out.position_feedback_m = feedback_m;
  out.position_prediction_m = obs.prediction.position_m;
  out.velocity_estimate_m_per_s = obs.velocity_estimate_m_per_s;
  out.detent_estimate_N = obs.detent_estimate_N;
  out.friction_estimate_N = obs.friction_estimate_N;
  out.drag_estimate_N_m = obs.drag_estimate_N_m;
  out.drag_compensation_N = pr.drag_compensation_N;
  out.force_request_N = pr.force_request_N;
  out.active_line = pr.active_line;
  out.back_pressure_Pa = sm.back_pressure_Pa;
  out.active_line_saturated = pr.active_line_saturated;
  out.state_shift = sm.state_shift;
  out.integral_enabled = sm.integral_enabled;
  return out;
}

}  // namespace dctsync::sim
