// ZOH of a stiff, high-order integrating plant with a fractional delay: the transfer-function
// form must keep the exact low-frequency gain of the sampled state space (a regression: the
// numerator once came from differencing two characteristic polynomials and was 5% off).

#include <gtest/gtest.h>

#include "design/sampled_state_space.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

// Two masses coupled by a stiff spring, viscous friction, a valve lag and a 6.5 ms delay
// (coefficients spanning 12 decades, as the DCT transport model's).
TransferFunction StiffIntegratingPlant() {
  const Polynomial alpha{0.3, 300.0, 1e5}, beta{0.25, 200.0, 1e5}, gamma{100.0, 1e5};
  return {beta, (Polynomial{1e-3, 1.0} * (alpha * beta - gamma * gamma)).Trimmed(), 6.5e-3};
}

TEST(ZohHighOrder, ResidueAtZEqualsOneIsSlopeTimesSampleTime) {
  const TransferFunction g = StiffIntegratingPlant();
  const double T = 3.125e-3;
  const double b = 1.0 / 300.0;  // lim s·G(s) = k/(k(μ_a + μ_s)) with μ_a + μ_s = 300
  const DiscreteTransferFunction d = Discretize(g, T);
  // den = (z − 1)·q(z): the residue of G at z = 1 is num(1)/den'(1) and must be b·T exactly.
  EXPECT_NEAR(d.num(1.0) / d.den.Derivative()(1.0), b * T, 1e-9 * b * T);
}

TEST(ZohHighOrder, TransferFunctionAndSampledStateSpaceGiveTheSameSteps) {
  const TransferFunction g = StiffIntegratingPlant();
  const double T = 3.125e-3;
  const std::vector<double> u(400, 1.0);
  const auto exact = Simulate(Sample(g, T), u);
  const auto via_tf = Simulate(ToSampledStateSpace(Discretize(g, T)), u);
  ASSERT_EQ(exact.size(), via_tf.size());
  for (std::size_t k = 0; k < exact.size(); ++k) EXPECT_NEAR(via_tf[k], exact[k], 1e-9 * std::abs(exact.back())) << k;
}

}  // namespace
}  // namespace dctsync::design
