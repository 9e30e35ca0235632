// State machine (section 4.1, appendix C): transitions, references, back pressure, PID parameters.
#include <gtest/gtest.h>

#include <vector>

#include "sim/control/state_machine.hpp"

namespace dctsync::sim {
namespace {

constexpr double kTs = 3.125e-3;

// The scripted positions below are chosen for a 0.2 mm settle band, independent of the default.
ControllerParams ScriptParams() {
  ControllerParams p;
  p.state_machine.settle_band_m = 0.2e-3;
  return p;
}

struct Rig {
  PlantParams plant;
  ControllerParams params = ScriptParams();
  StateMachine sm{MakeStateMachineGeometry(plant), params, plant};
  // Positive gear ratio 2, negative 0.75, ω_o = 100 rad/s: RotSpeedReference 200 / 75 rad/s.
  StateMachineOutputs Step(double y1_m, double slip_rad_per_s, Gear request, bool saturated = false) {
    StateMachineInputs in;
    in.position_m = y1_m;
    in.output_speed_rad_per_s = 100.0;
    const Gear side = sm.state() == ControlState::kNeutral ? request
                      : StateDirection(sm.state()) < 0 ? Gear::kNegative
                                                       : Gear::kPositive;
    const double ratio = side == Gear::kNegative ? 0.75 : 2.0;
    in.input_speed_rad_per_s = ratio * 100.0 + slip_rad_per_s;
    in.gear_request = request;
    in.saturated_at_nominal_back_pressure = saturated;
    return sm.Step(in);
  }
};

// Scripted (y1, slip) trajectory through a whole engagement of the positive gear, a change of
// request, disengagement and the start of the negative gear.
TEST(StateMachine, TransitionSequenceForScriptedTrajectory) {
  Rig r;
  const int settle = 4;  // ceil(10 ms / 3.125 ms)
  StateMachineOutputs o = r.Step(0.0, 300.0, Gear::kNeutral);
  EXPECT_EQ(o.state, ControlState::kNeutral);
  EXPECT_EQ(o.controller_switch, ControllerSwitch::kNone);
  EXPECT_EQ(o.back_pressure_Pa, 0.0);

  // 0 -> 1 on the request; reference stepped to l_synch + 0.5 mm.
  o = r.Step(0.0, 300.0, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kBeforeSyncPositive);
  EXPECT_TRUE(o.transition);
  EXPECT_NEAR(o.position_reference_m, 3.5e-3, 1e-15);
  EXPECT_EQ(o.controller_switch, ControllerSwitch::kTransport);
  EXPECT_EQ(o.back_pressure_Pa, 2.0e5);
  EXPECT_NEAR(o.slip_rad_per_s, 300.0, 1e-9);
  EXPECT_NEAR(o.rot_speed_reference_rad_per_s, 200.0, 1e-12);

  // Fork moving: stays in 1 below l_synch; integral part off until 50 ms after the transition.
  for (int k = 1; k <= 20; ++k) {
    o = r.Step(0.1e-3 * k, 290.0, Gear::kPositive);
    ASSERT_EQ(o.state, ControlState::kBeforeSyncPositive) << k;
    EXPECT_EQ(o.integral_enabled, k * kTs >= 0.05 - 1e-12) << k;
  }
  // 1 -> 2 when the fork reaches l_synch = 3 mm.
  o = r.Step(2.99e-3, 280.0, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kBeforeSyncPositive);
  o = r.Step(3.0e-3, 280.0, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kSyncPositive);
  EXPECT_TRUE(o.sync_first_sample);
  EXPECT_EQ(o.controller_switch, ControllerSwitch::kSynchronization);
  EXPECT_FALSE(o.transport_enable);

  // In 2: back pressure dropped while the active line saturates, restored afterwards.
  o = r.Step(3.3e-3, 200.0, Gear::kPositive, false);
  EXPECT_FALSE(o.sync_first_sample);
  EXPECT_EQ(o.back_pressure_Pa, 2.0e5);
  o = r.Step(3.3e-3, 150.0, Gear::kPositive, true);
  EXPECT_EQ(o.back_pressure_Pa, 0.0);
  o = r.Step(3.3e-3, 100.0, Gear::kPositive, false);
  EXPECT_EQ(o.back_pressure_Pa, 2.0e5);
  o = r.Step(3.3e-3, 2.5, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kSyncPositive);  // |slip| >= dω = 2 rad/s
  // 2 -> 3 when |slip| < dω; reference l_dogg,start = 3.5 mm.
  o = r.Step(3.3e-3, -1.9, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kAfterSyncPositive);
  EXPECT_NEAR(o.position_reference_m, 3.5e-3, 1e-15);
  EXPECT_EQ(o.controller_switch, ControllerSwitch::kTransport);
  EXPECT_FALSE(o.integral_enabled);

  // 3 -> 4 by StateShift: `settle` samples within 0.2 mm of 3.5 mm; a sample outside restarts it.
  r.Step(3.45e-3, 0.0, Gear::kPositive);
  r.Step(3.55e-3, 0.0, Gear::kPositive);
  o = r.Step(3.0e-3, 0.0, Gear::kPositive);  // outside the band: counter cleared
  for (int k = 0; k < settle - 1; ++k) {
    o = r.Step(3.5e-3, 0.0, Gear::kPositive);
    ASSERT_EQ(o.state, ControlState::kAfterSyncPositive) << k;
    EXPECT_FALSE(o.state_shift);
  }
  o = r.Step(3.5e-3, 0.0, Gear::kPositive);
  EXPECT_TRUE(o.state_shift);
  EXPECT_EQ(o.state, ControlState::kEngagingPositive);
  // Ramp from y1 at entry at 0.1 mm/ms: 0.3125 mm per sample.
  EXPECT_NEAR(o.position_reference_m, 3.5e-3 + 0.1 * kTs, 1e-12);
  o = r.Step(3.6e-3, 0.0, Gear::kPositive);
  EXPECT_NEAR(o.position_reference_m, 3.5e-3 + 2 * 0.1 * kTs, 1e-12);
  // The ramp ends at the end stop, 8 mm, after (8 − 3.5)/0.3125e-3 = 14.4 samples.
  for (int k = 0; k < 20; ++k) o = r.Step(4.0e-3, 0.0, Gear::kPositive);
  EXPECT_NEAR(o.position_reference_m, 8.0e-3, 1e-15);
  EXPECT_EQ(o.state, ControlState::kEngagingPositive);
  // 4 -> 5 by StateShift at the end stop.
  for (int k = 0; k < settle; ++k) o = r.Step(7.9e-3, 0.0, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kEngaged);
  EXPECT_EQ(o.controller_switch, ControllerSwitch::kNone);
  EXPECT_EQ(o.back_pressure_Pa, 0.0);
  o = r.Step(7.9e-3, 0.0, Gear::kPositive);
  EXPECT_EQ(o.state, ControlState::kEngaged);

  // 5 -> 10 when the request changes; disengaging on the positive side (ActualGearRequest).
  o = r.Step(7.9e-3, 0.0, Gear::kNegative);
  EXPECT_EQ(o.state, ControlState::kDisengaging);
  EXPECT_EQ(o.actual_gear, Gear::kPositive);
  EXPECT_EQ(o.direction, 1);
  EXPECT_NEAR(o.position_reference_m, 7.9e-3 - 0.1 * kTs, 1e-12);
  for (int k = 0; k < 40; ++k) o = r.Step(4.0e-3, 0.0, Gear::kNegative);
  EXPECT_EQ(o.position_reference_m, 0.0);
  EXPECT_EQ(o.state, ControlState::kDisengaging);
  // 10 -> 0 when settled at neutral, then 0 -> −1 for the pending negative request.
  for (int k = 0; k < settle; ++k) o = r.Step(0.05e-3, 0.0, Gear::kNegative);
  EXPECT_EQ(o.state, ControlState::kNeutral);
  EXPECT_EQ(o.actual_gear, Gear::kNeutral);
  o = r.Step(0.0, 125.0, Gear::kNegative);
  EXPECT_EQ(o.state, ControlState::kBeforeSyncNegative);
  EXPECT_NEAR(o.position_reference_m, -3.5e-3, 1e-15);
  EXPECT_NEAR(o.slip_rad_per_s, 125.0, 1e-9);
  EXPECT_NEAR(o.rot_speed_reference_rad_per_s, 75.0, 1e-12);
}

// Engaging (±4) and Disengaging (10) ramp at their own rates.
TEST(StateMachine, EngagingAndDisengagingRampAtTheirOwnRates) {
  Rig r;
  r.params.state_machine.ramp_rate_m_per_s = 0.05;
  r.params.state_machine.disengaging_ramp_rate_m_per_s = 0.2;
  r.sm = StateMachine(MakeStateMachineGeometry(r.plant), r.params, r.plant);
  r.Step(0.0, 300.0, Gear::kPositive);     // -> 1
  r.Step(3.0e-3, 300.0, Gear::kPositive);  // -> 2
  r.Step(3.2e-3, 0.0, Gear::kPositive);    // -> 3
  StateMachineOutputs o = r.Step(4.1e-3, 0.0, Gear::kPositive);  // passed l_dogg,start + 0.5 mm -> 4
  ASSERT_EQ(o.state, ControlState::kEngagingPositive);
  EXPECT_NEAR(o.position_reference_m, 4.1e-3 + 0.05 * kTs, 1e-12);
  o = r.Step(4.2e-3, 0.0, Gear::kNegative);  // -> 10, from y1 = 4.2 mm
  ASSERT_EQ(o.state, ControlState::kDisengaging);
  EXPECT_NEAR(o.position_reference_m, 4.2e-3 - 0.2 * kTs, 1e-12);
  o = r.Step(4.0e-3, 0.0, Gear::kNegative);
  EXPECT_NEAR(o.position_reference_m, 4.2e-3 - 2 * 0.2 * kTs, 1e-12);
}

// Fig. C.1: a change of request before engagement jumps to Disengaging from any of ±1 … ±4.
TEST(StateMachine, RequestChangeBeforeEngagementDisengages) {
  for (int phase = 1; phase <= 4; ++phase) {
    Rig r;
    r.Step(0.0, 300.0, Gear::kNegative);  // -> −1
    if (phase >= 2) r.Step(-3.0e-3, 300.0, Gear::kNegative);  // -> −2
    if (phase >= 3) r.Step(-3.2e-3, 0.0, Gear::kNegative);    // -> −3
    if (phase >= 4) r.Step(-4.1e-3, 0.0, Gear::kNegative);    // passed l_dogg,start + 0.5 mm -> −4
    ASSERT_EQ(r.sm.state(), DirectionalState(phase, -1)) << phase;
    const StateMachineOutputs o = r.Step(-3.2e-3, 0.0, Gear::kPositive);
    EXPECT_EQ(o.state, ControlState::kDisengaging) << phase;
    EXPECT_EQ(o.actual_gear, Gear::kNegative);
    EXPECT_EQ(o.direction, -1);
    EXPECT_GT(o.position_reference_m, -3.2e-3);  // ramping back towards neutral
  }
}

// Per-state PID parameters: K = 0.3·K̃ except 0.05·K̃ in Engaging (section 5).
TEST(StateMachine, GainsPerState) {
  Rig r;
  const double k_tilde = 1.2 * 300.0 / 9.625e-3;
  StateMachineOutputs o = r.Step(0.0, 300.0, Gear::kPositive);
  EXPECT_NEAR(o.gains.K_N_per_m, 0.3 * k_tilde, 1e-6);
  EXPECT_NEAR(o.gains.Ki_per_s, 1.0 / (2 * 9.625e-3), 1e-9);
  r.Step(3.0e-3, 300.0, Gear::kPositive);
  r.Step(3.0e-3, 0.0, Gear::kPositive);
  o = r.Step(4.1e-3, 0.0, Gear::kPositive);
  ASSERT_EQ(o.state, ControlState::kEngagingPositive);
  EXPECT_NEAR(o.gains.K_N_per_m, 0.05 * k_tilde, 1e-6);
}

}  // namespace
}  // namespace dctsync::sim
