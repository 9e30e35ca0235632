#include "optimize/calibration/calibrated_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "optimize/tuning/design_vector.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/json_path.hpp"

namespace dctsync::optimize::calibration {

namespace {

// The plant leaf each truth factor of the uncertainty set multiplies (the factors without a single
// leaf, such as the drag's overall scale, are not listed).
const std::vector<std::pair<const char*, const char*>>& FactorLeaves() {
  static const std::vector<std::pair<const char*, const char*>> leaves = {
      {"actuator_delay", "plant.hydraulics.delay_s"},
      {"valve_time_constant", "plant.hydraulics.valve_time_constant_s"},
      {"fork_viscous_friction", "plant.fork.viscous_friction_N_s_per_m"},
      {"fork_coulomb_friction", "plant.fork.coulomb_friction_N"},
      {"fork_static_friction", "plant.fork.static_friction_N"},
      {"coupling_stiffness", "plant.coupling.stiffness_N_per_m"},
      {"coupling_damping", "plant.coupling.damping_N_s_per_m"},
      {"sleeve_dynamic_friction", "plant.sleeve.dynamic_friction_N_s_per_m"},
      {"cone_friction", "plant.synchronizer.cone_friction"},
      {"fork_mass", "plant.fork.mass_kg"},
      {"sleeve_mass", "plant.sleeve.mass_kg"},
      {"input_inertia", "plant.shafts.input_inertia_kg_m2"},
      {"detent_force", "plant.sleeve.detent.forces_N"},
      {"detent_position", "plant.sleeve.detent.positions_m"},
      {"drag_viscosity_100C", "plant.shafts.drag.viscosity_100C_mm2_per_s"}};
  return leaves;
}

}  // namespace

std::vector<UncertainParameter> NarrowToCalibration(std::vector<UncertainParameter> set, const config::Config& nominal,
                                                    const config::Json& calibrate_json, const std::string& source) {
  if (!calibrate_json.is_object() || !calibrate_json.contains("estimates") || !calibrate_json.at("estimates").is_object())
    throw config::InputError("tune.uncertainty_from = \"" + source + "\"; has no \"estimates\" object: not a calibrate.json");
  const config::Json& estimates = calibrate_json.at("estimates");
  const config::Json dump = config::WriteJson(nominal);
  for (auto& p : set) {
    std::string leaf = p.absolute ? p.path : "";
    for (const auto& [factor, path] : FactorLeaves())
      if (!p.absolute && p.name == factor) leaf = path;
    if (leaf.empty() || !estimates.contains(leaf)) continue;
    const config::Json& e = estimates.at(leaf);
    if (!e.value("identifiable", false) || !e.contains("ci95") || !e.at("ci95").is_array() || e.at("ci95").size() != 2) continue;
    const double low = e.at("ci95")[0].get<double>(), high = e.at("ci95")[1].get<double>();
    const config::Json& value = dump.at(config::PointerOfPath(leaf));
    const double reference = p.absolute ? 1.0 : value.is_number() ? value.get<double>() : e.at("value").get<double>();
    if (!(reference > 0.0) || !std::isfinite(low) || !std::isfinite(high)) continue;
    p.low = p.absolute ? std::max(0.0, low) : low / reference;
    p.high = high / reference;
    p.reason = "the 95 % interval of " + leaf + " in " + source;
  }
  return set;
}

}  // namespace dctsync::optimize::calibration
