#include "sim/plant/sleeve.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim::plant {

Sleeve::Sleeve(const SleeveParams& params, const DetentTable& detent)
    : detent_(detent),
      detent_segment_(detent.positions_m),
      mass_kg_(params.mass_kg),
      per_mass_(1.0 / params.mass_kg),
      friction_N_s_per_m_(params.dynamic_friction_N_s_per_m),
      sync_position_m_(params.sync_position_m),
      dogging_end_m_(params.dogging_end_m),
      end_stop_m_(params.end_stop_m),
      end_stop_stiffness_N_per_m_(params.end_stop_stiffness_N_per_m),
      min_blocking_slip_rad_per_s_(params.min_blocking_slip_rad_per_s) {
  // Unit-speed impact on the one-sided contact, ẍ = −ω_n²·x − 2σ·ẋ from x = 0, ẋ = 1, until the
  // contact force ω_n²·x + 2σ·ẋ reaches zero (it would pull next; before x returns to 0 when σ > 0).
  const double wn = std::sqrt(params.end_stop_stiffness_N_per_m / mass_kg_);
  const double sigma = 0.5 * params.end_stop_damping_N_s_per_m / mass_kg_;
  if (sigma < wn) {
    // x = e^(−σt)·sin(ω_d t)/ω_d: the peak at tan(ω_d t) = ω_d/σ, where sin(ω_d t) = ω_d/ω_n; the end at
    // (ω_n² − 2σ²)·sin(ω_d t) + 2σω_d·cos(ω_d t) = 0 (at ω_d t = π without damping).
    const double wd = std::sqrt((wn - sigma) * (wn + sigma));
    const double peak_angle = std::atan2(wd, sigma);
    const double end_angle = std::atan2(2.0 * sigma * wd, -(wn * wn - 2.0 * sigma * sigma));
    penetration_per_speed_s_ = std::exp(-sigma * peak_angle / wd) / wn;
    restitution_ = -std::exp(-sigma * end_angle / wd) * (std::cos(end_angle) - sigma / wd * std::sin(end_angle));
  } else if (sigma > wn) {
    // x = (e^(−λ₁t) − e^(−λ₂t))/(λ₂ − λ₁): the peak at e^((λ₂−λ₁)t) = λ₂/λ₁, the end at twice that time.
    const double root = std::sqrt((sigma - wn) * (sigma + wn));
    const double fast = sigma + root, slow = wn * wn / fast;
    const double peak_s = std::log1p(2.0 * root / slow) / (2.0 * root);
    penetration_per_speed_s_ = std::exp(-slow * peak_s) / fast;
    restitution_ = slow / fast * std::exp(-2.0 * slow * peak_s);
  } else {
    // Critical damping: x = t·e^(−σt), the peak at 1/σ, the end at 2/σ.
    penetration_per_speed_s_ = std::exp(-1.0) / sigma;
    restitution_ = std::exp(-2.0);
  }
  restitution_ = std::max(0.0, restitution_);
}

}  // namespace dctsync::sim::plant
