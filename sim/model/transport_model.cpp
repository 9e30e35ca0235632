#include "sim/model/transport_model.hpp"

#include <cstddef>

#include "design/zoh.hpp"
#include "sim/params/memo.hpp"

namespace dctsync::sim {

namespace {

// What the loop plant depends on.
struct LoopPlantKey {
  design::TransferFunction model;
  double sample_time_s;
  int control_delay_samples;
  bool operator==(const LoopPlantKey& o) const {
    return model.num == o.model.num && model.den == o.model.den && model.input_delay_s == o.model.input_delay_s &&
           sample_time_s == o.sample_time_s && control_delay_samples == o.control_delay_samples;
  }
};

// Distinct loop plants kept (a tuning or a sweep over controller parameters needs one per sample time).
constexpr std::size_t kKeptLoopPlants = 64;

}  // namespace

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

design::DiscreteTransferFunction TransportLoopPlant(const PlantParams& plant, double sample_time_s,
                                                   int control_delay_samples) {
  static Memo<LoopPlantKey, design::DiscreteTransferFunction> kept(kKeptLoopPlants);
  return *kept.Get({TransportModel(plant), sample_time_s, control_delay_samples}, [](const LoopPlantKey& key) {
    design::DiscreteTransferFunction loop_plant = design::Discretize(key.model, key.sample_time_s);
    loop_plant.delay_samples += key.control_delay_samples;
    return loop_plant;
  });
}

IntegratingApproximation ApproximateTransport(const PlantParams& plant, double control_delay_s) {
  const double viscous = plant.fork.viscous_friction_N_s_per_m + plant.sleeve.dynamic_friction_N_s_per_m;
  return {1.0 / viscous, plant.hydraulics.delay_s + control_delay_s};
}

}  // namespace dctsync::sim
