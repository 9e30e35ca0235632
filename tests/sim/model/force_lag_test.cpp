// The pressure-to-sync-force lag against the step response of the same linear model, integrated.

#include "sim/model/force_lag.hpp"

#include <gtest/gtest.h>

#include <array>

namespace dctsync::sim {
namespace {

// ∫(1 − F_fs(t)/F_∞) dt for a unit force request: the valve lag, then the fork (mass, viscous
// friction) on the spring–damper coupling against the blocked sleeve, by RK4 at 0.1 µs.
double IntegratedStepLag(const PlantParams& p) {
  const double a_h = p.hydraulics.valve_time_constant_s, m = p.fork.mass_kg, mu = p.fork.viscous_friction_N_s_per_m;
  const double k = p.coupling.stiffness_N_per_m, c = p.coupling.damping_N_s_per_m;
  using State = std::array<double, 3>;  // actuator force, fork position, fork velocity
  auto rate = [&](const State& s) -> State {
    return {(1.0 - s[0]) / a_h, s[2], (s[0] - mu * s[2] - (k * s[1] + c * s[2])) / m};
  };
  State s{};
  const double h = 1e-7;
  double lag = 0.0;
  for (int i = 0; i < 1000000; ++i) {  // 0.1 s: dozens of time constants
    const double before = 1.0 - (k * s[1] + c * s[2]);
    State k1 = rate(s), y{};
    for (int j = 0; j < 3; ++j) y[j] = s[j] + 0.5 * h * k1[j];
    State k2 = rate(y);
    for (int j = 0; j < 3; ++j) y[j] = s[j] + 0.5 * h * k2[j];
    State k3 = rate(y);
    for (int j = 0; j < 3; ++j) y[j] = s[j] + h * k3[j];
    State k4 = rate(y);
    for (int j = 0; j < 3; ++j) s[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
    lag += 0.5 * h * (before + 1.0 - (k * s[1] + c * s[2]));
  }
  return lag;
}

TEST(ForceLag, FirstMomentEqualsTheIntegratedStepResponse) {
  PlantParams p;
  EXPECT_NEAR(PressureToSyncForceLag(p), IntegratedStepLag(p), 1e-8);
  p.coupling.stiffness_N_per_m = 1e5;  // a softer coupling lags more: μ_a,vf/k_fs = 2 ms
  p.fork.viscous_friction_N_s_per_m = 200.0;
  EXPECT_NEAR(PressureToSyncForceLag(p), IntegratedStepLag(p), 1e-8);
  EXPECT_NEAR(PressureToSyncForceLag(p), p.hydraulics.valve_time_constant_s + 2e-3, 1e-15);
}

TEST(ForceLag, ForceDelayAddsTheActuatorAndControlDelays) {
  PlantParams p;
  ControllerParams c;
  EXPECT_NEAR(IdentifiedForceDelay(p, c), 6.5e-3 + 3.125e-3 + 1.5e-3 + 200.0 / 1e6, 1e-15);
  c.control_delay_samples = 2;
  EXPECT_NEAR(IdentifiedForceDelay(p, c), 6.5e-3 + 6.25e-3 + 1.7e-3, 1e-15);
}

}  // namespace
}  // namespace dctsync::sim
