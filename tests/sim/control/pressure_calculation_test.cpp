// Pressure calculation (section 4.4): eqs. 4.15–4.17, line switching, clamping, saturation.
#include <gtest/gtest.h>

#include "sim/control/pressure_calculation.hpp"

namespace dctsync::sim {
namespace {

PressureSettings Simple() {
  PressureSettings s;
  s.area_1_m2 = 3.0e-4;
  s.area_2_m2 = 2.0e-4;
  s.max_pressure_Pa = 15.0e5;
  s.force_per_torque_per_m = 4.0;
  return s;
}

PressureInputs Transport(double u, int direction) {
  PressureInputs in;
  in.controller_force_N = u;
  in.controller_switch = ControllerSwitch::kTransport;
  in.state = direction > 0 ? ControlState::kBeforeSyncPositive : ControlState::kBeforeSyncNegative;
  in.direction = direction;
  in.back_pressure_Pa = 2.0e5;
  in.nominal_back_pressure_Pa = 2.0e5;
  return in;
}

// Eq. 4.17 by hand with A_1 = 3e-4, A_2 = 2e-4 m², BackPressure = 2e5 Pa:
//   line 1 active, F = 100 N:  p1 = (100 + 2e-4·2e5)/3e-4 = 140/3e-4 = 466 666.7 Pa, p2 = 2e5
//   line 2 active, F = −100 N: p2 = (100 + 3e-4·2e5)/2e-4 = 160/2e-4 = 8e5 Pa,       p1 = 2e5
TEST(PressureCalculation, Equation417BothActiveLines) {
  const PressureSettings s = Simple();
  PressureOutputs o = CalculatePressures(s, Transport(100.0, +1));
  EXPECT_EQ(o.active_line, 1);
  EXPECT_NEAR(o.p1_req_Pa, 140.0 / 3.0e-4, 1e-6);
  EXPECT_NEAR(o.p2_req_Pa, 2.0e5, 1e-9);
  o = CalculatePressures(s, Transport(-100.0, -1));
  EXPECT_EQ(o.active_line, 2);
  EXPECT_NEAR(o.p2_req_Pa, 8.0e5, 1e-6);
  EXPECT_NEAR(o.p1_req_Pa, 2.0e5, 1e-9);
  // The force the pistons produce is F_req (eq. 2.2): A_1 p1 − A_2 p2.
  EXPECT_NEAR(s.area_1_m2 * o.p1_req_Pa - s.area_2_m2 * o.p2_req_Pa, -100.0, 1e-9);
}

// Line 1 preferred (positive gear) but F = −100 N: p1 = (−100 + 40)/3e-4 < 0, so line 2 becomes
// active: p2 = (100 + 60)/2e-4 = 8e5 Pa, p1 = BackPressure. Likewise line 2 preferred, F = +100 N:
// p2 = (−100 + 60)/2e-4 < 0, so line 1: p1 = 140/3e-4.
TEST(PressureCalculation, SwitchesActiveLineBelowZero) {
  const PressureSettings s = Simple();
  PressureOutputs o = CalculatePressures(s, Transport(-100.0, +1));
  EXPECT_EQ(o.active_line, 2);
  EXPECT_NEAR(o.p2_req_Pa, 8.0e5, 1e-6);
  EXPECT_NEAR(o.p1_req_Pa, 2.0e5, 1e-9);
  o = CalculatePressures(s, Transport(+100.0, -1));
  EXPECT_EQ(o.active_line, 1);
  EXPECT_NEAR(o.p1_req_Pa, 140.0 / 3.0e-4, 1e-6);
  // Just above the switching force the preferred line stays active: F = −39 N > −A_2·BP = −40 N.
  o = CalculatePressures(s, Transport(-39.0, +1));
  EXPECT_EQ(o.active_line, 1);
  EXPECT_NEAR(o.p1_req_Pa, 1.0 / 3.0e-4, 1e-6);
}

TEST(PressureCalculation, ClampsAndReportsSaturation) {
  const PressureSettings s = Simple();
  PressureInputs in = Transport(500.0, +1);  // p1 = 540/3e-4 = 1.8e6 > p_max
  PressureOutputs o = CalculatePressures(s, in);
  EXPECT_TRUE(o.active_line_saturated);
  EXPECT_EQ(o.p1_req_Pa, 15.0e5);
  // With the back pressure dropped to zero, F = 420 N fits (1.4e6 Pa), but with the nominal back
  // pressure it would not (460/3e-4 = 1.533e6 Pa): the state machine keeps it dropped.
  in = Transport(420.0, +1);
  in.back_pressure_Pa = 0.0;
  o = CalculatePressures(s, in);
  EXPECT_FALSE(o.active_line_saturated);
  EXPECT_TRUE(o.saturated_at_nominal_back_pressure);
  EXPECT_NEAR(o.p1_req_Pa, 1.4e6, 1e-6);
  EXPECT_EQ(o.p2_req_Pa, 0.0);
  in.controller_force_N = 300.0;  // 340/3e-4 = 1.133e6 < p_max with the nominal back pressure
  EXPECT_FALSE(CalculatePressures(s, in).saturated_at_nominal_back_pressure);
}

// Eq. 4.15: F_req = u − DetentEstimation − StaticFrictionEstimation − DragCompensation.
TEST(PressureCalculation, Equation415Compensation) {
  PressureInputs in = Transport(100.0, +1);
  in.detent_estimate_N = -30.0;
  in.friction_estimate_N = -5.0;
  const PressureOutputs o = CalculatePressures(Simple(), in);
  EXPECT_NEAR(o.force_request_N, 135.0, 1e-12);
  EXPECT_EQ(o.drag_compensation_N, 0.0);  // not in ±2
}

// Eq. 4.16 with sin θ/(r_m μ) = 4 1/m and DragEstimation = −0.5 N m:
//   state 2,  slip > 0: min(−4·(−0.5)/1, u) = min(2, u)       -> drag helps, less force
//   state 2,  slip < 0: min(−4·(−0.5)/(−1), u) = −2            -> drag hurts, more force
//   state −2, slip > 0: max(4·(−0.5)/1, u) = max(−2, u) = −2   -> u = −100 becomes −98
TEST(PressureCalculation, Equation416DragCompensation) {
  const PressureSettings s = Simple();
  EXPECT_NEAR(DragCompensation(s, ControlState::kSyncPositive, 100.0, -0.5, 50.0), 2.0, 1e-12);
  EXPECT_NEAR(DragCompensation(s, ControlState::kSyncPositive, 1.0, -0.5, 50.0), 1.0, 1e-12);
  EXPECT_NEAR(DragCompensation(s, ControlState::kSyncPositive, 100.0, -0.5, -50.0), -2.0, 1e-12);
  EXPECT_NEAR(DragCompensation(s, ControlState::kSyncNegative, -100.0, -0.5, 50.0), -2.0, 1e-12);
  EXPECT_NEAR(DragCompensation(s, ControlState::kSyncNegative, -1.0, -0.5, 50.0), -1.0, 1e-12);
  EXPECT_EQ(DragCompensation(s, ControlState::kAfterSyncPositive, 100.0, -0.5, 50.0), 0.0);
  PressureInputs in = Transport(100.0, +1);
  in.state = ControlState::kSyncPositive;
  in.controller_switch = ControllerSwitch::kSynchronization;
  in.drag_estimate_N_m = -0.5;
  in.slip_rad_per_s = -50.0;
  EXPECT_NEAR(CalculatePressures(s, in).force_request_N, 102.0, 1e-12);
  PressureSettings off = s;
  off.drag_compensation = false;
  EXPECT_NEAR(CalculatePressures(off, in).force_request_N, 100.0, 1e-12);
}

TEST(PressureCalculation, NoControllerNoPressure) {
  PressureInputs in = Transport(100.0, +1);
  in.controller_switch = ControllerSwitch::kNone;
  in.detent_estimate_N = 20.0;
  const PressureOutputs o = CalculatePressures(Simple(), in);
  EXPECT_EQ(o.p1_req_Pa, 0.0);
  EXPECT_EQ(o.p2_req_Pa, 0.0);
  EXPECT_EQ(o.active_line, 0);
}

}  // namespace
}  // namespace dctsync::sim
