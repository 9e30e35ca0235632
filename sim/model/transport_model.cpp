#include "sim/model/transport_model.hpp"

namespace dctsync::sim {

design::TransferFunction TransportModel(const PlantParams& plant) {
  const double m_f = plant.fork.mass_kg, m_s = plant.sleeve.mass_kg;
  const double mu_a = plant.fork.viscous_friction_N_s_per_m, mu_s = plant.sleeve.dynamic_friction_N_s_per_m;
  const double k = plant.coupling.stiffness_N_per_m, c = plant.coupling.damping_N_s_per_m;
  const design::Polynomial alpha{m_f, mu_a + c, k};
  const design::Polynomial beta{m_s, c + mu_s, k};
  const design::Polynomial gamma{c, k};
  const design::Polynomial a_t = alpha * beta - gamma * gamma;
  const design::Polynomial valve{plant.hydraulics.valve_time_constant_s, 1.0};
  // αβ − γ² has no constant term (k² − k² = 0): the free integrator of the transport motion.
  return {beta, (valve * a_t).Trimmed(), plant.hydraulics.delay_s};
}

IntegratingApproximation ApproximateTransport(const PlantParams& plant, double control_delay_s) {
  const double viscous = plant.fork.viscous_friction_N_s_per_m + plant.sleeve.dynamic_friction_N_s_per_m;
  return {1.0 / viscous, plant.hydraulics.delay_s + control_delay_s};
}

}  // namespace dctsync::sim
