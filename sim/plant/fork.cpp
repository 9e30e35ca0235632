#include "sim/plant/fork.hpp"

#include <algorithm>

namespace dctsync::sim::plant {

Fork::Fork(const ForkParams& params)
    : per_mass_(1.0 / params.mass_kg),
      viscous_N_s_per_m_(params.viscous_friction_N_s_per_m),
      static_N_(std::max(params.static_friction_N, params.coulomb_friction_N)),
      coulomb_N_(params.coulomb_friction_N) {}

double Fork::Friction(const PlantModes& mode, double velocity_m_per_s, double other_N) const {
  if (mode.fork == ForkMode::kStuck) return -other_N;  // static friction takes the whole load
  return -mode.fork_direction * coulomb_N_ - viscous_N_s_per_m_ * velocity_m_per_s;
}

double Fork::Acceleration(const PlantModes& mode, double velocity_m_per_s, double other_N) const {
  if (mode.fork == ForkMode::kStuck) return 0.0;
  return (other_N + Friction(mode, velocity_m_per_s, other_N)) * per_mass_;
}

}  // namespace dctsync::sim::plant
