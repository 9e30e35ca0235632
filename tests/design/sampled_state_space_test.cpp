#include "design/sampled_state_space.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

TEST(SampledStateSpace, SimulationOfFirstOrderLagMatchesDifferenceEquation) {
  // G(z) = 0.5 z^{-2}/(z − 0.5): y[k] = 0.5 y[k−1] + 0.5 u[k−3].
  const SampledStateSpace s = ToSampledStateSpace({{0.5}, {1.0, -0.5}, 0.1, 2});
  const std::vector<double> u(10, 1.0);
  const auto y = Simulate(s, u);
  double ref = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    ref = 0.5 * ref + (k >= 3 ? 0.5 : 0.0);
    EXPECT_NEAR(y[k], ref, 1e-15) << k;
  }
}

TEST(SampledStateSpace, SampledStepOfDelayedLagEqualsContinuousStepAtTheSamples) {
  // Step of k/(s + a) delayed by τ sampled exactly: y(t) = (k/a)(1 − e^{−a(t−τ)}) for t > τ.
  const double k = 2.0, a = 3.0, T = 0.05, tau = 0.137;
  const auto y = Simulate(Sample({{k}, {1.0, a}, tau}, T), std::vector<double>(40, 1.0));
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double t = i * T;
    EXPECT_NEAR(y[i], t > tau ? k / a * (1 - std::exp(-a * (t - tau))) : 0.0, 1e-14) << i;
  }
}

TEST(SampledStateSpace, UnityFeedbackSolvesAlgebraicLoop) {
  // L = 1 (static): y = r/2 every sample.
  const auto y = SimulateUnityFeedback(ToSampledStateSpace({{1.0}, {1.0}, 0.1, 0}), {1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(y[0], 0.5);
  EXPECT_DOUBLE_EQ(y[2], 1.5);
  // L = 0.5/(z − 1): closed loop y[k+1] = 0.5 y[k] + 0.5 r[k] → 1 − 0.5^k.
  const auto y2 = SimulateUnityFeedback(ToSampledStateSpace({{0.5}, {1.0, -1.0}, 0.1, 0}), std::vector<double>(8, 1.0));
  for (std::size_t i = 0; i < y2.size(); ++i) EXPECT_NEAR(y2[i], 1.0 - std::pow(0.5, i), 1e-15);
}

TEST(SampledStateSpace, TransferFunctionRoundTrip) {
  const DiscreteTransferFunction g{{0.3, 0.1}, {1.0, -1.1, 0.3}, 0.01, 2};
  const DiscreteTransferFunction back = ToDiscreteTransferFunction(ToSampledStateSpace(g));
  EXPECT_EQ(back.delay_samples, 2);
  for (double w : {1.0, 50.0, 300.0}) {
    EXPECT_NEAR(std::abs(EvaluateAtFrequency(back, w) - EvaluateAtFrequency(g, w)), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace dctsync::design
