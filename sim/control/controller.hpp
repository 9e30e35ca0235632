#pragma once
// Controller block (section 4.3): transport PID, synchronization controller (manual or PID) and
// the switch of tables 4.4/4.6.

#include "sim/control/manual_sync_controller.hpp"
#include "sim/control/state_machine.hpp"
#include "sim/control/transport_pid.hpp"

namespace dctsync::sim {

/// The controller block; one Step per sample after the state machine.
class ControllerBlock {
 public:
  ControllerBlock(const ControllerParams& params, const PlantParams& nominal);

  /// Returns the requested actuator force u_i in N: 0 (switch 0), the transport PID on
  /// reference − `position_m` (switch 1), or the synchronization controller (switch 2).
  ///
  /// The synchronization interval starts smoothly: the manual controller's ramp starts from the
  /// last transport output if it is larger than f_0, else from f_0 (4.3.2). With sync.mode "pid"
  /// the PID acts on |slip| and its output is clamped to [0, f_max of the side].
  double Step(const StateMachineOutputs& sm, double position_m, double input_speed_rad_per_s);
  void Reset();

  double last_output_N() const { return last_u_; }
  const ManualSyncController& manual() const { return manual_; }

 private:
  TransportPid transport_;
  TransportPid sync_pid_;
  ManualSyncController manual_;
  bool pid_mode_;
  bool transport_was_enabled_ = false;
  double last_u_ = 0.0;
};

}  // namespace dctsync::sim
