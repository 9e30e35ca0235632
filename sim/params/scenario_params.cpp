#include "sim/params/scenario_params.hpp"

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

PlantParams TruthFactors::ApplyTo(const PlantParams& nominal) const {
  PlantParams p = nominal;
  p.hydraulics.delay_s *= actuator_delay;
  p.hydraulics.valve_time_constant_s *= valve_time_constant;
  p.fork.viscous_friction_N_s_per_m *= fork_viscous_friction;
  p.fork.coulomb_friction_N *= fork_coulomb_friction;
  p.fork.static_friction_N *= fork_static_friction;
  p.coupling.stiffness_N_per_m *= coupling_stiffness;
  p.coupling.damping_N_s_per_m *= coupling_damping;
  p.sleeve.dynamic_friction_N_s_per_m *= sleeve_dynamic_friction;
  p.synchronizer.cone_friction *= cone_friction;
  return p;
}

void ScenarioParams::Check(const config::Checker& c) const {
  for (std::size_t i = 1; i < gear_requests.size(); ++i)
    c.Require(gear_requests[i].time_s > gear_requests[i - 1].time_s,
              ("gear_requests[" + std::to_string(i) + "].time_s").c_str(), gear_requests[i].time_s, "s",
              "must be > gear_requests[" + std::to_string(i - 1) + "].time_s (schedule strictly increasing)");
}

}  // namespace dctsync::sim
