#pragma once
// The open-loop simulator: the plant alone, driven by scenario.pressure_profile (requests held
// between points, docs/formats.md), e.g. to replay rig pressures. Its engagements are summarized by
// sim/metrics like the closed loop's.

#include <optional>
#include <vector>

#include "sim/config/config.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/trace_recorder.hpp"

namespace dctsync::sim::plant {

/// Result of an open-loop run.
struct OpenLoopResult {
  AdvanceSummary summary;
  std::vector<PlantEvent> events;
  std::optional<TraceRecorder> trace;
  PlantState final_state;
  double max_end_stop_penetration_m = 0.0;
};

/// Returns +1 or −1 for the side of the first non-neutral gear request, 0 when there is none.
int FirstRequestedSide(const ScenarioParams& scenario);

/// Returns the input-shaft speed at t = 0: the first requested gear's reference plus the initial slip.
double InitialInputSpeed(const config::Config& config, const Plant& plant);

/// Runs the true plant of `config` under its pressure profile to scenario.duration_s, recording
/// a trace (every simulation.trace_interval_s, or every controller sample when 0) if asked.
OpenLoopResult RunOpenLoop(const config::Config& config, bool record_trace);

}  // namespace dctsync::sim::plant
