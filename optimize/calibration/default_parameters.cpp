#include "optimize/calibration/default_parameters.hpp"

#include <algorithm>

namespace dctsync::optimize::calibration {

std::vector<sim::CalibrateParameterParams> DefaultParameters(const config::Config& base, bool open_loop, bool coast_down) {
  std::vector<sim::CalibrateParameterParams> set;
  // Bounds: the nominal times the thesis' ±50 % spread widened to a factor 0.3–3, since a
  // calibration must be able to find a plant the guesses got wrong; log-scaled, as such factors are.
  auto factor_range = [&](const char* path, double nominal) {
    set.push_back({path, 0.3 * nominal, 3.0 * nominal, true, std::nullopt, std::nullopt});
  };
  const auto& p = base.plant;
  if (open_loop) {
    factor_range("plant.hydraulics.delay_s", p.hydraulics.delay_s);
    factor_range("plant.hydraulics.valve_time_constant_s", p.hydraulics.valve_time_constant_s);
    factor_range("plant.fork.viscous_friction_N_s_per_m", p.fork.viscous_friction_N_s_per_m);
    factor_range("plant.sleeve.dynamic_friction_N_s_per_m", p.sleeve.dynamic_friction_N_s_per_m);
    // Coulomb up to the static friction (the rule f_coulomb <= f_static).
    set.push_back({"plant.fork.coulomb_friction_N", 0.0, p.fork.static_friction_N, false, std::nullopt, std::nullopt});
    // The detent table scaled whole: the magnitude (REFERENCE.md 30–150 N on a 120 N peak) and the
    // breakpoints (machined positions: ±10 %, the uncertainty set's range).
    set.push_back({"plant.sleeve.detent.forces_N", 0.25, 1.25, false, std::nullopt, std::nullopt});
    set.push_back({"plant.sleeve.detent.positions_m", 0.9, 1.1, false, std::nullopt, std::nullopt});
  }
  if (coast_down) {
    const auto& d = p.shafts.drag;
    factor_range("plant.shafts.drag.static_torque_N_m", d.static_torque_N_m);
    factor_range("plant.shafts.drag.viscous_coefficient_N_m_s", d.viscous_coefficient_N_m_s);
    factor_range("plant.shafts.drag.churning_coefficient", d.churning_coefficient);
    // ν(100 °C) below ν(40 °C) (the oil thins when hot).
    set.push_back({"plant.shafts.drag.viscosity_100C_mm2_per_s", 0.3 * d.viscosity_100C_mm2_per_s,
                   std::min(3.0 * d.viscosity_100C_mm2_per_s, 0.95 * d.viscosity_40C_mm2_per_s), true, std::nullopt,
                   std::nullopt});
  }
  return set;
}

}  // namespace dctsync::optimize::calibration
