#pragma once
// Fork position sensor y_1 (thesis eq. 2.7): backlash L_b between fork and sleeve seen as an
// offset ±L_b/2 with the sign of the relative velocity, optional seeded white noise, then the
// sensor's resolution (quantisation to whole counts).

#include <random>

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The fork position sensor.
class PositionSensor {
 public:
  /// Builds the sensor from validated parameters.
  explicit PositionSensor(const SensorParams& params);

  /// Returns y_1 in m for the fork and sleeve motion; adds noise drawn from `rng` when given.
  double Measure(double fork_m, double fork_m_per_s, double sleeve_m_per_s, std::mt19937_64* rng) const;

 private:
  double backlash_m_;
  double resolution_m_;
  double noise_m_;
};

}  // namespace dctsync::sim::plant
