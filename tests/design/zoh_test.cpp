#include "design/zoh.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

// Compares two discrete transfer functions coefficient-wise after normalising den to monic.
void ExpectSameDiscrete(const DiscreteTransferFunction& got, const DiscreteTransferFunction& want, double tol) {
  ASSERT_EQ(got.delay_samples, want.delay_samples);
  ASSERT_EQ(got.den.Degree(), want.den.Degree());
  const double gl = got.den.Leading(), wl = want.den.Leading();
  for (int i = 0; i <= want.den.Degree(); ++i) EXPECT_NEAR(got.den.Coefficient(i) / gl, want.den.Coefficient(i) / wl, tol) << "den " << i;
  for (int i = 0; i <= want.den.Degree(); ++i) EXPECT_NEAR(got.num.Coefficient(i) / gl, want.num.Coefficient(i) / wl, tol) << "num " << i;
}

// ZOH of k/(s + a) with delay τ = (n + m)T, 0 < m < 1 (modified z-transform). Over one period
// the held input is u[k−n−1] for t ∈ [0, mT) and u[k−n] for t ∈ [mT, T), so with x' = −ax + ku:
//   x[k+1] = e^{−aT}x[k] + (k/a)(1 − e^{−a(1−m)T})·u[k−n] + (k/a)(e^{−a(1−m)T} − e^{−aT})·u[k−n−1]
// hence G(z) = z^{−n}·(k/a)[(1 − e^{−a(1−m)T}) z + (e^{−a(1−m)T} − e^{−aT})] / (z(z − e^{−aT})).
TEST(Zoh, FirstOrderLagWithFractionalDelayMatchesClosedForm) {
  const double k = 3.0, a = 2.0, T = 0.1, n = 4, m = 0.35;
  const TransferFunction g{{k}, {1.0, a}, (n + m) * T};
  const double p = std::exp(-a * T), q = std::exp(-a * (1 - m) * T);
  const DiscreteTransferFunction want{{k / a * (1 - q), k / a * (q - p)}, {1.0, -p, 0.0}, T, static_cast<int>(n)};
  ExpectSameDiscrete(Discretize(g, T), want, 1e-14);
}

// ZOH of b/s with delay (n + m)T: x[k+1] = x[k] + b(1−m)T·u[k−n] + bmT·u[k−n−1], so
// G(z) = z^{−n}·bT[(1 − m) z + m] / (z(z − 1)).
TEST(Zoh, IntegratorWithFractionalDelayMatchesClosedForm) {
  const double b = 3.3e-3, T = 3.125e-3, n = 2, m = 0.08;
  const TransferFunction g{{b}, {1.0, 0.0}, (n + m) * T};
  const DiscreteTransferFunction want{{b * T * (1 - m), b * T * m}, {1.0, -1.0, 0.0}, T, static_cast<int>(n)};
  ExpectSameDiscrete(Discretize(g, T), want, 1e-18);
}

TEST(Zoh, IntegerDelayGivesPlainZohAndDelaySamples) {
  // b/s with τ = 3T exactly: G(z) = z^{−3}·bT/(z − 1), no extra state.
  const double T = 0.3;
  const DiscreteTransferFunction d = Discretize({{2.0}, {1.0, 0.0}, 0.9}, T);
  EXPECT_EQ(d.delay_samples, 3);
  ExpectSameDiscrete(d, {{2.0 * T}, {1.0, -1.0}, T, 3}, 1e-14);
}

// The ZOH equivalent sampled at frequency ω equals the alias sum of the hold-and-plant response:
// G_d(e^{jωT}) = Σ_k (1 − e^{−jω_kT})/(jω_kT)·G(jω_k), ω_k = ω + 2πk/T.
std::complex<double> AliasSum(const TransferFunction& g, double T, double w) {
  std::complex<double> sum = 0.0;
  const double ws = 2 * std::numbers::pi / T;
  const std::complex<double> j(0.0, 1.0);
  for (int k = -20000; k <= 20000; ++k) {
    const double wk = w + k * ws;
    sum += (1.0 - std::exp(-j * wk * T)) / (j * wk * T) * EvaluateAtFrequency(g, wk);
  }
  return sum;
}

TEST(Zoh, FrequencyResponseEqualsAliasSumOfSampledDataSystem) {
  const double T = 0.1;
  for (const TransferFunction& g : {TransferFunction{{2.0, 1.0}, {1.0, 3.0, 2.0, 0.5}, 0.37},
                                    TransferFunction{{1.0}, {1.0, 1.0, 0.0}, 0.25}}) {
    const DiscreteTransferFunction d = Discretize(g, T);
    for (double w : {0.3, 2.0, 11.0, 29.0}) {
      const auto want = AliasSum(g, T, w);
      EXPECT_NEAR(std::abs(EvaluateAtFrequency(d, w) - want), 0.0, 2e-6 * std::abs(want)) << "w = " << w;
    }
  }
}

TEST(Zoh, BiproperPlantWithFractionalDelayKeepsDirectTermOneSampleLate) {
  // G = (s + 2)/(s + 1) = 1 + 1/(s + 1) with τ = 0.5T: step response at the samples is
  // y[k] = 0 for k = 0 and 1 + (1 − e^{−(k−0.5)T}) after, checked through the frequency-free DC gain
  // and the first samples of the impulse-free step via G(z) at z → ∞ (strictly proper: y[0] = 0).
  const double T = 0.2;
  const DiscreteTransferFunction d = Discretize({{1.0, 2.0}, {1.0, 1.0}, 0.5 * T}, T);
  EXPECT_NEAR(DcGain(d), 2.0, 1e-12);
  EXPECT_LT(d.num.Trimmed(1e-14).Degree(), d.den.Degree());  // y[0] does not see u[0]
}

TEST(Zoh, RejectsBadSampleTimeAndImproperModels) {
  EXPECT_THROW(Discretize({{1.0}, {1.0, 1.0}, 0.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(Discretize({{1.0}, {1.0, 1.0}, 0.0}, -0.1), std::invalid_argument);
  EXPECT_THROW(Discretize({{1.0, 0.0, 0.0}, {1.0, 1.0}, 0.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(Discretize({{1.0}, {1.0, 1.0}, -1.0}, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
