// The closed-form free sleeve and fork (sim/plant/free_sleeve.hpp) against a fine RK4 of their ODE,
// on sloped and flat detent segments (the flat ones have the rigid mode λ = 0), with the fork sliding
// either way or stuck, a lagging piston force, and at the valve-lag resonance λ = −1/a_h.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "sim/plant/free_sleeve.hpp"

namespace dctsync::sim::plant {
namespace {

using State = std::array<double, 4>;  // l_f, v_f, l_s, v_s

struct Case {
  ForkParams fork;
  CouplingParams coupling;
  SleeveParams sleeve;
  HydraulicsParams hydraulics;
};

// RK4 at 1e-7 s of eqs. 2.2–2.10 for the free sleeve with the detent table (interpolated directly).
State Integrate(const Case& c, double t_end, State y, int direction, double constant_N, double decaying_N) {
  const double dt = 1e-7;
  auto rates = [&](double t, const State& z) {
    const double coupling = c.coupling.stiffness_N_per_m * (z[0] - z[2]) + c.coupling.damping_N_s_per_m * (z[1] - z[3]);
    const double piston = constant_N + decaying_N * std::exp(-t / c.hydraulics.valve_time_constant_s);
    const double fork = direction == 0 ? 0.0
                                       : (piston - coupling - direction * c.fork.coulomb_friction_N -
                                          c.fork.viscous_friction_N_s_per_m * z[1]) / c.fork.mass_kg;
    const double sleeve = (coupling - c.sleeve.dynamic_friction_N_s_per_m * z[3] + c.sleeve.detent.ForceAt(z[2])) /
                          c.sleeve.mass_kg;
    return State{direction == 0 ? 0.0 : z[1], fork, z[3], sleeve};
  };
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    auto add = [&](const State& r, double s) { return State{y[0] + s * r[0], y[1] + s * r[1], y[2] + s * r[2], y[3] + s * r[3]}; };
    const State k1 = rates(t, y), k2 = rates(t + dt / 2, add(k1, dt / 2)), k3 = rates(t + dt / 2, add(k2, dt / 2));
    const State k4 = rates(t + dt, add(k3, dt));
    for (int j = 0; j < 4; ++j) y[j] += dt / 6 * (k1[j] + 2 * (k2[j] + k3[j]) + k4[j]);
  }
  return y;
}

void ExpectMatches(const Case& c, double t, const State& start, int direction, double constant_N, double decaying_N) {
  const FreeSleeve free(c.fork, c.coupling, c.sleeve.mass_kg, c.sleeve.dynamic_friction_N_s_per_m, c.sleeve.detent,
                        c.hydraulics);
  const std::size_t segment = free.Segment(start[2]);
  ASSERT_TRUE(free.available_at(start[2], direction != 0));
  const FreeSleeve::Motion m = free.After(segment, direction, t, std::exp(-t / c.hydraulics.valve_time_constant_s),
                                          start[0], start[1], start[2], start[3], constant_N, decaying_N, 0.0);
  const State ref = Integrate(c, t, start, direction, constant_N, decaying_N);
  // The sleeve must not have left the segment, else the reference follows another slope.
  ASSERT_GE(ref[2], free.lower_m(segment));
  ASSERT_LT(ref[2], free.upper_m(segment));
  EXPECT_NEAR(m.fork_position_m, ref[0], 1e-12);
  EXPECT_NEAR(m.fork_velocity_m_per_s, ref[1], 1e-9);
  EXPECT_NEAR(m.sleeve_position_m, ref[2], 1e-12);
  EXPECT_NEAR(m.sleeve_velocity_m_per_s, ref[3], 1e-9);
}

TEST(FreeSleeve, SegmentsFollowTheDetentTableWithHalfOpenBounds) {
  const Case c;
  const FreeSleeve free(c.fork, c.coupling, c.sleeve.mass_kg, c.sleeve.dynamic_friction_N_s_per_m, c.sleeve.detent,
                        c.hydraulics);
  const std::vector<double>& p = c.sleeve.detent.positions_m;
  EXPECT_EQ(free.Segment(p.front() - 1e-3), 0u);
  EXPECT_EQ(free.Segment(p.front()), 1u);
  EXPECT_EQ(free.Segment(p.back()), p.size());
  for (std::size_t i = 1; i < p.size(); ++i) {
    const std::size_t s = free.Segment(0.5 * (p[i - 1] + p[i]));
    EXPECT_EQ(free.lower_m(s), p[i - 1]);
    EXPECT_EQ(free.upper_m(s), p[i]);
  }
}

TEST(FreeSleeve, SlidingForkOnASlopedSegmentMatchesRk4) {
  // 0.8–3.0 mm is flat in the default table; 0.3–0.8 mm rises from −40 to −30 N.
  ExpectMatches(Case{}, 2e-3, {0.55e-3, 0.02, 0.5e-3, 0.0}, 1, 30.0, -15.0);
}

TEST(FreeSleeve, SlidingForkOnAFlatSegmentDriftsAsRk4) {
  // The rigid mode (λ = 0): a net constant force accelerates fork and sleeve together.
  ExpectMatches(Case{}, 3e-3, {1.25e-3, 0.0, 1.2e-3, 0.05}, 1, 40.0, 30.0);
}

TEST(FreeSleeve, StuckForkHoldsTheSleeveOnItsSpringAsRk4) {
  ExpectMatches(Case{}, 3e-3, {4.0e-3, 0.0, 3.9e-3, -0.02}, 0, 0.0, 0.0);
}

TEST(FreeSleeve, SoftUnderdampedCouplingMatchesRk4) {
  // Complex modes: a soft, lightly damped coupling with little viscous friction oscillates (ζ ≈ 0.01).
  Case c;
  c.coupling.stiffness_N_per_m = 2e4;
  c.coupling.damping_N_s_per_m = 5.0;
  c.fork.viscous_friction_N_s_per_m = 1.0;
  c.sleeve.dynamic_friction_N_s_per_m = 1.0;
  ExpectMatches(c, 3e-3, {1.5e-3, 0.1, 1.4e-3, 0.0}, 1, 20.0, 10.0);
}

TEST(FreeSleeve, ValveLagResonanceMatchesRk4) {
  // On a flat segment the sliding pair's slow eigenvalue lies near −(μ_a,vf + μ_s,df)/(m_f + m_s) (the
  // pair coasting against viscous friction); a_h = 1/that rate puts λ + 1/a_h near zero, where the
  // lagging force's term resonates and φ₁ takes its series.
  Case c;
  const double drift_rate = (c.fork.viscous_friction_N_s_per_m + c.sleeve.dynamic_friction_N_s_per_m) /
                            (c.fork.mass_kg + c.sleeve.mass_kg);
  c.hydraulics.valve_time_constant_s = 1.0 / drift_rate;
  ExpectMatches(c, 3e-3, {1.15e-3, 0.0, 1.1e-3, 0.0}, 1, 40.0, 20.0);
}

}  // namespace
}  // namespace dctsync::sim::plant
