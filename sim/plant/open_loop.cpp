#include "sim/plant/open_loop.hpp"

#include "sim/metrics/engagement_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dctsync::sim::plant {

int FirstRequestedSide(const ScenarioParams& scenario) {
  for (const GearRequest& r : scenario.gear_requests)
    if (r.gear != Gear::kNeutral) return r.gear == Gear::kPositive ? 1 : -1;
  return 0;
}

double InitialInputSpeed(const config::Config& config, const Plant& plant) {
  const int side = FirstRequestedSide(config.scenario);
  return plant.shafts().Reference(side != 0 ? side : 1) + config.scenario.initial_slip_rad_per_s;
}

OpenLoopResult RunOpenLoop(const config::Config& config, bool record_trace) {
  const Plant plant(TruePlantParams(config), PlantSetupOf(config));
  OpenLoopResult result;
  result.final_state = plant.InitialState(InitialInputSpeed(config, plant));
  PlantState& state = result.final_state;
  if (record_trace) {
    const double interval =
        config.simulation.trace_interval_s > 0.0 ? config.simulation.trace_interval_s : config.controller.sample_time_s;
    result.trace.emplace(interval);
    result.trace->Record(plant, state);
  }
  PlantRecorder* recorder = result.trace ? &*result.trace : nullptr;
  const PressureProfile& profile = config.scenario.pressure_profile;
  const double duration = config.scenario.duration_s;
  result.summary = {AdvanceStatus::kOk, "reached the end time"};
  for (std::size_t k = 0; k < profile.t_s.size() && profile.t_s[k] <= duration; ++k) {
    result.summary = plant.Advance(state, profile.t_s[k], &result.events, recorder);
    if (result.summary.status != AdvanceStatus::kOk) break;
    plant.CommandPressures(state, profile.t_s[k], profile.p1_req_Pa[k], profile.p2_req_Pa[k]);
  }
  if (result.summary.status == AdvanceStatus::kOk)
    result.summary = plant.Advance(state, duration, &result.events, recorder);
  result.max_end_stop_penetration_m = metrics::MaxEndStopPenetration(result.events);
  return result;
}

}  // namespace dctsync::sim::plant
