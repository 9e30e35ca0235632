#include "sim/control/controller.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim {

ControllerBlock::ControllerBlock(const ControllerParams& params, const PlantParams& nominal)
    : transport_(params.sample_time_s),
      sync_pid_(params.sample_time_s),
      manual_(MakeManualSyncSettings(params, nominal)),
      pid_mode_(params.sync.mode == SyncMode::kPid) {}

void ControllerBlock::Reset() {
  transport_.Reset();
  sync_pid_.Reset();
  manual_ = ManualSyncController(manual_.settings());
  transport_was_enabled_ = false;
  last_u_ = 0.0;
}

double ControllerBlock::Step(const StateMachineOutputs& sm, double position_m, double input_speed) {
  double u = 0.0;
  if (!sm.transport_enable) transport_was_enabled_ = false;
  switch (sm.controller_switch) {
    case ControllerSwitch::kNone:
      transport_.Reset();
      sync_pid_.Reset();
      break;
    case ControllerSwitch::kTransport:
      if (!transport_was_enabled_) transport_.Reset();  // ControllerTenable rising
      transport_was_enabled_ = true;
      u = transport_.Step(sm.position_reference_m - position_m, sm.gains, sm.integral_enabled);
      break;
    case ControllerSwitch::kSynchronization: {
      transport_.Reset();
      const int d = sm.direction >= 0 ? 1 : -1;
      if (pid_mode_) {
        if (sm.sync_first_sample) sync_pid_.Reset();
        const ManualSyncSettings& s = manual_.settings();
        const double f_max = d > 0 ? s.f_max_positive_N : s.f_max_negative_N;
        const double magnitude = sync_pid_.Step(std::abs(sm.slip_rad_per_s), sm.gains, sm.integral_enabled);
        u = d * std::clamp(magnitude, 0.0, f_max);
      } else {
        ManualSyncInputs in;
        in.first_sample = sm.sync_first_sample;
        in.direction = d;
        in.start_force_N = d * last_u_;
        in.input_speed_rad_per_s = input_speed;
        in.rot_speed_reference_rad_per_s = sm.rot_speed_reference_rad_per_s;
        u = d * manual_.Step(in);
      }
      break;
    }
  }
  last_u_ = u;
  return u;
}

}  // namespace dctsync::sim
