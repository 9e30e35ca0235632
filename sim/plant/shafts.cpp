#include "sim/plant/shafts.hpp"

namespace dctsync::sim::plant {

Shafts::Shafts(const ShaftParams& params, double oil_temperature_C, double output_speed_rad_per_s)
    : inertia_kg_m2_(params.input_inertia_kg_m2),
      per_inertia_(1.0 / params.input_inertia_kg_m2),
      output_speed_rad_per_s_(output_speed_rad_per_s),
      reference_positive_(params.gear_ratio_positive * output_speed_rad_per_s),
      reference_negative_(params.gear_ratio_negative * output_speed_rad_per_s),
      drag_(params.drag.CoefficientsAt(oil_temperature_C)) {}

}  // namespace dctsync::sim::plant
