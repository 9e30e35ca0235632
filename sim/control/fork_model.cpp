#include "sim/control/fork_model.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim {

double ForkModel::Friction(double velocity, double other) const {
  if (std::abs(velocity) < standstill_speed_m_per_s) {
    const double sign = other > 0 ? 1.0 : (other < 0 ? -1.0 : 0.0);
    return -sign * std::min(static_friction_N, std::abs(other));
  }
  return velocity > 0 ? -coulomb_friction_N : coulomb_friction_N;
}

}  // namespace dctsync::sim
