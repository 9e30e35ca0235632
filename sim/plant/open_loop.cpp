#include "sim/plant/open_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dctsync::sim::plant {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

EngagementSummary::EngagementSummary()
    : sync_start_s(kNaN),
      sync_end_s(kNaN),
      slip_at_sync_start_rad_per_s(kNaN),
      sleeve_speed_at_sync_m_per_s(kNaN),
      peak_sync_force_N(kNaN),
      engaged_at_s(kNaN),
      sleeve_speed_at_end_stop_m_per_s(kNaN) {}

std::vector<EngagementSummary> SummarizeEngagements(const std::vector<PlantEvent>& events) {
  std::vector<EngagementSummary> out;
  for (const PlantEvent& e : events) {
    const bool arrival = e.kind == PlantEventKind::kSyncArrival || e.kind == PlantEventKind::kSyncPassed;
    if (arrival) {
      EngagementSummary s;
      s.side = e.side;
      s.blocked = e.kind == PlantEventKind::kSyncArrival;
      s.sync_start_s = e.t_s;
      s.slip_at_sync_start_rad_per_s = e.slip_rad_per_s;
      s.sleeve_speed_at_sync_m_per_s = std::abs(e.sleeve_velocity_m_per_s);
      out.push_back(s);
      continue;
    }
    if (out.empty() || out.back().side != e.side) continue;
    EngagementSummary& s = out.back();
    if (e.kind == PlantEventKind::kSynchronized && std::isnan(s.sync_end_s)) {
      s.sync_end_s = e.t_s;
      s.peak_sync_force_N = e.value;
    } else if (e.kind == PlantEventKind::kGearLocked && std::isnan(s.engaged_at_s)) {
      s.engaged_at_s = e.t_s;
      if (!s.blocked) s.sync_end_s = s.sync_start_s;  // passed without blocking: nothing to synchronize
    } else if (e.kind == PlantEventKind::kEndStopImpact && !std::isnan(s.engaged_at_s) &&
               std::isnan(s.sleeve_speed_at_end_stop_m_per_s)) {
      s.sleeve_speed_at_end_stop_m_per_s = std::abs(e.sleeve_velocity_m_per_s);
    }
  }
  return out;
}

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
  for (const PlantEvent& e : result.events)
    if (e.kind == PlantEventKind::kEndStopImpact)
      result.max_end_stop_penetration_m = std::max(result.max_end_stop_penetration_m, e.value);
  return result;
}

}  // namespace dctsync::sim::plant
