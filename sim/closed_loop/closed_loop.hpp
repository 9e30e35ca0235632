#pragma once
// The closed-loop simulator: the control software of chapter 4 driving the plant of chapter 2.
//
// Timing, per controller sample k at t_k = k·T_s:
//   y_k = plant.Measure(x(t_k))                (seeded sensor noise, seed from config.seed)
//   o_k = control.Step(y_k, gear request at t_k, oil temperature)
//   the request o_{k-d}, d = controller.control_delay_samples, is issued to the plant at t_k
//   (so what the controller computed at t_k is issued at t_k + T_cd, T_cd = d·T_s, and reaches
//   the valves at t_k + T_cd + T_ad: the plant adds T_ad itself)
//   plant.Advance(x, t_{k+1})                   (located events; closed forms or RK4 between them)
// The controller is built from the NOMINAL config.plant (its beliefs); the plant from
// TruePlantParams(config) (scenario.truth applied). Engagement metrics come from the plant's
// located events, not from samples.

#include <chrono>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/config/config.hpp"
#include "sim/control/control_software.hpp"
#include "sim/metrics/engagement_metrics.hpp"
#include "sim/plant/open_loop.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/trace_recorder.hpp"

namespace dctsync::sim::closed_loop {

/// Options of one closed-loop run (defaults beside each field).
struct ClosedLoopOptions {
  bool record_trace = false;  // keep a trace (config.simulation.trace_interval_s, or one row per sample)
  // A run taking longer than this on the wall clock stops with status "wall_clock_limit" (0 = no limit).
  double wall_clock_limit_s = 60.0;
};

/// How a run ended.
enum class RunStatus : std::uint8_t {
  kNotRun,
  kOk,              // reached scenario.duration_s
  kDiverged,        // the plant state became non-finite or left the simulation bounds
  kStalled,         // the plant integrator took more steps than any regular motion needs
  kWallClockLimit,  // ClosedLoopOptions::wall_clock_limit_s was exceeded
};

/// Returns the metrics.json name of `status` ("not_run", "ok", "diverged", "stalled", "wall_clock_limit").
const char* RunStatusName(RunStatus status);

/// Per-gear metrics of a run (sim/metrics): one per non-neutral gear request, until the next.
using metrics::EngagementMetrics;

/// Result of a closed-loop run.
struct ClosedLoopResult {
  RunStatus status = RunStatus::kNotRun;
  std::string message = "not run";
  double end_time_s = 0.0;
  std::uint64_t samples = 0;           // controller samples taken
  std::uint64_t integration_steps = 0;
  double wall_s = 0.0;
  std::vector<EngagementMetrics> engagements;  // one per non-neutral gear request, in time order
  double max_pressure_Pa = 0.0;
  double max_end_stop_penetration_m = 0.0;
  // The manual controller's T_d (appendix B) and T_ad + T_cd + the pressure-to-force lag of the
  // true plant (sim/model/force_lag.hpp): how far the controller's assumption is off.
  double assumed_force_delay_s = 0.0;
  double identified_force_delay_s = 0.0;
  std::vector<plant::PlantEvent> events;
  std::optional<plant::TraceRecorder> trace;

  /// Returns true when the run reached its end and every requested gear engaged.
  bool AllEngaged() const;
};

/// A closed loop built once from a configuration; Run() may be called repeatedly.
///
/// Construction allocates (control software, event log, pending-request queue); a run without a
/// trace allocates only when an event is logged.
class ClosedLoop {
 public:
  /// Builds the plant (truth) and the control software (nominal beliefs) of `config`; throws
  /// config::InputError when the controller parameters contradict the nominal plant.
  explicit ClosedLoop(const config::Config& config);

  /// Simulates config.scenario from t = 0 to scenario.duration_s.
  ClosedLoopResult Run(const ClosedLoopOptions& options = {});

  /// Resets to t = 0 (plant at rest in neutral, controller reset, sensor noise re-seeded).
  void Start();
  /// Takes one controller sample and integrates the plant to the next; returns the plant's status.
  plant::AdvanceSummary StepSample(std::vector<plant::PlantEvent>* events, plant::TraceRecorder* recorder);

  /// Returns the plant's state now.
  const plant::PlantState& plant_state() const { return state_; }
  /// Returns what the control software computed at the latest sample.
  const ControlOutputs& last_outputs() const { return outputs_; }
  /// Returns the number of samples taken since Start().
  std::uint64_t sample() const { return sample_; }
  const plant::Plant& plant() const { return plant_; }
  const ControlSoftware& control() const { return control_; }

  /// Returns the names of the controller columns a closed-loop trace carries before the plant's.
  static std::vector<std::string> TraceColumns();

 private:
  Gear RequestAt(double t_s) const;
  void SetTraceColumns(plant::TraceRecorder& recorder) const;
  void RecordWorkLeft(EngagementMetrics& m) const;

  config::Config config_;
  plant::Plant plant_;
  ControlSoftware control_;
  double sample_time_s_;
  int delay_samples_;
  double initial_input_speed_rad_per_s_;
  plant::PlantState state_;
  plant::Plant::Carry carry_;  // from one sample's Advance to the next
  ControlOutputs outputs_;
  // Requests computed but not yet issued (control delay), a ring of delay_samples_ + 1 entries.
  std::vector<ControlOutputs> delayed_;
  std::mt19937_64 rng_;
  std::uint64_t sample_ = 0;
};

/// Returns the slip at t = 0 that makes the slip to the first requested gear
/// scenario.slip_at_sync_start_rad_per_s (else initial_slip_rad_per_s) when the sleeve first
/// reaches l_synch under the thesis controller, whatever config.controller is (only the drag turns
/// the input shaft before then).
double InitialSlipForSlipAtSyncStart(const config::Config& config);

/// Builds a ClosedLoop for `config` and runs it once.
ClosedLoopResult RunClosedLoop(const config::Config& config, const ClosedLoopOptions& options = {});

/// Returns the run as the metrics.json body of docs/formats.md (metrics::MetricsJson plus samples and
/// wall_s); the caller adds dctsync_version, scenario and config.
config::Json MetricsJson(const ClosedLoopResult& result);

}  // namespace dctsync::sim::closed_loop
