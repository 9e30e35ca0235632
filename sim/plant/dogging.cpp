#include "sim/plant/dogging.hpp"

#include <cmath>

namespace dctsync::sim::plant {

Dogging::Dogging(const SleeveParams& params, double input_inertia_kg_m2)
    : start_m_(params.dogging_start_m),
      end_m_(params.dogging_end_m),
      sleeve_mass_kg_(params.mass_kg),
      input_inertia_kg_m2_(input_inertia_kg_m2) {
  const double beta = params.dogging.chamfer_angle_deg * M_PI / 180.0;
  // β = 90° is a knife edge: cos β = 0 gives k = 0 exactly.
  turn_rad_per_m_ = std::cos(beta) / (params.dogging.spline_radius_m * std::sin(beta));
  reflected_mass_kg_ = input_inertia_kg_m2_ * turn_rad_per_m_ * turn_rad_per_m_;
  effective_mass_kg_ = sleeve_mass_kg_ + reflected_mass_kg_;
}

double Dogging::SpeedAfterTouch(double outward_m_per_s, double flank_slip_rad_per_s) const {
  return (sleeve_mass_kg_ * outward_m_per_s + input_inertia_kg_m2_ * turn_rad_per_m_ * flank_slip_rad_per_s) /
         effective_mass_kg_;
}

}  // namespace dctsync::sim::plant
