#pragma once
// Engagement metrics (docs/formats.md, metrics.json): the one rule that turns the plant's located
// events into per-engagement figures, for the closed loop (one window per gear request) and the
// open loop (one window per run of arrivals on one side), and the one metrics.json writer of them.
//
// Inside a window [from_s, until_s) only the events of its gear's side count. Before the lock:
// the first arrival at ±l_synch starts the synchronization, `synchronized` ends it; of the dog teeth
// (DogTeeth) every touch of a flank or the tip land is a chamfer contact, every retreat behind the
// tips after a touch a bounce (its speed the throw-back speed), every ridge passed on the land a
// ratcheted tooth, and the teeth's peak axial force the second ("double bump") force peak. The mesh
// gives the slip split into the indexing's and the synchronization's, the lock the slip at lock and
// its impulse; after it, the first end-stop impact gives the end-stop speed and every further impact
// is an end-stop bounce. Clean: engaged, no tooth ratcheted, no bounce, the second bump and the slip
// at lock within simulation.clean_engagement.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"
#include "sim/params/scenario_params.hpp"
#include "sim/params/simulation_params.hpp"
#include "sim/plant/plant_state.hpp"

namespace dctsync::sim::metrics {

/// The part of a run attributed to one gear: its side's events in [from_s, until_s).
struct EngagementWindow {
  Gear gear = Gear::kPositive;
  double requested_at_s;  // NaN when nothing requested it (open loop)
  double from_s = 0.0;
  double until_s;         // +inf for the last window
  EngagementWindow();
};

/// Metrics of one engagement window (docs/formats.md, metrics.json); NaN where the event did not happen.
struct EngagementMetrics {
  Gear gear = Gear::kPositive;
  double requested_at_s;
  bool engaged = false;
  bool blocked = false;  // the blocker ring held the sleeve at the synchronization position
  double sync_start_s;   // first arrival at the synchronization position
  double sync_end_s;     // synchronized (the blocker let the sleeve pass)
  double slip_at_sync_start_rad_per_s;
  double engaged_at_s;   // the sleeve passed l_dogg,end: the shaft is locked to the gear
  double sleeve_speed_at_sync_m_per_s;
  double sleeve_speed_at_end_stop_m_per_s;  // first end-stop impact after engaging
  double peak_sync_force_N;
  int sync_arrivals = 0;  // arrivals at the synchronization position (> 1: released and came back)
  // Engagement quality (docs/reference.md): the slip the lock removed in one impact and its impulse on
  // the input shaft, dog-tooth chamfer touches before the lock, the fastest sleeve speed away from
  // the gear after one, the peak chamfer force over the peak sync force, end-stop impacts after the first.
  double slip_at_lock_rad_per_s;
  double lock_impulse_N_m_s;
  int chamfer_contacts = 0;
  double max_throw_back_speed_m_per_s = 0.0;
  double peak_chamfer_force_N = 0.0;  // the peak indexing force
  // The geometric dog teeth (metrics.json `dog_teeth`): the offset drawn at the last release, the
  // tip-overs and bounces, the first touch, the slip at the mesh split into what the synchronization
  // left and what the flank's indexing imposed, and the energy the teeth dissipated.
  double tooth_offset_at_release_m;
  int teeth_ratcheted = 0;
  int bounces = 0;
  bool touched = false;
  double first_touch_depth_m;
  int first_touch_flank = 0;  // ±1 a flank, 0 the tip land
  double first_touch_slip_rad_per_s;
  double first_touch_sleeve_speed_m_per_s;
  double slip_at_mesh_rad_per_s;
  double indexing_slip_rad_per_s;
  double tooth_energy_dissipated_J;
  double second_force_peak_ratio;  // NaN without a synchronization force to compare with
  int end_stop_bounces = 0;
  bool engaged_cleanly = false;
  std::string unclean_reason = "not engaged";  // empty when engaged_cleanly
  // Controller samples in the synchronization state (±2): time with the active line clipped at
  // p_max, and changes of the active line (4.3.3: neither is wanted). Closed loop only.
  double saturated_time_s = 0.0;
  int active_line_switches = 0;
  // The plant at the request and when the window ends (the next request, or the end of the run):
  // how much of the engagement was left — travel to l_dogg,end and |slip| to the gear. Closed loop only.
  double slip_at_request_rad_per_s;
  double sleeve_travel_left_m;
  double slip_left_rad_per_s;

  EngagementMetrics();
  /// Returns sync_end_s − sync_start_s (NaN if either is missing).
  double sync_time_s() const { return sync_end_s - sync_start_s; }
  /// Returns engaged_at_s − requested_at_s (NaN if not engaged or not requested).
  double engagement_time_s() const { return engaged_at_s - requested_at_s; }
};

/// Returns one window per non-neutral gear request of `scenario`, each until the next request.
std::vector<EngagementWindow> RequestWindows(const ScenarioParams& scenario);

/// Returns one window per run of arrivals at the same side's synchronization position in `events`
/// (the open loop, where nothing requests a gear), each until the first arrival on the other side.
std::vector<EngagementWindow> ArrivalWindows(const std::vector<plant::PlantEvent>& events);

/// Returns the metrics of each window from the located `events` (time order), judged by `clean`.
std::vector<EngagementMetrics> Summarize(const std::vector<plant::PlantEvent>& events,
                                         const std::vector<EngagementWindow>& windows,
                                         const CleanEngagementParams& clean);

/// Returns the deepest end-stop penetration in m among the impacts in `events` (0 without one).
double MaxEndStopPenetration(const std::vector<plant::PlantEvent>& events);

/// What metrics.json says of any run, open or closed loop, besides its engagements and events.
struct RunSummary {
  const char* status = "not_run";
  std::string message;
  double end_time_s = 0.0;
  std::uint64_t integration_steps = 0;
  double max_pressure_Pa = 0.0;
};

/// Returns the metrics.json body of docs/formats.md for a run: status, all_engaged,
/// all_engaged_cleanly, the engagements and the events (null for NaN); callers add their extras.
config::Json MetricsJson(const RunSummary& run, const std::vector<EngagementMetrics>& engagements,
                         const std::vector<plant::PlantEvent>& events);

}  // namespace dctsync::sim::metrics
