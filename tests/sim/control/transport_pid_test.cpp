// Transport PID (eq. 4.10) and its Ziegler–Nichols gains (eq. 4.9, table 4.5).
#include <gtest/gtest.h>

#include "sim/control/transport_gains.hpp"
#include "sim/control/transport_pid.hpp"

namespace dctsync::sim {
namespace {

// Hand evaluation of u_k = K (e_k + K_i T_s Σ_{j≤k} e_j + K_d (e_k − e_{k−1})/T_s) with K = 2,
// K_i = 10 1/s, K_d = 0.01 s, T_s = 0.01 s, e = 1, 2, 0.5, −1 (e_{−1} := e_0):
//   k=0: Σ=1,   u = 2(1   + 0.1·1   + 0)    =  2.2
//   k=1: Σ=3,   u = 2(2   + 0.1·3   + 1)    =  6.6
//   k=2: Σ=3.5, u = 2(0.5 + 0.1·3.5 − 1.5)  = −1.3
//   k=3: Σ=2.5, u = 2(−1  + 0.1·2.5 − 1.5)  = −4.5
TEST(TransportPid, MatchesEquation410ByHand) {
  TransportPid pid(0.01);
  const PidGains g{2.0, 10.0, 0.01};
  const double e[] = {1.0, 2.0, 0.5, -1.0};
  const double u[] = {2.2, 6.6, -1.3, -4.5};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(pid.Step(e[k], g, true), u[k], 1e-12) << "k=" << k;
}

// Erratum 2: the integrator is K_i T_s z/(z−1), so a constant error e gives the integral term
// K K_i T_s (k+1) e at sample k (the current error is included), not K K_i T_s k e.
TEST(TransportPid, IntegratorIncludesCurrentErrorAndResetsWhenEnabled) {
  TransportPid pid(0.01);
  const PidGains g{1.0, 10.0, 0.0};
  EXPECT_NEAR(pid.Step(1.0, g, false), 1.0, 1e-12);  // integral disabled: P only
  EXPECT_NEAR(pid.Step(1.0, g, false), 1.0, 1e-12);
  // Enabled now: the sum restarts at zero and includes this sample.
  EXPECT_NEAR(pid.Step(1.0, g, true), 1.0 + 0.1 * 1.0, 1e-12);
  EXPECT_NEAR(pid.Step(1.0, g, true), 1.0 + 0.1 * 2.0, 1e-12);
  EXPECT_NEAR(pid.error_sum_m(), 2.0, 1e-12);
  pid.Step(1.0, g, false);
  EXPECT_NEAR(pid.Step(1.0, g, true), 1.0 + 0.1 * 1.0, 1e-12);  // re-enabled: reset again
}

TEST(TransportPid, NoDerivativeKickAfterReset) {
  TransportPid pid(0.01);
  const PidGains g{1.0, 0.0, 0.5};
  pid.Step(0.0, g, false);
  pid.Reset();
  EXPECT_NEAR(pid.Step(3.0, g, false), 3.0, 1e-12);               // e_{k−1} := e_k after reset
  EXPECT_NEAR(pid.Step(4.0, g, false), 4.0 + 0.5 * 1.0 / 0.01, 1e-12);
}

// Table 4.5 (erratum 1) from the nominal plant: b = 1/(200 + 100) m/(N s), L = 6.5 ms + 3.125 ms.
TEST(TransportGains, ZieglerNicholsOfTable45) {
  PlantParams plant;
  const IntegratingApproximation m = TransportIntegratingModel(plant, ControllerParams{});
  EXPECT_NEAR(m.b_m_per_N_s, 1.0 / 300.0, 1e-15);
  EXPECT_NEAR(m.L_s, 9.625e-3, 1e-15);
  const PidGains g = ZieglerNicholsStepGains(m);
  EXPECT_NEAR(g.K_N_per_m, 1.2 * 300.0 / 9.625e-3, 1e-8);  // 3.74e4 (T1)
  EXPECT_NEAR(g.K_N_per_m, 3.74e4, 0.01e4);
  EXPECT_NEAR(g.Ki_per_s, 1.0 / (2 * 9.625e-3), 1e-12);      // 1/T_i, T_i = 1.93e-2 s (T2)
  EXPECT_NEAR(g.Kd_s, 9.625e-3 / 2, 1e-15);                  // 4.81e-3 s (T3)
}

TEST(TransportGains, DerivedPerStateUseGainFactorAndSampleTime) {
  PlantParams plant;
  ControllerParams c;
  c.sample_time_s = 3.125e-3 / 2;  // section 5.3: recomputed per T_s
  const ControllerParams d = WithDerivedTransportGains(c, plant);
  const double L = 6.5e-3 + 3.125e-3 / 2;
  EXPECT_NEAR(d.transport.before_sync.K_N_per_m, 0.3 * 1.2 * 300.0 / L, 1e-8);
  EXPECT_NEAR(d.transport.engaging.K_N_per_m, 0.05 * 1.2 * 300.0 / L, 1e-8);
  EXPECT_NEAR(d.transport.disengaging.Kd_s, L / 2, 1e-15);
  c.transport.derive_from_model = false;
  c.transport.after_sync.K_N_per_m = 123.0;
  EXPECT_EQ(WithDerivedTransportGains(c, plant).transport.after_sync.K_N_per_m, 123.0);
  EXPECT_THROW(ZieglerNicholsStepGains({0.0, 0.01}), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::sim
