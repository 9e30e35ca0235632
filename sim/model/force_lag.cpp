#include "sim/model/force_lag.hpp"

namespace dctsync::sim {

double PressureToSyncForceLag(const PlantParams& plant) {
  // For G = N/D with G(0) = 1 the first moment is D'(0)/D(0) − N'(0)/N(0): (μ + c)/k − c/k = μ/k.
  return plant.hydraulics.valve_time_constant_s +
         plant.fork.viscous_friction_N_s_per_m / plant.coupling.stiffness_N_per_m;
}

double IdentifiedForceDelay(const PlantParams& plant, const ControllerParams& controller) {
  return plant.hydraulics.delay_s + controller.control_delay_samples * controller.sample_time_s +
         PressureToSyncForceLag(plant);
}

}  // namespace dctsync::sim
