#include "sim/plant/position_sensor.hpp"

#include <cmath>

namespace dctsync::sim::plant {

PositionSensor::PositionSensor(const SensorParams& params)
    : backlash_m_(params.backlash_m), resolution_m_(params.resolution_m), noise_m_(params.position_noise_m) {}

double PositionSensor::Measure(double fork_m, double fork_m_per_s, double sleeve_m_per_s,
                               std::mt19937_64* rng) const {
  const double relative = fork_m_per_s - sleeve_m_per_s;
  double y = fork_m + (relative > 0.0 ? 0.5 : relative < 0.0 ? -0.5 : 0.0) * backlash_m_;
  if (rng && noise_m_ > 0.0) y += std::normal_distribution<double>(0.0, noise_m_)(*rng);
  return resolution_m_ > 0.0 ? resolution_m_ * std::round(y / resolution_m_) : y;
}

}  // namespace dctsync::sim::plant
