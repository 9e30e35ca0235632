// G_t(s) of eq. 3.5 against the thesis' printed expansion of A_t(s) and its low-frequency limit.

#include "sim/model/transport_model.hpp"

#include <gtest/gtest.h>

namespace dctsync::sim {
namespace {

TEST(TransportModel, DenominatorEqualsPrintedExpansionOfEquation35) {
  PlantParams p;
  const double m_f = p.fork.mass_kg, m_s = p.sleeve.mass_kg, mu_a = p.fork.viscous_friction_N_s_per_m,
               mu_s = p.sleeve.dynamic_friction_N_s_per_m, k = p.coupling.stiffness_N_per_m,
               c = p.coupling.damping_N_s_per_m, a_h = p.hydraulics.valve_time_constant_s;
  // Eq. 3.5 as printed: A_t = s(m_f m_s s³ + (c(m_f+m_s) + m_f μ_s + m_s μ_a) s² +
  //   (k(m_s+m_f) + c(μ_a+μ_s) + μ_s μ_a) s + k(μ_a+μ_s)).
  const std::vector<double> printed = {m_f * m_s, c * (m_f + m_s) + m_f * mu_s + m_s * mu_a,
                                       k * (m_s + m_f) + c * (mu_a + mu_s) + mu_s * mu_a, k * (mu_a + mu_s), 0.0};
  const design::Polynomial expected = design::Polynomial{a_h, 1.0} * design::Polynomial(printed);
  const auto g = TransportModel(p);
  const auto got = g.den.Descending(), want = expected.Descending();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * std::abs(want[i]) + 1e-300);
  const auto num = g.num.Descending();
  ASSERT_EQ(num.size(), 3u);
  EXPECT_DOUBLE_EQ(num[0], m_s);
  EXPECT_DOUBLE_EQ(num[1], c + mu_s);
  EXPECT_DOUBLE_EQ(num[2], k);
  EXPECT_DOUBLE_EQ(g.input_delay_s, p.hydraulics.delay_s);
}

TEST(TransportModel, LowFrequencySlopeIsInverseTotalViscousFriction) {
  // s·G_t(s) → k/(k(μ_a+μ_s)) = 1/(μ_a+μ_s) as s → 0: the b of eq. 4.9.
  PlantParams p;
  const auto g = TransportModel(p);
  const std::complex<double> s(0.0, 1e-6);
  const double slope = std::abs(s * design::Evaluate(g, s));
  const auto approx = ApproximateTransport(p, 3.125e-3);
  EXPECT_NEAR(slope, approx.b_m_per_N_s, 1e-6 * approx.b_m_per_N_s);
  EXPECT_NEAR(approx.b_m_per_N_s, 1.0 / 300.0, 1e-15);
  EXPECT_DOUBLE_EQ(approx.L_s, 6.5e-3 + 3.125e-3);
}

}  // namespace
}  // namespace dctsync::sim
