// The end-stop contact of the sleeve in closed form against an independent numerical solution.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/plant/sleeve.hpp"

namespace dctsync::sim::plant {
namespace {

// The contact m·ẍ = −k·x − c·ẋ from x = 0, ẋ = 1, by RK4 at 1/20000 of 1/ω_n until the contact force
// k·x + c·ẋ changes sign, that last step bisected to the sign change; returns {peak x, −ẋ at the end}.
std::pair<double, double> NumericalContact(double m, double k, double c) {
  const double h = 5e-5 / std::sqrt(k / m);
  auto rk4 = [&](double x, double v, double dt) {
    auto a = [&](double xx, double vv) { return -(k * xx + c * vv) / m; };
    const double a1 = a(x, v), v1 = v;
    const double a2 = a(x + 0.5 * dt * v1, v + 0.5 * dt * a1), v2 = v + 0.5 * dt * a1;
    const double a3 = a(x + 0.5 * dt * v2, v + 0.5 * dt * a2), v3 = v + 0.5 * dt * a2;
    const double a4 = a(x + dt * v3, v + dt * a3), v4 = v + dt * a3;
    return std::pair{x + dt / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4), v + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)};
  };
  double x = 0.0, v = 1.0, peak = 0.0;
  for (;;) {
    const auto [x1, v1] = rk4(x, v, h);
    if (k * x1 + c * v1 < 0.0 || x1 < 0.0) {
      double lo = 0.0, hi = h;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        const auto [xm, vm] = rk4(x, v, mid);
        (k * xm + c * vm < 0.0 || xm < 0.0 ? hi : lo) = mid;
      }
      return {peak, -rk4(x, v, lo).second};
    }
    x = x1;
    v = v1;
    peak = std::max(peak, x);
  }
}

TEST(SleeveEndStop, ClosedFormContactMatchesNumericalSolution) {
  // Undamped, lightly and heavily underdamped, near critical on both sides, critical, overdamped.
  const double m = 0.25, k = 1e8, critical = 2.0 * std::sqrt(k * m);
  for (double zeta : {0.0, 0.2, 0.7, 0.999, 1.0, 1.001, 3.0}) {
    SleeveParams p;
    p.mass_kg = m;
    p.end_stop_stiffness_N_per_m = k;
    p.end_stop_damping_N_s_per_m = zeta * critical;
    const Sleeve sleeve(p, p.detent);
    const auto [peak, restitution] = NumericalContact(m, k, zeta * critical);
    const double wn = std::sqrt(k / m);
    EXPECT_NEAR(sleeve.penetration_per_speed_s(), peak, 1e-8 / wn) << "zeta " << zeta;
    EXPECT_NEAR(sleeve.restitution(), restitution, 1e-8) << "zeta " << zeta;
  }
}

TEST(SleeveEndStop, UndampedContactReboundsFullyAndCriticalAtEMinus2) {
  SleeveParams p;
  p.end_stop_damping_N_s_per_m = 0.0;
  EXPECT_NEAR(Sleeve(p, p.detent).restitution(), 1.0, 1e-15);
  EXPECT_NEAR(Sleeve(p, p.detent).penetration_per_speed_s(), std::sqrt(p.mass_kg / p.end_stop_stiffness_N_per_m),
              1e-15);
  p.end_stop_damping_N_s_per_m = 2.0 * std::sqrt(p.end_stop_stiffness_N_per_m * p.mass_kg);
  EXPECT_NEAR(Sleeve(p, p.detent).restitution(), std::exp(-2.0), 1e-15);
}

}  // namespace
}  // namespace dctsync::sim::plant
