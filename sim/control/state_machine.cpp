#include "sim/control/state_machine.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim {

StateMachineGeometry MakeStateMachineGeometry(const PlantParams& nominal) {
  StateMachineGeometry g;
  g.sync_position_m = nominal.sleeve.sync_position_m;
  g.end_stop_m = nominal.sleeve.end_stop_m;
  g.gear_ratio_positive = nominal.shafts.gear_ratio_positive;
  g.gear_ratio_negative = nominal.shafts.gear_ratio_negative;
  return g;
}

StateMachine::StateMachine(const StateMachineGeometry& geometry, const ControllerParams& params,
                           const PlantParams& nominal)
    : geo_(geometry), sm_(params.state_machine), ts_(params.sample_time_s) {
  const IntegratingApproximation model = TransportIntegratingModel(nominal, params);
  const bool derive = params.transport.derive_from_model;
  before_sync_ = StateGains(params.transport.before_sync, model, derive);
  after_sync_ = StateGains(params.transport.after_sync, model, derive);
  engaging_ = StateGains(params.transport.engaging, model, derive);
  disengaging_ = StateGains(params.transport.disengaging, model, derive);
  // The synchronization PID acts on |slip| (N per rad/s): its gains are always given directly.
  sync_pid_ = StateGains(params.sync.pid, model, false);
  delay_before_sync_ = params.transport.before_sync.integral_delay_s;
  delay_after_sync_ = params.transport.after_sync.integral_delay_s;
  delay_engaging_ = params.transport.engaging.integral_delay_s;
  delay_disengaging_ = params.transport.disengaging.integral_delay_s;
  delay_sync_ = params.sync.pid.integral_delay_s;
  feedback_before_sync_ = params.transport.FeedbackOf(&FeedbackByState::before_sync);
  feedback_after_sync_ = params.transport.FeedbackOf(&FeedbackByState::after_sync);
  feedback_engaging_ = params.transport.FeedbackOf(&FeedbackByState::engaging);
  feedback_disengaging_ = params.transport.FeedbackOf(&FeedbackByState::disengaging);
  sync_pid_mode_ = params.sync.mode == SyncMode::kPid;
  settle_samples_ = std::max(1, static_cast<int>(std::ceil(sm_.settle_time_s / ts_ - 1e-9)));
}

void StateMachine::Reset() {
  state_ = ControlState::kNeutral;
  actual_gear_ = Gear::kNeutral;
  samples_in_state_ = 0;
  settle_count_ = 0;
  reference_m_ = 0.0;
  entered_ = false;
}

double StateMachine::RatioOf(int direction) const {
  return direction > 0 ? geo_.gear_ratio_positive : geo_.gear_ratio_negative;
}

double StateMachine::Target() const {
  const int d = GearDirection(actual_gear_);
  switch (StatePhase(state_)) {
    case 1: return d * (geo_.sync_position_m + sm_.before_sync_reference_offset_m);
    case 2: return d * geo_.sync_position_m;
    case 3: return d * sm_.dogging_start_m;
    case 4: return d * geo_.end_stop_m;
    case 5: return d * geo_.end_stop_m;
    default: return 0.0;  // 0 and 10
  }
}

void StateMachine::Enter(ControlState next, double position_m) {
  state_ = next;
  samples_in_state_ = 0;
  settle_count_ = 0;
  entered_ = true;
  // Ramps (±4, 10) start from where the fork is, so the reference never pulls it back.
  if (StatePhase(next) == 4 || next == ControlState::kDisengaging) reference_m_ = position_m;
}

StateMachineOutputs StateMachine::Step(const StateMachineInputs& in) {
  StateMachineOutputs out;
  const double y1 = in.position_m;

  // HandleCounter() of the states ±1, ±3, ±4, 10: settled within the band of the target.
  const int phase_before = StatePhase(state_);
  const bool counting = phase_before == 1 || phase_before == 3 || phase_before == 4 || phase_before == 10;
  if (counting && std::abs(y1 - Target()) <= sm_.settle_band_m)
    ++settle_count_;
  else
    settle_count_ = 0;
  const bool state_shift = counting && settle_count_ >= settle_samples_;

  auto slip_now = [&](double& rot_ref) {
    const int d = actual_gear_ != Gear::kNeutral ? GearDirection(actual_gear_) : GearDirection(in.gear_request);
    rot_ref = d == 0 ? in.input_speed_rad_per_s : RatioOf(d) * in.output_speed_rad_per_s;
    return in.input_speed_rad_per_s - rot_ref;
  };
  double rot_ref = 0.0;
  const double slip = slip_now(rot_ref);

  // Transitions of fig. C.1 (at most one per sample).
  const ControlState before = state_;
  const int d = GearDirection(actual_gear_);
  const int phase = StatePhase(state_);
  if (phase >= 1 && phase <= 4 && in.gear_request != actual_gear_) {
    Enter(ControlState::kDisengaging, y1);
  } else {
    switch (phase) {
      case 0:
        if (in.gear_request != Gear::kNeutral) {
          actual_gear_ = in.gear_request;
          Enter(DirectionalState(1, GearDirection(actual_gear_)), y1);
        }
        break;
      case 1:
        if (d * y1 >= geo_.sync_position_m + sm_.sync_entry_offset_m || state_shift) Enter(DirectionalState(2, d), y1);
        break;
      case 2:
        if (std::abs(slip) < sm_.sync_done_slip_rad_per_s) Enter(DirectionalState(3, d), y1);
        break;
      case 3:
        if (state_shift || d * y1 > sm_.dogging_start_m + sm_.engage_transition_offset_m)
          Enter(DirectionalState(4, d), y1);
        break;
      case 4:
        if (state_shift) Enter(ControlState::kEngaged, y1);
        break;
      case 5:
        if (in.gear_request != actual_gear_) Enter(ControlState::kDisengaging, y1);
        break;
      case 10:
        if (state_shift) {
          actual_gear_ = Gear::kNeutral;
          Enter(ControlState::kNeutral, y1);
        }
        break;
      default: break;
    }
  }
  out.transition = state_ != before;
  out.state = state_;
  out.actual_gear = actual_gear_;
  out.direction = GearDirection(actual_gear_);
  out.slip_rad_per_s = slip_now(rot_ref);
  out.rot_speed_reference_rad_per_s = rot_ref;
  out.state_shift = state_shift;

  // CalcPositionReference(): step, or ramp in ±4 and 10.
  const double target = Target();
  const int now = StatePhase(state_);
  if (now == 4 || now == 10) {
    const double step = (now == 4 ? sm_.ramp_rate_m_per_s : sm_.disengaging_ramp_rate_m_per_s) * ts_;
    reference_m_ = reference_m_ < target ? std::min(reference_m_ + step, target) : std::max(reference_m_ - step, target);
  } else {
    reference_m_ = target;
  }
  out.position_reference_m = reference_m_;
  out.target_position_m = target;

  // CalcBackPressure().
  if (now == 0 || now == 5)
    out.back_pressure_Pa = 0.0;
  else if (now == 2 && in.saturated_at_nominal_back_pressure)
    out.back_pressure_Pa = 0.0;
  else
    out.back_pressure_Pa = sm_.back_pressure_Pa;

  // Controller switch and CalcControlParams().
  double delay = 0.0;
  auto transport = [&](const PidGains& gains, double integral_delay_s, TransportFeedback feedback) {
    out.controller_switch = ControllerSwitch::kTransport;
    out.gains = gains;
    out.feedback = feedback;
    delay = integral_delay_s;
  };
  switch (now) {
    case 0:
    case 5: out.controller_switch = ControllerSwitch::kNone; break;
    case 2:
      out.controller_switch = ControllerSwitch::kSynchronization;
      out.gains = sync_pid_;
      delay = delay_sync_;
      break;
    case 1: transport(before_sync_, delay_before_sync_, feedback_before_sync_); break;
    case 3: transport(after_sync_, delay_after_sync_, feedback_after_sync_); break;
    case 4: transport(engaging_, delay_engaging_, feedback_engaging_); break;
    case 10: transport(disengaging_, delay_disengaging_, feedback_disengaging_); break;
    default: break;
  }
  out.transport_enable = out.controller_switch == ControllerSwitch::kTransport;
  out.sync_first_sample = now == 2 && samples_in_state_ == 0;
  out.time_in_state_s = samples_in_state_ * ts_;
  const bool uses_pid = out.transport_enable || (now == 2 && sync_pid_mode_);
  out.integral_enabled = uses_pid && out.time_in_state_s >= delay - 1e-12;
  ++samples_in_state_;
  return out;
}

}  // namespace dctsync::sim
