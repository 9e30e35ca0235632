#include "design/tuning_rules.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "dct_like_plant.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TuningRules, ZieglerNicholsStepReproducesThesisTable45) {
  // L = 9.62 ms, K̃ = 3.74e4 ⇒ b = 1.2/(K̃L); Ti = 2L = 1.93e-2 s, Td = L/2 = 4.81e-3 s.
  const double L = 9.62e-3, b = 1.2 / (3.74e4 * L);
  const PidSetting s = ZieglerNicholsStep({b, L});
  EXPECT_NEAR(s.K, 3.74e4, 1e-9 * 3.74e4);
  EXPECT_NEAR(s.Ti_s, 1.924e-2, 1e-15);
  EXPECT_NEAR(s.Td_s, 4.81e-3, 1e-15);
  const PidController c = ToController(s);  // erratum 1: Ki = 1/Ti ≈ 52 1/s
  EXPECT_NEAR(c.Ki_per_s, 1.0 / 1.924e-2, 1e-9);
  EXPECT_NEAR(c.Ki_per_s, 52.0, 0.1);
  EXPECT_DOUBLE_EQ(c.Kd_s, 4.81e-3);
}

TEST(TuningRules, FitIntegratingModelExtractsSlopeDelayAndResidenceTime) {
  // b/(s(as + 1))·e^{−sτ}: slope b, L = τ + extra, residence time a.
  const IntegratingFit f = FitIntegratingModel({{2.0 * 3.0}, {3.0 * 0.1, 3.0, 0.0}, 0.02}, 0.005);
  EXPECT_NEAR(f.model.b, 2.0, 1e-15);
  EXPECT_NEAR(f.model.L_s, 0.025, 1e-15);
  EXPECT_NEAR(f.residence_time_s, 0.1, 1e-15);
  EXPECT_NEAR(f.apparent_lag_s, 0.125, 1e-15);
  // The 5th-order plant: b = k/(k(μa + μs)) = 1/300 m/(N s).
  EXPECT_NEAR(FitIntegratingModel(testing::FifthOrderPlant()).model.b, 1.0 / 300, 1e-15);
  EXPECT_THROW(FitIntegratingModel({{1.0}, {1.0, 1.0}, 0.0}), std::invalid_argument);        // no integrator
  EXPECT_THROW(FitIntegratingModel({{1.0}, {1.0, 0.0, 0.0}, 0.0}), std::invalid_argument);   // two
  EXPECT_THROW(FitIntegratingModel({{1.0}, {1.0, 0.0}, 0.0}, -1.0), std::invalid_argument);
}

TEST(TuningRules, UltimateCycleOfDelayedIntegratorIsAnalytic) {
  // b/s·e^{−sL}: Ku = π/(2bL), ωu = π/(2L) ⇒ Tu = 4L; ZN: K = 0.6Ku, Ti = 2L, Td = L/2.
  const double b = 1.0 / 300, L = 9.62e-3;
  const auto u = FindUltimateCycle(TransferFunction{{b}, {1.0, 0.0}, L});
  ASSERT_TRUE(u);
  EXPECT_NEAR(u->Ku, kPi / (2 * b * L), 1e-8 * u->Ku);
  EXPECT_NEAR(u->Tu_s, 4 * L, 1e-12);
  const PidSetting s = ZieglerNicholsUltimate(*u);
  EXPECT_NEAR(s.K, 0.6 * kPi / (2 * b * L), 1e-6 * s.K);
  EXPECT_NEAR(s.Ti_s, 2 * L, 1e-12);
  EXPECT_NEAR(s.Td_s, L / 2, 1e-12);
  // Discrete: K/(z − 0.5)·z^{-1} crosses at K = 1, θ = acos(1/4).
  const auto d = FindUltimateCycle(DiscreteTransferFunction{{1.0}, {1.0, -0.5}, 0.01, 1});
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->Tu_s, 2 * kPi * 0.01 / std::acos(0.25), 1e-9);
  EXPECT_FALSE(FindUltimateCycle(TransferFunction{{1.0}, {1.0, 1.0}, 0.0}));  // no finite limit
}

TEST(TuningRules, AmigoAndSimcFormulas) {
  const IntegratingModel m{2.0, 0.1};
  const PidSetting a = AmigoIntegrating(m);
  EXPECT_DOUBLE_EQ(a.K, 0.45 / 0.2);
  EXPECT_DOUBLE_EQ(a.Ti_s, 0.8);
  EXPECT_DOUBLE_EQ(a.Td_s, 0.05);
  const PidSetting pi = SimcIntegrating(m);  // τc = θ: Kc = 1/(2bθ), τI = 8θ
  EXPECT_DOUBLE_EQ(pi.K, 1.0 / (2.0 * 0.2));
  EXPECT_DOUBLE_EQ(pi.Ti_s, 0.8);
  EXPECT_DOUBLE_EQ(pi.Td_s, 0.0);
  // With a lag the parallel form equals the series PID Kc(1 + 1/(τI s))(1 + τD s) everywhere.
  const double lag = 0.3;
  const PidSetting p = SimcIntegrating(m, lag);
  const double kc = 1.0 / (2.0 * 0.2), ti = 0.8;
  for (double w : {0.1, 1.0, 30.0}) {
    const std::complex<double> s(0.0, w);
    const auto series = kc * (1.0 + 1.0 / (ti * s)) * (1.0 + lag * s);
    const auto parallel = p.K * (1.0 + 1.0 / (p.Ti_s * s) + p.Td_s * s);
    EXPECT_NEAR(std::abs(series - parallel), 0.0, 1e-12 * std::abs(series));
  }
}

TEST(TuningRules, InvalidModelRejectedWithMessage) {
  try {
    ZieglerNicholsStep({-1.0, 0.1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "integrating_model.b = -1; must be finite and > 0");
  }
  EXPECT_THROW(AmigoIntegrating({1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(SimcIntegrating({1.0, 0.1}, -0.1), std::invalid_argument);
  EXPECT_THROW(ZieglerNicholsUltimate({0.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
