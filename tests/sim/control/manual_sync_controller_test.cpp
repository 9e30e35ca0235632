// Manual synchronization controller (section 4.3.2, appendix B).
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "sim/control/manual_sync_controller.hpp"

namespace dctsync::sim {
namespace {

// Section 5 values; T_s = 3.125 ms; T_d = 19.625 ms (T_ad 6.5 + T_cd 3.125 + 10 ms).
ManualSyncSettings Settings() {
  ManualSyncSettings s;
  s.f_0_N = 15.0;
  s.f_ss_N = 75.0;
  s.f_max_positive_N = 300.0;
  s.f_max_negative_N = 225.0;
  s.f_end_N = 35.0;
  s.k_s_lo_N_per_s = 4.0e3;
  s.k_s_hi_N_per_s = 2.0e4;
  s.omega_end_rad_per_s = 5.0;
  s.sample_time_s = 3.125e-3;
  s.delay_s = 19.625e-3;
  s.shaft_gain_rad_per_s2_per_N = 10.0;
  return s;
}

ManualSyncInputs Far(bool first) {  // slip 1000 rad/s: no decrease for a long time
  ManualSyncInputs in;
  in.first_sample = first;
  in.direction = 1;
  in.start_force_N = 0.0;
  in.input_speed_rad_per_s = 1000.0;
  in.rot_speed_reference_rad_per_s = 0.0;
  return in;
}

// Ramp of fig. 4.9: from f_0 = 15 N by T_s k_s,lo = 12.5 N per sample below f_ss, then by
// T_s k_s,hi = 62.5 N per sample, held at f_max = 300 N:
//   27.5, 40, 52.5, 65, 77.5 (F_reqOld = 65 < f_ss), 140, 202.5, 265, 300, 300 …
TEST(ManualSyncController, RampUpSlopes) {
  ManualSyncController c(Settings());
  const double expected[] = {27.5, 40.0, 52.5, 65.0, 77.5, 140.0, 202.5, 265.0, 300.0, 300.0, 300.0};
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(c.Step(Far(k == 0)), expected[k], 1e-9) << "k=" << k;
  EXPECT_FALSE(c.diagnostics().decrease_started);
  EXPECT_EQ(c.diagnostics().counter, 3);  // three samples at f_max
}

// Smooth start: the ramp starts from the last transport output when it exceeds f_0.
TEST(ManualSyncController, StartsFromTransportOutputOrF0) {
  ManualSyncController c(Settings());
  ManualSyncInputs in = Far(true);
  in.start_force_N = 50.0;
  EXPECT_NEAR(c.Step(in), 62.5, 1e-12);
  in.start_force_N = 5.0;  // smaller than f_0: start from f_0
  EXPECT_NEAR(c.Step(in), 27.5, 1e-12);
  in.start_force_N = 80.0;  // above f_ss: high slope at once
  EXPECT_NEAR(c.Step(in), 142.5, 1e-12);
}

// A_- and A_+ of appendix B for the history of the RampUpSlopes test, at the step where
// F_reqOld = f_max and the counter is 2 (T_clock = 6.25 ms), before any decrease:
//   block "held at f_max":    A_- = 300·6.25e-3 = 1.875;  tempT = 19.625e-3 − 6.25e-3 = 13.375e-3
//   block "f_ss..f_max" up:   (300 − 75)/2e4 = 11.25e-3 <= tempT, so the whole ramp:
//                             A_- += (300² − 75²)/(2·2e4) = 2.109375;  tempT = 2.125e-3
//   block "f_0..f_ss" up:     (75 − 15)/4e3 = 15e-3 > tempT, so the top 2.125 ms of that ramp:
//                             A_- += 2.125e-3·(75 − 4e3·2.125e-3/2) = 2.125e-3·70.75 = 0.15034375
//   A_- = 4.13471875 N s
//   A_+ = (300² − 75²)/(2·2e4) + (75² − 35²)/(2·4e3) = 2.109375 + 0.55 = 2.659375 N s
//   OmegaSearched = w_i − 10·(A_- + A_+) = 1000 − 67.9409375
TEST(ManualSyncController, AreasOfAppendixBByHand) {
  ManualSyncController c(Settings());
  for (int k = 0; k < 10; ++k) c.Step(Far(k == 0));  // outputs 8 and 9 are f_max
  ASSERT_EQ(c.diagnostics().counter, 2);
  c.Step(Far(false));
  EXPECT_NEAR(c.diagnostics().a_minus_N_s, 4.13471875, 1e-12);
  EXPECT_NEAR(c.diagnostics().a_plus_N_s, 2.659375, 1e-12);
  EXPECT_NEAR(c.diagnostics().omega_searched_rad_per_s, 1000.0 - 67.9409375, 1e-9);
  // Long at f_max (counter·T_s >= T_d): A_- = f_max·T_d = 5.8875 N s.
  for (int k = 0; k < 10; ++k) c.Step(Far(false));
  EXPECT_NEAR(c.diagnostics().a_minus_N_s, 300.0 * 19.625e-3, 1e-12);
}

// Early in the ramp (F_reqOld = 40 N after two samples), T_d reaches back past the first sample:
// block "f_0..f_ss": (40 − 15)/4e3 = 6.25e-3 < T_d, so A_- = (40² − 15²)/(2·4e3) = 0.171875 N s,
// and A_+ = (40² − 35²)/(2·4e3) = 0.046875 N s.
TEST(ManualSyncController, AreasEarlyInTheRamp) {
  ManualSyncController c(Settings());
  c.Step(Far(true));
  c.Step(Far(false));
  c.Step(Far(false));
  EXPECT_NEAR(c.diagnostics().a_minus_N_s, 0.171875, 1e-12);
  EXPECT_NEAR(c.diagnostics().a_plus_N_s, 0.046875, 1e-12);
}

// Synthetic shaft of eq. 4.11: dω_i/dt = −g·F_s with F_s(t) = u_s(t − T_d), T_d = 6 samples,
// g = 10 rad/s² per N, drag compensated (zero). The decrease must start exactly when the
// prediction of eq. 4.11 (with eq. 4.13's areas) reaches RotSpeedReference + Ω_end, the first
// request of the decrease must make A_- + A_+(F_req) equal the area of eq. 4.14, and the slip must
// arrive near Ω_end when the synchronization force reaches f_end.
TEST(ManualSyncController, DecreaseTimingOnSyntheticShaft) {
  ManualSyncSettings s = Settings();
  const int delay_samples = 6;
  s.delay_s = delay_samples * s.sample_time_s;
  ManualSyncController c(s);
  const double g = s.shaft_gain_rad_per_s2_per_N, ts = s.sample_time_s, ref = 100.0;
  double w = ref + 150.0;
  std::deque<double> pipeline(delay_samples, 0.0);  // requests on their way to the cone
  bool started = false;
  double slip_when_force_at_f_end = -1.0;
  double previous_request = 0.0;
  for (int k = 0; k < 400 && slip_when_force_at_f_end < 0.0; ++k) {
    ManualSyncInputs in;
    in.first_sample = k == 0;
    in.direction = 1;
    in.input_speed_rad_per_s = w;
    in.rot_speed_reference_rad_per_s = ref;
    const double u = c.Step(in);
    const ManualSyncDiagnostics& d = c.diagnostics();
    if (!started && d.decrease_started) {
      started = true;
      // Eq. 4.11 prediction crossed the target (eq. 4.12).
      EXPECT_LE(d.omega_searched_rad_per_s, ref + s.omega_end_rad_per_s);
      // Eq. 4.14: the planned decrease from u holds exactly the area still needed.
      const double area_desired = (w - (ref + s.omega_end_rad_per_s)) / g;
      EXPECT_NEAR(d.area_desired_N_s, area_desired, 1e-9);
      const double a_plus = u > s.f_ss_N ? (u * u - s.f_ss_N * s.f_ss_N) / (2 * s.k_s_hi_N_per_s) +
                                               (s.f_ss_N * s.f_ss_N - s.f_end_N * s.f_end_N) / (2 * s.k_s_lo_N_per_s)
                                         : (u * u - s.f_end_N * s.f_end_N) / (2 * s.k_s_lo_N_per_s);
      if (u < previous_request) {
        EXPECT_NEAR(d.a_minus_N_s + a_plus, area_desired, 1e-9);
      }
      EXPECT_NEAR(d.turning_force_N, previous_request, 1e-12);  // F_turn: where the decrease turns
    }
    if (!started) {
      EXPECT_GT(d.omega_searched_rad_per_s, ref + s.omega_end_rad_per_s) << "k=" << k;
    }
    // Plant: the force arriving now was requested T_d ago.
    pipeline.push_back(u);
    const double force = pipeline.front();
    pipeline.pop_front();
    if (started && force <= s.f_end_N + 1e-9 && force > 0.0) slip_when_force_at_f_end = w - ref;
    w -= g * force * ts;
    previous_request = u;
  }
  ASSERT_TRUE(started);
  ASSERT_GT(slip_when_force_at_f_end, 0.0);
  // Sampling makes the held force differ from the continuous ramps of fig. 4.9 by a fraction of a
  // sample each; the recomputation every sample keeps the slip within a few rad/s of Ω_end.
  EXPECT_NEAR(slip_when_force_at_f_end, s.omega_end_rad_per_s, 3.0);
}

// The negative side uses f_maxNeg.
TEST(ManualSyncController, NegativeSideUsesItsFmax) {
  ManualSyncController c(Settings());
  ManualSyncInputs in = Far(true);
  in.direction = -1;
  in.input_speed_rad_per_s = -1000.0;  // slip < 0: the prediction test of eq. 4.12's second line
  double u = 0.0;
  for (int k = 0; k < 20; ++k) {
    in.first_sample = k == 0;
    u = c.Step(in);
  }
  EXPECT_NEAR(u, 225.0, 1e-12);
  EXPECT_FALSE(c.diagnostics().decrease_started);
}

TEST(ManualSyncController, SettingsFromParameters) {
  PlantParams plant;
  ControllerParams params;
  const ManualSyncSettings s = MakeManualSyncSettings(params, plant);
  // T_d = T_ad + T_cd + the model's pressure-to-force lag a_h + μ_a,vf/k_fs when unset ...
  EXPECT_NEAR(s.delay_s, 6.5e-3 + 3.125e-3 + 1.5e-3 + 200.0 / 1.0e6, 1e-15);
  // ... or the thesis' 10 ms when the user gives it.
  params.sync.force_dynamics_delay_s = 10e-3;
  EXPECT_NEAR(MakeManualSyncSettings(params, plant).delay_s, 6.5e-3 + 3.125e-3 + 10e-3, 1e-15);
  // f_maxNeg = f_max·A_2/A_1; eq. 4.11's gain r_m n_r μ_cone/(J_i sin θ_cone).
  EXPECT_NEAR(s.f_max_negative_N,
              params.sync.f_max_N * plant.hydraulics.area_2_m2 / plant.hydraulics.area_1_m2, 1e-9);
  const auto& cone = plant.synchronizer;
  const double expected = cone.cone_mean_radius_m * cone.friction_surfaces * cone.cone_friction /
                          (plant.shafts.input_inertia_kg_m2 * std::sin(cone.cone_half_angle_deg * M_PI / 180.0));
  EXPECT_NEAR(s.shaft_gain_rad_per_s2_per_N, expected, 1e-9);
}

}  // namespace
}  // namespace dctsync::sim
