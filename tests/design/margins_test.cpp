#include "design/margins.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

constexpr double kPi = std::numbers::pi;

// Published reference (GNU Octave control package margin test), tolerance 0.5 %.
TEST(Margins, ThirdOrderLoopMatchesOctaveReference) {
  const TransferFunction l{{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.0};
  const Margins m = ComputeMargins(l);
  ASSERT_TRUE(m.gain_margin && m.phase_margin_deg);
  EXPECT_NEAR(*m.gain_margin, 2.50, 0.005 * 2.50);
  EXPECT_NEAR(*m.phase_crossover_rad_per_s, 3.317, 0.005 * 3.317);
  EXPECT_NEAR(*m.phase_margin_deg, 35.43, 0.005 * 35.43);
  EXPECT_NEAR(*m.gain_crossover_rad_per_s, 2.064, 0.005 * 2.064);
  // Exact: phase crossover at ω² = 11 where |L| = 24/60, so GM = 2.5 to machine precision.
  EXPECT_NEAR(*m.phase_crossover_rad_per_s, std::sqrt(11.0), 1e-12);
  EXPECT_NEAR(*m.gain_margin, 2.5, 1e-12);
  EXPECT_NEAR(*m.gain_margin_dB, 20 * std::log10(2.5), 1e-11);
}

TEST(Margins, ZohDiscretisedThirdOrderLoopMatchesOctaveReference) {
  const Margins m = ComputeMargins(Discretize({{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.0}, 0.3));
  ASSERT_TRUE(m.gain_margin && m.phase_margin_deg && m.delay_margin_samples);
  EXPECT_NEAR(*m.gain_margin, 1.412, 0.005 * 1.412);
  EXPECT_NEAR(*m.phase_margin_deg, 18.60, 0.005 * 18.60);
  EXPECT_NEAR(*m.delay_margin_samples * 0.3, *m.delay_margin_s, 1e-15);
}

// Analytic: L = K·b/s·e^{−sL}: ω_c = Kb, PM = 90° − ω_c·L, ω_p = π/(2L), GM = π/(2LKb),
// delay margin = PM_rad/ω_c.
TEST(Margins, IntegratorWithDelayMatchesAnalyticMargins) {
  const double K = 2.0, b = 1.5, L = 0.2;
  const Margins m = ComputeMargins(TransferFunction{{K * b}, {1.0, 0.0}, L});
  const double wc = K * b;
  ASSERT_TRUE(m.gain_margin && m.phase_margin_deg && m.delay_margin_s);
  EXPECT_NEAR(*m.gain_crossover_rad_per_s, wc, 1e-12 * wc);
  EXPECT_NEAR(*m.phase_margin_deg, 90.0 - wc * L * 180 / kPi, 1e-10);
  EXPECT_NEAR(*m.phase_crossover_rad_per_s, kPi / (2 * L), 1e-10);
  EXPECT_NEAR(*m.gain_margin, kPi / (2 * L * K * b), 1e-10);
  EXPECT_NEAR(*m.delay_margin_s, (kPi / 2 - wc * L) / wc, 1e-12);
  // Further phase crossovers at (4k+1)π/(2L) have larger GMs; all are listed.
  ASSERT_GE(m.phase_crossovers.size(), 3u);
  EXPECT_NEAR(m.phase_crossovers[1].frequency_rad_per_s, 5 * kPi / (2 * L), 1e-9);
  EXPECT_NEAR(m.phase_crossovers[1].value, 5 * kPi / (2 * L * K * b), 1e-8);
}

TEST(Margins, SensitivityPeaksMatchDenseSearch) {
  const TransferFunction l{{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.0};
  const Margins m = ComputeMargins(l);
  double ms = 0.0, mt = 0.0;
  for (double w = 1e-3; w < 100.0; w *= 1.0001) {
    const auto v = EvaluateAtFrequency(l, w);
    ms = std::max(ms, 1.0 / std::abs(1.0 + v));
    mt = std::max(mt, std::abs(v / (1.0 + v)));
  }
  EXPECT_NEAR(m.ms, ms, 1e-6 * ms);
  EXPECT_NEAR(m.mt, mt, 1e-6 * mt);
  EXPECT_GE(m.ms, ms);  // refined peak is at least the grid peak
  EXPECT_GT(m.ms, 1.0 / (1.0 - 1.0 / *m.gain_margin) - 1e-9);  // |S(jω_p)| = 1/(1 − 1/GM)
}

// k/(s(s² + 2ζs + 1)) with k = 1e-4, ζ = 1e-7: the gain crosses 1 at ω ≈ k (below the bracketing
// grid's range) and twice within ±k/2 of the resonance (inside one grid step), and the phase
// crosses −180° at ω = 1 exactly, where |L| = k/(2ζ) = 500. Found as polynomial roots.
TEST(Margins, CrossoversBetweenAndBeyondGridPointsAreFound) {
  const double k = 1e-4, zeta = 1e-7;
  const TransferFunction l{{k}, {1.0, 2 * zeta, 1.0, 0.0}, 0.0};
  const Margins m = ComputeMargins(l);
  ASSERT_EQ(m.gain_crossovers.size(), 3u);
  for (const auto& c : m.gain_crossovers)
    EXPECT_NEAR(std::abs(EvaluateAtFrequency(l, c.frequency_rad_per_s)), 1.0, 1e-9) << c.frequency_rad_per_s;
  EXPECT_NEAR(m.gain_crossovers[0].frequency_rad_per_s, k, 1e-3 * k);
  EXPECT_NEAR(m.gain_crossovers[1].frequency_rad_per_s, 1.0 - k / 2, 1e-6);
  EXPECT_NEAR(m.gain_crossovers[2].frequency_rad_per_s, 1.0 + k / 2, 1e-6);
  ASSERT_TRUE(m.gain_margin);
  EXPECT_NEAR(*m.phase_crossover_rad_per_s, 1.0, 1e-9);
  EXPECT_NEAR(*m.gain_margin, 2 * zeta / k, 1e-6 * 2 * zeta / k);
}

// Analytic: L = k·s/(s² + 2ζs + 1)·e^{−sτ} crosses |L| = 1 at ω² ∓ κω − 1 = 0, κ = √(k² − 4ζ²), with
// PM = remainder(270° − atan2(2ζω, 1 − ω²) − ωτ, 360°): a phase lead of 112° below the resonance and
// a lag of 81° above it. The critical crossover is the one nearest −1 in either direction (the
// lag), and the delay margin takes the lag each crossover needs (247.6° at ω₁).
TEST(Margins, CriticalPhaseMarginIsTheSmallestInMagnitudeWithItsSign) {
  const double k = 2.0, zeta = 0.3, tau = 0.2;
  const Margins m = ComputeMargins(TransferFunction{{k, 0.0}, {1.0, 2 * zeta, 1.0}, tau});
  const double kappa = std::sqrt(k * k - 4 * zeta * zeta);
  const double w[] = {(-kappa + std::sqrt(kappa * kappa + 4)) / 2, (kappa + std::sqrt(kappa * kappa + 4)) / 2};
  auto pm = [&](double x) {
    return std::remainder(270.0 - (std::atan2(2 * zeta * x, 1 - x * x) + x * tau) * 180.0 / kPi, 360.0);
  };
  ASSERT_EQ(m.gain_crossovers.size(), 2u);
  EXPECT_NEAR(m.gain_crossovers[0].value, pm(w[0]), 1e-8);
  EXPECT_NEAR(m.gain_crossovers[1].value, pm(w[1]), 1e-8);
  ASSERT_LT(pm(w[0]), -100.0);
  ASSERT_GT(pm(w[1]), 0.0);
  ASSERT_LT(pm(w[1]), -pm(w[0]));
  ASSERT_TRUE(m.phase_margin_deg && m.gain_crossover_rad_per_s && m.delay_margin_s);
  EXPECT_NEAR(*m.phase_margin_deg, pm(w[1]), 1e-8);
  EXPECT_NEAR(*m.gain_crossover_rad_per_s, w[1], 1e-9 * w[1]);
  const double lag_rad[] = {(pm(w[0]) + 360.0) * kPi / 180.0, pm(w[1]) * kPi / 180.0};
  EXPECT_NEAR(*m.delay_margin_s, std::min(lag_rad[0] / w[0], lag_rad[1] / w[1]), 1e-9);
}

TEST(Margins, MissingMarginsAreNullopt) {
  // 1/(s + 1): |L| < 1 for ω > 0 and phase never reaches −180°.
  const Margins m = ComputeMargins(TransferFunction{{0.5}, {1.0, 1.0}, 0.0});
  EXPECT_FALSE(m.gain_margin);
  EXPECT_FALSE(m.phase_margin_deg);
  EXPECT_FALSE(m.delay_margin_s);
  EXPECT_FALSE(m.delay_margin_samples);
}

// Analytic: L(z) = k/((z − a)·z^d) on z = e^{jθ}, θ = ωT: |L| = 1 where cos θ = (1 + a² − k²)/(2a),
// whatever the delay d; the phase −dθ − arg(e^{jθ} − a) falls monotonically from 0 to −(d + 2)π, so it
// crosses each odd multiple of −π below (d + 2)π once. With d = 200 the crossover series has degree
// about 200 (the unit-circle polynomial about 400).
TEST(Margins, DiscreteFirstOrderLagWithLongDelayHasEveryCrossover) {
  const double k = 0.8, a = 0.5, T = 0.01;
  const double theta_c = std::acos((1.0 + a * a - k * k) / (2.0 * a));
  for (int d : {1, 200}) {
    const DiscreteTransferFunction l{{k}, {1.0, -a}, T, d};
    const Margins m = ComputeMargins(l);
    ASSERT_EQ(m.gain_crossovers.size(), 1u) << "d = " << d;
    EXPECT_NEAR(m.gain_crossovers[0].frequency_rad_per_s, theta_c / T, 1e-9 * theta_c / T);
    const double pm = 180.0 - (d * theta_c + std::atan2(std::sin(theta_c), std::cos(theta_c) - a)) * 180.0 / kPi;
    EXPECT_NEAR(m.gain_crossovers[0].value, std::remainder(pm, 360.0), 1e-7);
    ASSERT_EQ(m.phase_crossovers.size(), static_cast<std::size_t>(d / 2 + 1)) << "d = " << d;
    const FrequencyFunction f = ToFrequencyFunction(l);
    for (const Crossing& c : m.phase_crossovers) {
      EXPECT_LT(std::abs(f(c.frequency_rad_per_s).imag()), 1e-9 * std::abs(f(c.frequency_rad_per_s)));
      EXPECT_LT(f(c.frequency_rad_per_s).real(), 0.0);
      EXPECT_NEAR(c.value, 1.0 / std::abs(f(c.frequency_rad_per_s)), 1e-12 * c.value);
    }
  }
}

}  // namespace
}  // namespace dctsync::design
