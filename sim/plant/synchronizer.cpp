#include "sim/plant/synchronizer.hpp"

#include <cmath>

namespace dctsync::sim::plant {

Synchronizer::Synchronizer(const SynchronizerParams& params)
    : gain_m_(params.cone_mean_radius_m * params.cone_friction * params.friction_surfaces /
              std::sin(params.cone_half_angle_deg * M_PI / 180.0)) {}

}  // namespace dctsync::sim::plant
