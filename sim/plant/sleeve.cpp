#include "sim/plant/sleeve.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim::plant {

Sleeve::Sleeve(const SleeveParams& params, const DetentTable& detent)
    : detent_(detent),
      mass_kg_(params.mass_kg),
      friction_N_s_per_m_(params.dynamic_friction_N_s_per_m),
      sync_position_m_(params.sync_position_m),
      dogging_start_m_(params.dogging_start_m),
      dogging_end_m_(params.dogging_end_m),
      end_stop_m_(params.end_stop_m),
      end_stop_stiffness_N_per_m_(params.end_stop_stiffness_N_per_m),
      min_blocking_slip_rad_per_s_(params.min_blocking_slip_rad_per_s) {
  // Unit-speed impact on the one-sided contact, RK4 at 1/4000 of 1/ω_n (error far below 1e-9).
  const double k = params.end_stop_stiffness_N_per_m / mass_kg_;
  const double c = params.end_stop_damping_N_s_per_m / mass_kg_;
  const double h = 0.25e-3 / std::sqrt(k);
  auto accel = [&](double x, double v) { return -k * x - c * v; };
  double x = 0.0, v = 1.0, peak = 0.0;
  for (int i = 0; i < 10'000'000 && x >= 0.0 && k * x + c * v >= 0.0; ++i) {
    const double a1 = accel(x, v), x1 = v;
    const double a2 = accel(x + 0.5 * h * x1, v + 0.5 * h * a1), x2 = v + 0.5 * h * a1;
    const double a3 = accel(x + 0.5 * h * x2, v + 0.5 * h * a2), x3 = v + 0.5 * h * a2;
    const double a4 = accel(x + h * x3, v + h * a3), x4 = v + h * a3;
    x += h / 6.0 * (x1 + 2.0 * x2 + 2.0 * x3 + x4);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    peak = std::max(peak, x);
  }
  penetration_per_speed_s_ = peak;
  restitution_ = std::max(0.0, -v);
}

}  // namespace dctsync::sim::plant
