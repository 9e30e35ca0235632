#include "sim/closed_loop/closed_loop.hpp"

#include "sim/control/manual_sync_controller.hpp"
#include "sim/control/transport_gains.hpp"
#include "sim/model/force_lag.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dctsync::sim::closed_loop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kEventReserve = 256;
// Step of the backward drag integration in InputSpeedForSlipAtSyncStart (the drag changes ω_i by
// at most a few hundred rad/s²; RK4 at 0.1 ms is exact to far below a µrad/s).
constexpr double kBackwardDragStep_s = 1.0e-4;
constexpr std::uint64_t kWallClockCheckSamples = 64;

using plant::PlantEvent;
using plant::PlantEventKind;

int SideOf(Gear gear) { return GearDirection(gear); }

RunStatus StatusOf(plant::AdvanceStatus status) {
  switch (status) {
    case plant::AdvanceStatus::kOk: return RunStatus::kOk;
    case plant::AdvanceStatus::kStalled: return RunStatus::kStalled;
    case plant::AdvanceStatus::kDiverged: return RunStatus::kDiverged;
    case plant::AdvanceStatus::kNotRun: return RunStatus::kNotRun;
  }
  return RunStatus::kDiverged;
}

}  // namespace

const char* RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kNotRun: return "not_run";
    case RunStatus::kOk: return "ok";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kStalled: return "stalled";
    case RunStatus::kWallClockLimit: return "wall_clock_limit";
  }
  return "unknown";
}

bool ClosedLoopResult::AllEngaged() const {
  if (status != RunStatus::kOk) return false;
  return std::all_of(engagements.begin(), engagements.end(), [](const EngagementMetrics& e) { return e.engaged; });
}

ClosedLoop::ClosedLoop(const config::Config& config)
    : config_(config),
      plant_(plant::TruePlantParams(config), plant::PlantSetupOf(config)),
      control_(config.plant, config.controller, config.scenario.oil_temperature_C),
      sample_time_s_(config.controller.sample_time_s),
      delay_samples_(config.controller.control_delay_samples),
      initial_input_speed_rad_per_s_(plant::InitialInputSpeed(config, plant_)),
      state_(plant_.InitialState(initial_input_speed_rad_per_s_)),
      delayed_(static_cast<std::size_t>(config.controller.control_delay_samples) + 1) {
  if (config.scenario.slip_at_sync_start_rad_per_s) {
    const int side = plant::FirstRequestedSide(config.scenario);
    initial_input_speed_rad_per_s_ = plant_.shafts().Reference(side != 0 ? side : 1) + InitialSlipForSlipAtSyncStart(config);
  }
}

double InitialSlipForSlipAtSyncStart(const config::Config& config) {
  const double slip = config.scenario.slip_at_sync_start_rad_per_s.value_or(config.scenario.initial_slip_rad_per_s);
  const int side = plant::FirstRequestedSide(config.scenario);
  if (side == 0) return slip;
  // The initial condition belongs to the scenario, not to the controller simulated: the arrival
  // time comes from the thesis controller (built-in defaults, transport gains derived from the
  // nominal plant), so every candidate controller starts from the same ω_i(0).
  config::Config thesis = config;
  thesis.controller = WithDerivedTransportGains(ControllerParams{}, config.plant);
  thesis.scenario.slip_at_sync_start_rad_per_s.reset();
  thesis.scenario.initial_slip_rad_per_s = slip;
  ClosedLoop loop(thesis);
  loop.Start();
  // Until the sleeve reaches l_synch nothing the controller does depends on ω_i (the state
  // machine of ±1 follows y1; the drag compensation acts in ±2 only), so one run to the arrival
  // with the slip at t = 0 gives its time whatever the initial speed.
  std::vector<PlantEvent> events;
  double arrival_s = kNaN;
  while (std::isnan(arrival_s) && loop.plant_state().x.t_s < thesis.scenario.duration_s) {
    events.clear();
    if (loop.StepSample(&events, nullptr).status != plant::AdvanceStatus::kOk) break;
    for (const PlantEvent& e : events)
      if ((e.kind == PlantEventKind::kSyncArrival || e.kind == PlantEventKind::kSyncPassed) && e.side == side) {
        arrival_s = e.t_s;
        break;
      }
  }
  if (std::isnan(arrival_s)) return slip;  // never arrives: the slip holds from t = 0
  // Only the drag turns the shaft before the arrival: J_i dω/dt = M_drag(ω), integrated back to 0.
  const plant::Shafts& shafts = loop.plant().shafts();
  const auto rate = [&shafts](double w) { return shafts.Drag(w) / shafts.inertia_kg_m2(); };
  const int steps = std::max(1, static_cast<int>(std::ceil(arrival_s / kBackwardDragStep_s)));
  const double h = -arrival_s / steps;
  const double reference = shafts.Reference(side);
  double w = reference + slip;
  for (int i = 0; i < steps; ++i) {
    const double k1 = rate(w), k2 = rate(w + 0.5 * h * k1), k3 = rate(w + 0.5 * h * k2), k4 = rate(w + h * k3);
    w += h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
  }
  return w - reference;
}

void ClosedLoop::Start() {
  state_ = plant_.InitialState(initial_input_speed_rad_per_s_);
  carry_ = {};
  control_.Reset();
  outputs_ = ControlOutputs{};
  std::fill(delayed_.begin(), delayed_.end(), ControlOutputs{});
  rng_.seed(config_.seed);
  sample_ = 0;
}

Gear ClosedLoop::RequestAt(double t_s) const {
  Gear gear = Gear::kNeutral;
  for (const GearRequest& r : config_.scenario.gear_requests)
    if (r.time_s <= t_s) gear = r.gear;
  return gear;
}

std::vector<std::string> ClosedLoop::TraceColumns() {
  return {"state",           "gear_request",        "actual_gear",         "controller_switch",
          "position_reference_m", "controller_force_N", "p1_computed_Pa",   "p2_computed_Pa",
          "position_feedback_m",  "position_prediction_m", "velocity_estimate_m_per_s", "detent_estimate_N",
          "friction_estimate_N",  "drag_estimate_N_m",  "drag_compensation_N", "force_request_N",
          "active_line",          "back_pressure_Pa",   "active_line_saturated", "integral_enabled"};
}

void ClosedLoop::SetTraceColumns(plant::TraceRecorder& r) const {
  const ControlOutputs& o = outputs_;
  const double values[] = {static_cast<double>(StateNumber(o.state)),
                           static_cast<double>(GearDirection(RequestAt(state_.x.t_s))),
                           static_cast<double>(GearDirection(o.actual_gear)),
                           static_cast<double>(static_cast<int>(o.controller_switch)),
                           o.position_reference_m,
                           o.controller_force_N,
                           o.p1_req_Pa,
                           o.p2_req_Pa,
                           o.position_feedback_m,
                           o.position_prediction_m,
                           o.velocity_estimate_m_per_s,
                           o.detent_estimate_N,
                           o.friction_estimate_N,
                           o.drag_estimate_N_m,
                           o.drag_compensation_N,
                           o.force_request_N,
                           static_cast<double>(o.active_line),
                           o.back_pressure_Pa,
                           o.active_line_saturated ? 1.0 : 0.0,
                           o.integral_enabled ? 1.0 : 0.0};
  for (std::size_t i = 0; i < std::size(values); ++i) r.SetExtra(i, values[i]);
}

plant::AdvanceSummary ClosedLoop::StepSample(std::vector<PlantEvent>* events, plant::TraceRecorder* recorder) {
  const double t_k = static_cast<double>(sample_) * sample_time_s_;
  const plant::Measurement y = plant_.Measure(state_.x, &rng_);
  ControlInputs in;
  in.y1_m = y.y1_fork_position_m;
  in.y2_rad_per_s = y.y2_input_speed_rad_per_s;
  in.y3_rad_per_s = y.y3_output_speed_rad_per_s;
  in.gear_request = RequestAt(t_k);
  in.oil_temperature_C = config_.scenario.oil_temperature_C;
  outputs_ = control_.Step(in);
  // Control delay: issue now what was computed delay_samples_ samples ago (nothing before the first).
  const std::size_t ring = delayed_.size();
  delayed_[sample_ % ring] = outputs_;
  const ControlOutputs& issued = delayed_[(sample_ + 1) % ring];
  const bool computed = sample_ >= static_cast<std::uint64_t>(delay_samples_);
  plant_.CommandPressures(state_, t_k, computed ? issued.p1_req_Pa : 0.0, computed ? issued.p2_req_Pa : 0.0);
  if (recorder) SetTraceColumns(*recorder);
  ++sample_;
  const double t_next = std::min(static_cast<double>(sample_) * sample_time_s_, config_.scenario.duration_s);
  return plant_.Advance(state_, t_next, events, recorder, &carry_);
}

void ClosedLoop::RecordWorkLeft(EngagementMetrics& m) const {
  const int side = m.gear == Gear::kPositive ? 1 : -1;
  m.sleeve_travel_left_m =
      std::max(0.0, plant_.sleeve().dogging_end_m() - side * state_.x.sleeve_position_m);
  m.slip_left_rad_per_s = std::fabs(plant_.Slip(state_.x, side));
}

ClosedLoopResult ClosedLoop::Run(const ClosedLoopOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  auto wall = [&wall_start] { return std::chrono::duration<double>(Clock::now() - wall_start).count(); };
  Start();
  ClosedLoopResult result;
  result.events.reserve(kEventReserve);
  if (options.record_trace) {
    const double interval =
        config_.simulation.trace_interval_s > 0.0 ? config_.simulation.trace_interval_s : sample_time_s_;
    result.trace.emplace(interval, TraceColumns());
    result.trace->SetNeutralSide(SideOf(RequestAt(std::numeric_limits<double>::infinity())));
    result.trace->Record(plant_, state_);
  }
  plant::TraceRecorder* recorder = result.trace ? &*result.trace : nullptr;
  control_.ReportPrediction(recorder != nullptr);  // the trace is the only reader of an unused prediction
  // Per-sample diagnostics during synchronization, attributed to the request interval they fall in.
  const std::vector<metrics::EngagementWindow> windows = metrics::RequestWindows(config_.scenario);
  result.engagements = metrics::Summarize({}, windows, config_.simulation.clean_engagement);
  const double duration = config_.scenario.duration_s;
  std::size_t window = 0;
  std::size_t started = 0;  // engagements whose request time has come
  int last_line = 0;
  result.status = RunStatus::kOk;
  result.message = "reached the end time";
  while (state_.x.t_s < duration) {
    const double t_k = state_.x.t_s;
    for (; started < result.engagements.size() && result.engagements[started].requested_at_s <= t_k; ++started) {
      if (started > 0) RecordWorkLeft(result.engagements[started - 1]);
      EngagementMetrics& m = result.engagements[started];
      m.slip_at_request_rad_per_s = std::fabs(plant_.Slip(state_.x, m.gear == Gear::kPositive ? 1 : -1));
    }
    if (recorder) {
      const Gear g = RequestAt(t_k);
      if (g != Gear::kNeutral) recorder->SetNeutralSide(SideOf(g));
    }
    const plant::AdvanceSummary summary = StepSample(&result.events, recorder);
    while (window + 1 < result.engagements.size() && result.engagements[window + 1].requested_at_s <= t_k) {
      ++window;
      last_line = 0;
    }
    if (!result.engagements.empty() && StatePhase(outputs_.state) == 2 && t_k >= result.engagements[window].requested_at_s) {
      EngagementMetrics& m = result.engagements[window];
      if (outputs_.active_line_saturated) m.saturated_time_s += sample_time_s_;
      if (outputs_.active_line != 0) {
        if (last_line != 0 && outputs_.active_line != last_line) ++m.active_line_switches;
        last_line = outputs_.active_line;
      }
    }
    if (summary.status != plant::AdvanceStatus::kOk) {
      result.status = StatusOf(summary.status);
      result.message = summary.message;
      break;
    }
    if (options.wall_clock_limit_s > 0.0 && sample_ % kWallClockCheckSamples == 0 && wall() > options.wall_clock_limit_s) {
      result.status = RunStatus::kWallClockLimit;
      result.message = "the run exceeded its wall-clock limit";
      break;
    }
  }
  if (started > 0) RecordWorkLeft(result.engagements[started - 1]);
  const std::vector<EngagementMetrics> located =
      metrics::Summarize(result.events, windows, config_.simulation.clean_engagement);
  for (std::size_t i = 0; i < located.size(); ++i) {
    EngagementMetrics m = located[i];
    const EngagementMetrics& sampled = result.engagements[i];
    m.saturated_time_s = sampled.saturated_time_s;
    m.active_line_switches = sampled.active_line_switches;
    m.slip_at_request_rad_per_s = sampled.slip_at_request_rad_per_s;
    m.sleeve_travel_left_m = sampled.sleeve_travel_left_m;
    m.slip_left_rad_per_s = sampled.slip_left_rad_per_s;
    result.engagements[i] = m;
  }
  result.end_time_s = state_.x.t_s;
  result.samples = sample_;
  result.integration_steps = state_.steps;
  result.max_pressure_Pa = state_.peak_pressure_Pa;
  result.max_end_stop_penetration_m = metrics::MaxEndStopPenetration(result.events);
  result.assumed_force_delay_s = MakeManualSyncSettings(config_.controller, config_.plant).delay_s;
  result.identified_force_delay_s = IdentifiedForceDelay(plant::TruePlantParams(config_), config_.controller);
  result.wall_s = wall();
  return result;
}

ClosedLoopResult RunClosedLoop(const config::Config& config, const ClosedLoopOptions& options) {
  ClosedLoop loop(config);
  return loop.Run(options);
}

config::Json MetricsJson(const ClosedLoopResult& result) {
  config::Json out = metrics::MetricsJson({RunStatusName(result.status), result.message, result.end_time_s,
                                           result.integration_steps, result.max_pressure_Pa},
                                          result.engagements, result.events);
  out["samples"] = result.samples;
  out["wall_s"] = result.wall_s;
  out["force_delay"] = {{"assumed_s", result.assumed_force_delay_s}, {"identified_s", result.identified_force_delay_s}};
  return out;
}

}  // namespace dctsync::sim::closed_loop
