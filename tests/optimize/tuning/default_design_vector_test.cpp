// The default design vector: the thesis baseline inside its bounds, and every point of the box a
// valid manual controller (the force ordering and the actuator's reach hold by construction).

#include "optimize/tuning/default_design_vector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize {
namespace {

// The thesis baseline with its ZN gains resolved and frozen (as `dctsync tune` prepares it).
config::Config Baseline() {
  config::Config c = config::ResolveConfig({}, sim::BuiltinScenarioPatch).config;
  c.controller.transport.derive_from_model = false;
  return c;
}

TEST(DefaultDesignVector, HasTheTwelveGainsSevenManualAndFourPostReleaseParametersAroundTheBaseline) {
  const config::Config base = Baseline();
  const auto vars = DefaultDesignVariables(base);
  ASSERT_EQ(vars.size(), 23u);
  const DesignVector v(vars, base, "tune.variables");  // throws if the baseline is outside a box
  EXPECT_EQ(vars[0].path, "controller.transport.before_sync.K_N_per_m");
  EXPECT_EQ(vars[8].path, "controller.transport.engaging.Kd_s");
  EXPECT_EQ(vars[18].path, "controller.sync.omega_end_rad_per_s");
  EXPECT_DOUBLE_EQ(v.start()[12], 15.0);   // f_0, section 5
  EXPECT_DOUBLE_EQ(v.start()[13], 75.0);   // f_ss
  EXPECT_DOUBLE_EQ(v.start()[16], 4.0e3);  // k_s,lo
  EXPECT_NEAR(v.start()[0], 0.3 * 3.74e4, 0.01 * 0.3 * 3.74e4);  // K = 0.3·K̃ (REFERENCE T1)
}

// K_i may fall to 0 (a PD) in every state but Disengaging, whose integral has to remove the
// detent table's error at neutral: there at least a quarter of the seed's 1/(2L).
TEST(DefaultDesignVector, OnlyDisengagingKeepsAQuarterOfTheSeedsIntegralAction) {
  const config::Config base = Baseline();
  const auto vars = DefaultDesignVariables(base);
  const DesignVector v(vars, base, "tune.variables");
  for (int state = 0; state < 4; ++state) {
    const int i = 3 * state + 1;
    ASSERT_NE(vars[i].path.find(".Ki_per_s"), std::string::npos) << vars[i].path;
    const bool disengaging = vars[i].path == "controller.transport.disengaging.Ki_per_s";
    EXPECT_EQ(disengaging, state == 3);
    EXPECT_NEAR(v.start()[i], 1.0 / (2 * 9.625e-3), 1e-9) << vars[i].path;  // table 4.5, REFERENCE T1
    EXPECT_DOUBLE_EQ(vars[i].lower, disengaging ? 0.25 * v.start()[i] : 0.0) << vars[i].path;
  }
}

TEST(DefaultDesignVector, PostReleaseMotionIsBoundedByTheEndStopSpeedAndTheDoggingZone) {
  const config::Config base = Baseline();
  const auto vars = DefaultDesignVariables(base);
  const DesignVector v(vars, base, "tune.variables");
  ASSERT_EQ(vars.size(), 23u);
  // Ramp: half the thesis' 0.1 mm/ms up to its end-stop speed (fig. 5.1, 0.4 m/s).
  EXPECT_EQ(vars[19].path, "controller.state_machine.ramp_rate_m_per_s");
  EXPECT_DOUBLE_EQ(v.start()[19], 0.1);
  EXPECT_DOUBLE_EQ(vars[19].lower, 0.05);
  EXPECT_DOUBLE_EQ(vars[19].upper, 0.4);
  // Integral delays of ±3 and ±4: none up to twice the thesis' 50 ms.
  EXPECT_EQ(vars[20].path, "controller.transport.after_sync.integral_delay_s");
  EXPECT_EQ(vars[21].path, "controller.transport.engaging.integral_delay_s");
  for (int i : {20, 21}) {
    EXPECT_DOUBLE_EQ(v.start()[i], 0.05);
    EXPECT_DOUBLE_EQ(vars[i].lower, 0.0);
    EXPECT_DOUBLE_EQ(vars[i].upper, 0.1);
  }
  // The ±3 -> ±4 handover anywhere in the dogging zone, 3.5 to 5 mm.
  EXPECT_EQ(vars[22].path, "controller.state_machine.engage_transition_offset_m");
  EXPECT_DOUBLE_EQ(v.start()[22], 0.5e-3);
  EXPECT_DOUBLE_EQ(vars[22].lower, 0.0);
  EXPECT_NEAR(vars[22].upper, 1.5e-3, 1e-15);
  // Every corner of these four is a valid configuration.
  for (int mask = 0; mask < 16; ++mask) {
    std::vector<double> x = v.start();
    for (int bit = 0; bit < 4; ++bit) x[19 + bit] = (mask >> bit) & 1 ? vars[19 + bit].upper : vars[19 + bit].lower;
    EXPECT_NO_THROW(v.Apply(x)) << "corner " << mask;
  }
}

TEST(DefaultDesignVector, KalmanFeedbackAddsItsNoiseModelWithinADecade) {
  config::Config base = Baseline();
  base.controller.transport.feedback = sim::TransportFeedback::kKalman;
  const auto vars = DefaultDesignVariables(base);
  ASSERT_EQ(vars.size(), 26u);
  const DesignVector v(vars, base, "tune.variables");
  EXPECT_EQ(vars[19].path, "controller.transport.kalman.position_noise_m");
  const double r_m = base.controller.transport.kalman.position_noise_m;  // a decade either way
  EXPECT_DOUBLE_EQ(vars[19].lower, r_m / 10.0);
  EXPECT_DOUBLE_EQ(vars[19].upper, 10.0 * r_m);
  EXPECT_EQ(vars[21].path, "controller.transport.kalman.bias_rate_N_per_sqrt_s");
  EXPECT_DOUBLE_EQ(v.start()[20], base.controller.transport.kalman.force_noise_N);
  base.controller.transport.feedback = sim::TransportFeedback::kSmith;  // the Smith predictor has no parameters
  EXPECT_EQ(DefaultDesignVariables(base).size(), 23u);
}

TEST(DefaultDesignVector, ForceLimitIsTheTighterSideOfTheActuator) {
  const config::Config base;
  const auto& h = base.plant.hydraulics;
  const double back = base.controller.state_machine.back_pressure_Pa;
  // By hand: A_1 p_max − A_2 p_back on the positive side; the negative side requests f_max A_2/A_1
  // from line 2, which can give A_2 p_max − A_1 p_back.
  const double positive = h.area_1_m2 * h.max_pressure_Pa - h.area_2_m2 * back;
  const double negative = (h.area_2_m2 * h.max_pressure_Pa - h.area_1_m2 * back) * h.area_1_m2 / h.area_2_m2;
  EXPECT_NEAR(ReachableSyncForceLimit_N(base), std::min(positive, negative), 1e-9);
  EXPECT_NEAR(ReachableSyncForceLimit_N(base), 387.46, 0.01);  // 15 bar, 2 bar back pressure
}

TEST(DefaultDesignVector, EveryCornerOfTheBoxIsAValidController) {
  const config::Config base = Baseline();
  const auto vars = DefaultDesignVariables(base);
  const DesignVector v(vars, base, "tune.variables");
  // The seven manual parameters are the last seven: try all 2^7 corners (gains at the baseline).
  for (int mask = 0; mask < 128; ++mask) {
    std::vector<double> x = v.start();
    for (int bit = 0; bit < 7; ++bit) {
      const auto& var = vars[12 + bit];
      x[12 + bit] = (mask >> bit) & 1 ? var.upper : var.lower;
    }
    config::Config c;
    ASSERT_NO_THROW(c = v.Apply(x)) << "corner " << mask;
    EXPECT_LE(c.controller.sync.f_max_N, ReachableSyncForceLimit_N(c) + 1e-9);
  }
}

}  // namespace
}  // namespace dctsync::optimize
