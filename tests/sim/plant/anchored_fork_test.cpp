// The closed-form fork against a held sleeve (sim/plant/anchored_fork.hpp) against a fine RK4 of its ODE.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "sim/plant/anchored_fork.hpp"

namespace dctsync::sim::plant {
namespace {

struct Reference {
  double position_m, velocity_m_per_s, coupling_impulse_N_s;
};

// RK4 at 1e-7 s of m·ẍ = F_0 + F_1·e^(−t/a) − k·(x − l_s) − c·ẋ − μ·ẋ − d·f_c, with ∫F_fs dt alongside.
Reference Integrate(const ForkParams& f, const CouplingParams& c, const HydraulicsParams& h, double t_end, double x0,
                    double v0, double sleeve, int direction, double constant_N, double decaying_N) {
  const double dt = 1e-7;
  auto rates = [&](double t, const std::array<double, 3>& y) {
    const double coupling = c.stiffness_N_per_m * (y[0] - sleeve) + c.damping_N_s_per_m * y[1];
    const double piston = constant_N + decaying_N * std::exp(-t / h.valve_time_constant_s);
    const double force = piston - coupling - direction * f.coulomb_friction_N - f.viscous_friction_N_s_per_m * y[1];
    return std::array<double, 3>{y[1], force / f.mass_kg, coupling};
  };
  std::array<double, 3> y{x0, v0, 0.0};
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    auto add = [&](const std::array<double, 3>& r, double s) {
      return std::array<double, 3>{y[0] + s * r[0], y[1] + s * r[1], y[2] + s * r[2]};
    };
    const auto k1 = rates(t, y), k2 = rates(t + dt / 2, add(k1, dt / 2)), k3 = rates(t + dt / 2, add(k2, dt / 2));
    const auto k4 = rates(t + dt, add(k3, dt));
    for (int j = 0; j < 3; ++j) y[j] += dt / 6 * (k1[j] + 2 * (k2[j] + k3[j]) + k4[j]);
  }
  return {y[0], y[1], y[2]};
}

void ExpectClosedFormMatches(const ForkParams& f, const CouplingParams& c, const HydraulicsParams& h) {
  const AnchoredFork fork(f, c, h);
  ASSERT_TRUE(fork.available());
  const double t = 2.5e-3, sleeve = 3e-3, x0 = 3.1e-3, v0 = -0.05, constant_N = 150.0, decaying_N = -60.0;
  for (int direction : {1, -1}) {
    const Reference r = Integrate(f, c, h, t, x0, v0, sleeve, direction, constant_N, decaying_N);
    // The kernel of the whole step, and the one doubled from half the step, as the plant builds it.
    const AnchoredFork::Kernel direct = fork.KernelOf(t, std::exp(-t / h.valve_time_constant_s));
    const AnchoredFork::Kernel doubled =
        fork.Doubled(fork.KernelOf(0.5 * t, std::exp(-0.5 * t / h.valve_time_constant_s)), direct.decay);
    for (const AnchoredFork::Kernel& k : {direct, doubled}) {
      const AnchoredFork::Motion m = fork.After(k, x0, v0, sleeve, direction, constant_N, decaying_N);
      EXPECT_NEAR(m.position_m, r.position_m, 1e-12);
      EXPECT_NEAR(m.velocity_m_per_s, r.velocity_m_per_s, 1e-9);
      EXPECT_NEAR(m.coupling_impulse_N_s, r.coupling_impulse_N_s, 1e-9);
    }
  }
}

TEST(AnchoredForkClosedForm, OverdampedDefaults) { ExpectClosedFormMatches({}, {}, {}); }

TEST(AnchoredForkClosedForm, Underdamped) {
  CouplingParams c;
  c.damping_N_s_per_m = 100.0;  // ζ ≈ 0.29
  ExpectClosedFormMatches({}, c, {});
}

TEST(AnchoredForkClosedForm, CriticallyDamped) {
  // C = c_fs + μ_a,vf = 2·√(k·m): δ = 0, the kernel is e^(st)·(1, t).
  ForkParams f;
  CouplingParams c;
  c.damping_N_s_per_m = 2.0 * std::sqrt(c.stiffness_N_per_m * f.mass_kg) - f.viscous_friction_N_s_per_m;
  ExpectClosedFormMatches(f, c, {});
}

TEST(AnchoredForkClosedForm, ResonantLagLeftToRk4) {
  // k chosen so that −1/a_h is a root of m·λ² + C·λ + k: the particular solution does not exist.
  ForkParams f;
  CouplingParams c;
  HydraulicsParams h;
  const double a = h.valve_time_constant_s, damping = c.damping_N_s_per_m + f.viscous_friction_N_s_per_m;
  c.stiffness_N_per_m = damping / a - f.mass_kg / (a * a);
  EXPECT_FALSE(AnchoredFork(f, c, h).available());
}

}  // namespace
}  // namespace dctsync::sim::plant
