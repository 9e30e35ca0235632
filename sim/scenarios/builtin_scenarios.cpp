#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim {

namespace {
// Name, description, JSON patch onto the baseline. examples/scenarios/<name>.json holds the same
// patch with scenario.name and scenario.description filled in (tests/sim/closed_loop checks it).
struct ScenarioText {
  const char* name;
  const char* summary;
  const char* patch;
};

// Chapter 5, in its order. Cold cases (5.2): positive gear requested at 0 s, 10 degC. 5.2 gives
// them by the slip the synchronization starts from, ±30 rad/s (5.1 quotes its slips there too):
// at 10 degC the drag (≈1.5 N m, ≈500 rad/s² on J_i) changes the slip by ≈27 rad/s in the 52 ms
// the sleeve needs to reach l_synch, so ±30 rad/s at the request would arrive as ≈+4 rad/s, below
// the 20 rad/s that blocks, and there would be no synchronization, where fig. 5.5 shows one. The
// scenario is a physical initial condition: ω_i(0) was solved once, backwards through the drag
// from the thesis controller's arrival (closed_loop::InitialSlipForSlipAtSyncStart, i.e.
// scenario.slip_at_sync_start_rad_per_s = ±30), and is stored as the initial slip (+56.977 /
// -6.637 rad/s), so a candidate controller that moves the sleeve more slowly meets more drag loss
// on the way, as a real shift would (tests/sim/closed_loop/engagement_quality_test.cpp re-solves it).
// fig. 5.4 ends before 0.6 s.
// detent_wrong (5.4): the compensation uses a table that differs from the plant's in magnitude and
// break points (fig. 5.7): a weaker pull near neutral (the sleeve sticks there until the integral
// enters), a pull over-estimated by 20 N (-50 against -30 N) in the synchronization position, the
// rise towards the end stop starting 0.3 mm earlier, 70 N from 5 to 6.5 mm falling to 30 N at the
// end stop, where the plant's holds 120 N from 5.5 mm. The synchronization time then follows the
// force the estimate adds or steals at l_synch (5.4, fig. 5.8): with the pull estimated at -25 N
// (5 N stolen) this case synchronized 38 ms faster than detent_none (30 N stolen), at -40 N 48 ms,
// at -50 N 59 ms, at -60 N 70 ms (thesis ≈80 ms). Both detent cases use f_ss = 150 N, f_end = 100
// N as 5.4 states. Parameter variations (5.5): table 5.1 factors on the plant truth, the
// controller unchanged, 0.2 mm sensor backlash.
const ScenarioText kScenarios[] = {
      {"normal", "Normal conditions (5.1): 60 °C, positive gear at 0.1 s, negative gear at 0.7 s",
       R"json({})json"},
      {"cold_positive_slip", "Cold oil (5.2): 10 °C, positive gear at 0 s, initial slip +56.977 rad/s: +30 rad/s at the synchronization start under the thesis controller (the drag helps)",
       R"json({"scenario": {"oil_temperature_C": 10.0, "initial_slip_rad_per_s": 56.977, "duration_s": 0.6, "gear_requests": [{"time_s": 0.0, "gear": "positive"}]}})json"},
      {"cold_negative_slip", "Cold oil (5.2): 10 °C, positive gear at 0 s, initial slip -6.637 rad/s: -30 rad/s at the synchronization start under the thesis controller (the drag opposes)",
       R"json({"scenario": {"oil_temperature_C": 10.0, "initial_slip_rad_per_s": -6.637, "duration_s": 0.6, "gear_requests": [{"time_s": 0.0, "gear": "positive"}]}})json"},
      {"sample_time_half", "Sample time T_s/2 (5.3), PID gains recomputed by eq. 4.9 / table 4.5",
       R"json({"controller": {"sample_time_s": 0.0015625}})json"},
      {"sample_time_double", "Sample time 2 T_s (5.3), PID gains recomputed by eq. 4.9 / table 4.5",
       R"json({"controller": {"sample_time_s": 0.00625}})json"},
      {"detent_none", "No detent compensation (5.4), f_ss = 150 N, f_end = 100 N",
       R"json({"controller": {"observer": {"detent_compensation": "none"}, "sync": {"f_ss_N": 150.0, "f_end_N": 100.0}}})json"},
      {"detent_wrong", "Wrong detent profile in the compensation (5.4, fig. 5.7), f_ss = 150 N, f_end = 100 N",
       R"json({"controller": {"observer": {"detent_compensation": "table", "detent_table": {"positions_m": [-0.008, -0.0075, -0.0065, -0.005, -0.0042, -0.0032, -0.0028, -0.001, -0.0005, 0.0, 0.0005, 0.001, 0.0028, 0.0032, 0.0042, 0.005, 0.0065, 0.0075, 0.008], "forces_N": [-30.0, -40.0, -70.0, -70.0, 0.0, 50.0, 50.0, 20.0, 25.0, 0.0, -25.0, -20.0, -50.0, -50.0, 0.0, 70.0, 70.0, 40.0, 30.0]}}, "sync": {"f_ss_N": 150.0, "f_end_N": 100.0}}})json"},
      {"param_variation_1", "Plant truth scaled by table 5.1 sim. one, 0.2 mm sensor backlash (5.5)",
       R"json({"plant": {"sensor": {"backlash_m": 0.0002}}, "scenario": {"truth": {"factors": {"actuator_delay": 0.99, "valve_time_constant": 0.99, "fork_viscous_friction": 0.84, "fork_coulomb_friction": 1.4, "fork_static_friction": 0.87, "coupling_stiffness": 0.61, "coupling_damping": 1.28, "sleeve_dynamic_friction": 0.89, "cone_friction": 0.74}}}})json"},
      {"param_variation_2", "Plant truth scaled by table 5.1 sim. two (mu_cone x 0.52), 0.2 mm sensor backlash (5.5)",
       R"json({"plant": {"sensor": {"backlash_m": 0.0002}}, "scenario": {"truth": {"factors": {"actuator_delay": 0.63, "valve_time_constant": 1.44, "fork_viscous_friction": 1.46, "fork_coulomb_friction": 1.08, "fork_static_friction": 0.56, "coupling_stiffness": 0.73, "coupling_damping": 0.85, "sleeve_dynamic_friction": 1.32, "cone_friction": 0.52}}}})json"},
      {"param_variation_3", "Plant truth scaled by table 5.1 sim. three, 0.2 mm sensor backlash (5.5)",
       R"json({"plant": {"sensor": {"backlash_m": 0.0002}}, "scenario": {"truth": {"factors": {"actuator_delay": 1.15, "valve_time_constant": 1.23, "fork_viscous_friction": 1.15, "fork_coulomb_friction": 0.95, "fork_static_friction": 1.05, "coupling_stiffness": 0.8, "coupling_damping": 1.24, "sleeve_dynamic_friction": 0.69, "cone_friction": 1.19}}}})json"},
      {"prediction", "Fork position prediction as the detent-estimation input (5.6)",
       R"json({"controller": {"observer": {"prediction_for_detent": true}}})json"},

};
}  // namespace

const std::vector<BuiltinScenario>& BuiltinScenarios() {
  static const std::vector<BuiltinScenario> scenarios = [] {
    std::vector<BuiltinScenario> out;
    for (const ScenarioText& s : kScenarios) out.push_back({s.name, s.summary, config::Json::parse(s.patch)});
    return out;
  }();
  return scenarios;
}

std::optional<config::Json> BuiltinScenarioPatch(const std::string& name) {
  for (const auto& scenario : BuiltinScenarios())
    if (scenario.name == name) {
      config::Json patch = scenario.patch;
      patch["scenario"]["name"] = scenario.name;
      patch["scenario"]["description"] = scenario.summary;
      return patch;
    }
  return std::nullopt;
}

std::string BuiltinScenarioNames() {
  std::string names;
  for (const auto& scenario : BuiltinScenarios()) names += (names.empty() ? "" : ", ") + scenario.name;
  return names;
}

}  // namespace dctsync::sim
