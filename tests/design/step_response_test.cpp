#include "design/step_response.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

// L = 0.5/(z − 1): y[k] = 1 − 0.5^k. 10 % at k = 0.2, 90 % at k = 3 + 0.025/0.0625 = 3.4,
// 2 % band left for good between k = 5 (0.03125) and 6 (0.015625): k = 5 + 0.01125/0.015625.
TEST(StepResponse, DiscreteIntegratingLoopClosedForm) {
  const double T = 0.01;
  const StepResult r = ClosedLoopStep(DiscreteTransferFunction{{0.5}, {1.0, -1.0}, T, 0});
  for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(r.response.output[k], 1 - std::pow(0.5, k), 1e-15);
  ASSERT_EQ(r.info.status, StepStatus::kSettled);
  EXPECT_DOUBLE_EQ(*r.info.final_value, 1.0);
  EXPECT_NEAR(*r.info.overshoot_pct, 0.0, 1e-12);
  EXPECT_NEAR(*r.info.rise_time_s, 3.2 * T, 1e-12);
  EXPECT_NEAR(*r.info.settling_time_s, (5 + 0.01125 / 0.015625) * T, 1e-12);
}

TEST(StepResponse, ContinuousSecondOrderOvershootMatchesFormula) {
  // L = ωn²/(s(s + 2ζωn)) closes to the standard second-order system.
  const double wn = 10.0, zeta = 0.5;
  const StepResult r = ClosedLoopStep(TransferFunction{{wn * wn}, {1.0, 2 * zeta * wn, 0.0}, 0.0});
  ASSERT_EQ(r.info.status, StepStatus::kSettled);
  const double os = 100 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(*r.info.overshoot_pct, os, 0.005 * os);  // exact samples; the peak may fall between
  EXPECT_NEAR(*r.info.final_value, 1.0, 1e-15);
  // The envelope e^{−ζωn t}/√(1 − ζ²) enters the 2 % band at 0.811 s: settling cannot be later.
  EXPECT_LT(*r.info.settling_time_s, -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn));
  EXPECT_GT(*r.info.settling_time_s, 0.5);
}

// K·b/s·e^{−sL} by the method of steps: y = 0 for t < L, Kb(t − L) on [L, 2L),
// Kb(t − L) − (Kb)²(t − 2L)²/2 on [2L, 3L).
TEST(StepResponse, DelayedIntegratorLoopMatchesMethodOfSteps) {
  const double kb = 20.0, L = 0.05;
  StepOptions o;
  o.continuous_step_s = L / 500;
  const StepResult r = ClosedLoopStep(TransferFunction{{kb}, {1.0, 0.0}, L}, o);
  ASSERT_NE(r.info.status, StepStatus::kUnstable);
  for (std::size_t i = 0; i < r.response.time_s.size(); ++i) {
    const double t = r.response.time_s[i];
    if (t >= 3 * L) break;
    const double want = t < L ? 0.0 : t < 2 * L ? kb * (t - L) : kb * (t - L) - kb * kb * (t - 2 * L) * (t - 2 * L) / 2;
    EXPECT_NEAR(r.response.output[i], want, 2 * kb * o.continuous_step_s) << t;
  }
  EXPECT_DOUBLE_EQ(*r.info.final_value, 1.0);
}

TEST(StepResponse, UnstableLoopHasStatusAndNoNumbers) {
  const StepResult r = ClosedLoopStep(DiscreteTransferFunction{{1.5}, {1.0, -0.5}, 0.1, 1});
  EXPECT_EQ(r.info.status, StepStatus::kUnstable);
  EXPECT_FALSE(r.info.overshoot_pct);
  EXPECT_FALSE(r.info.settling_time_s);
  EXPECT_FALSE(r.info.final_value);
  const StepResult c = ClosedLoopStep(TransferFunction{{1.1 * std::numbers::pi / 2}, {1.0, 0.0}, 1.0});
  EXPECT_EQ(c.info.status, StepStatus::kUnstable);
}

TEST(StepResponse, OpenLoopIntegratingPlantRampsAfterTheDelay) {
  // b/s·e^{−sL}: y = b(t − L) for t > L, exact at the samples (ZOH of a step is exact).
  const double b = 3.0, L = 0.013;
  const StepResult r = OpenLoopStep(TransferFunction{{b}, {1.0, 0.0}, L});
  EXPECT_EQ(r.info.status, StepStatus::kUnbounded);
  EXPECT_FALSE(r.info.final_value);
  ASSERT_GT(r.response.time_s.size(), 10u);
  for (std::size_t i = 0; i < r.response.time_s.size(); ++i) {
    const double t = r.response.time_s[i];
    EXPECT_NEAR(r.response.output[i], t > L ? b * (t - L) : 0.0, 1e-12);
  }
}

TEST(StepResponse, OpenLoopLagSettlesAtDcGain) {
  // 2/(s + 4): y = 0.5(1 − e^{−4t}); 2 % settling at ln(50)/4.
  const StepResult r = OpenLoopStep(TransferFunction{{2.0}, {1.0, 4.0}, 0.0});
  ASSERT_EQ(r.info.status, StepStatus::kSettled);
  EXPECT_DOUBLE_EQ(*r.info.final_value, 0.5);
  EXPECT_NEAR(*r.info.settling_time_s, std::log(50.0) / 4, 1e-4);
  EXPECT_NEAR(*r.info.rise_time_s, std::log(9.0) / 4, 1e-4);
  const StepResult d = OpenLoopStep(DiscreteTransferFunction{{1.0}, {1.0, -1.0}, 0.1, 0});
  EXPECT_EQ(d.info.status, StepStatus::kUnbounded);
}

}  // namespace
}  // namespace dctsync::design
