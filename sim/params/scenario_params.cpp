#include "sim/params/scenario_params.hpp"

#include <algorithm>

namespace dctsync::sim {

void PressureProfile::Check(const config::Checker& c) const {
  c.RequireThat(!t_s.empty(), "t_s", "needs at least one point");
  c.RequireThat(p1_req_Pa.size() == t_s.size(), "p1_req_Pa",
                "has " + std::to_string(p1_req_Pa.size()) + " values but t_s has " + std::to_string(t_s.size()) +
                    "; must be the same length");
  c.RequireThat(p2_req_Pa.size() == t_s.size(), "p2_req_Pa",
                "has " + std::to_string(p2_req_Pa.size()) + " values but t_s has " + std::to_string(t_s.size()) +
                    "; must be the same length");
  for (std::size_t i = 1; i < t_s.size(); ++i)
    c.Require(t_s[i] > t_s[i - 1], ("t_s[" + std::to_string(i) + "]").c_str(), t_s[i], "s",
              "must be > t_s[" + std::to_string(i - 1) + "] (times strictly increasing)");
}

PlantParams TruthParams::ApplyTo(const PlantParams& nominal) const {
  const TruthFactors& f = factors;
  PlantParams p = nominal;
  p.hydraulics.delay_s *= f.actuator_delay;
  p.hydraulics.valve_time_constant_s *= f.valve_time_constant;
  p.fork.viscous_friction_N_s_per_m *= f.fork_viscous_friction;
  p.fork.coulomb_friction_N *= f.fork_coulomb_friction;
  p.fork.static_friction_N *= f.fork_static_friction;
  p.fork.mass_kg *= f.fork_mass;
  p.coupling.stiffness_N_per_m *= f.coupling_stiffness;
  p.coupling.damping_N_s_per_m *= f.coupling_damping;
  p.sleeve.dynamic_friction_N_s_per_m *= f.sleeve_dynamic_friction;
  p.sleeve.mass_kg *= f.sleeve_mass;
  if (detent) p.sleeve.detent = *detent;
  for (double& x : p.sleeve.detent.positions_m) x *= f.detent_position;
  for (double& force : p.sleeve.detent.forces_N) force *= f.detent_force;
  p.synchronizer.cone_friction *= f.cone_friction;
  p.shafts.input_inertia_kg_m2 *= f.input_inertia;
  auto& drag = p.shafts.drag;
  drag.static_torque_N_m *= f.drag;
  drag.viscous_coefficient_N_m_s *= f.drag;
  drag.churning_coefficient *= f.drag;
  drag.viscosity_100C_mm2_per_s *= f.drag_viscosity_100C;
  return p;
}

namespace {

// Every leaf path under `prefix` of the JSON object `j` ("plant.fork.mass_kg", ...).
void LeafPaths(const config::Json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (!j.is_object()) {
    out.push_back(prefix);
    return;
  }
  for (const auto& [key, value] : j.items()) LeafPaths(value, config::JoinPath(prefix, key), out);
}

}  // namespace

void CheckTruePlant(const PlantParams& nominal, const TruthParams& truth, const config::SourceMap& sources) {
  // Table 5.1's case 1 scales f_a,coulomb by 1.4 and f_a,static by 0.87 (7 N against 6.96 N): the
  // fork then breaks away at the larger of the two (sim/plant/fork.cpp), which is what is checked.
  const PlantParams true_plant = truth.ApplyTo(nominal);
  PlantParams checked = true_plant;
  checked.fork.static_friction_N = std::max(checked.fork.static_friction_N, checked.fork.coulomb_friction_N);
  try {
    config::Validate(checked, "plant", {});
    return;
  } catch (const config::InputError&) {
    // Broken: validated again below with the sources that name who made each leaf what it is.
  }
  // Who made the truth what it is: every source of a scenario.truth field (a scenario, a file, --set).
  std::string truth_sources;
  for (const auto& [path, source] : sources)
    if (path.rfind("scenario.truth.", 0) == 0 && truth_sources.find(source) == std::string::npos)
      truth_sources += (truth_sources.empty() ? "" : ", ") + source;
  if (truth_sources.empty()) truth_sources = "built-in default scenario.truth";
  // A true leaf's source is the nominal leaf's source (when the user set it) and the truth's.
  std::vector<std::string> leaves;
  LeafPaths(config::WriteJson(true_plant), "plant", leaves);
  config::SourceMap true_sources;
  for (const auto& leaf : leaves) {
    const auto given = sources.find(leaf);
    true_sources[leaf] = (given == sources.end() ? "" : given->second + " and ") + truth_sources;
  }
  try {
    config::Validate(checked, "plant", true_sources);
  } catch (const config::InputError& e) {
    throw config::InputError(std::string(e.what()) +
                             " (in the true plant: plant with scenario.truth applied, as the scenario simulates it)");
  }
}

void ScenarioParams::Check(const config::Checker& c) const {
  for (std::size_t i = 1; i < gear_requests.size(); ++i)
    c.Require(gear_requests[i].time_s > gear_requests[i - 1].time_s,
              ("gear_requests[" + std::to_string(i) + "].time_s").c_str(), gear_requests[i].time_s, "s",
              "must be > gear_requests[" + std::to_string(i - 1) + "].time_s (schedule strictly increasing)");
}

}  // namespace dctsync::sim
