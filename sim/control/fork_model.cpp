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

ForkModel MakeForkModel(const PlantParams& nominal, const ControllerParams& params) {
  ForkModel m;
  switch (params.observer.detent_compensation) {
    case DetentCompensation::kModel: m.detent = nominal.sleeve.detent; break;
    case DetentCompensation::kTable: m.detent = params.observer.detent_table; break;
    case DetentCompensation::kNone: break;
  }
  m.mass_kg = nominal.fork.mass_kg + nominal.sleeve.mass_kg;
  m.viscous_N_s_per_m = nominal.fork.viscous_friction_N_s_per_m + nominal.sleeve.dynamic_friction_N_s_per_m;
  m.static_friction_N = nominal.fork.static_friction_N;
  m.coulomb_friction_N = nominal.fork.coulomb_friction_N;
  m.area_1_m2 = nominal.hydraulics.area_1_m2;
  m.area_2_m2 = nominal.hydraulics.area_2_m2;
  m.standstill_speed_m_per_s = params.observer.standstill_speed_m_per_s;
  m.sample_time_s = params.sample_time_s;
  return m;
}

}  // namespace dctsync::sim
