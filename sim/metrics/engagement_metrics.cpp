#include "sim/metrics/engagement_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/config/format.hpp"
#include "sim/config/json_number.hpp"

namespace dctsync::sim::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

using plant::PlantEvent;
using plant::PlantEventKind;

int SideOf(Gear gear) { return gear == Gear::kPositive ? 1 : -1; }
Gear GearOf(int side) { return side > 0 ? Gear::kPositive : Gear::kNegative; }

bool IsArrival(const PlantEvent& e) {
  return e.kind == PlantEventKind::kSyncArrival || e.kind == PlantEventKind::kSyncPassed;
}

// Appends "<what> <value> <unit> > simulation.clean_engagement.<field> = <limit> <unit>" to `reason`.
void Exceeds(std::string& reason, const char* what, double value, const char* field, double limit, const char* unit) {
  if (!reason.empty()) reason += "; ";
  const std::string u = *unit ? std::string(" ") + unit : std::string();
  reason += std::string(what) + " " + config::FormatNumber(value) + u + " > simulation.clean_engagement." + field +
            " = " + config::FormatNumber(limit) + u;
}

void Judge(EngagementMetrics& m, const CleanEngagementParams& clean) {
  std::string reason;
  if (!m.engaged) {
    reason = "not engaged";
  } else {
    if (std::fabs(m.slip_at_lock_rad_per_s) > clean.max_slip_at_lock_rad_per_s)
      Exceeds(reason, "|slip at lock|", std::fabs(m.slip_at_lock_rad_per_s), "max_slip_at_lock_rad_per_s",
              clean.max_slip_at_lock_rad_per_s, "rad/s");
    auto count = [&reason](int n, const char* one, const char* many) {
      if (n == 0) return;
      if (!reason.empty()) reason += "; ";
      reason += std::to_string(n) + " " + (n == 1 ? one : many);
    };
    count(m.teeth_ratcheted, "tooth ratcheted", "teeth ratcheted");
    count(m.bounces, "bounce behind the tooth tips", "bounces behind the tooth tips");
    if (m.second_force_peak_ratio > clean.max_second_force_peak_ratio)
      Exceeds(reason, "second force peak ratio", m.second_force_peak_ratio, "max_second_force_peak_ratio",
              clean.max_second_force_peak_ratio, "");
  }
  m.engaged_cleanly = reason.empty();
  m.unclean_reason = reason;
}

EngagementMetrics SummarizeWindow(const std::vector<PlantEvent>& events, const EngagementWindow& w,
                                  const CleanEngagementParams& clean) {
  EngagementMetrics m;
  m.gear = w.gear;
  m.requested_at_s = w.requested_at_s;
  const int side = SideOf(w.gear);
  double passed_at = kNaN;  // reached the synchronization position with too little slip to block
  int end_stop_impacts = 0;
  for (const PlantEvent& e : events) {
    if (e.t_s < w.from_s || e.t_s >= w.until_s || e.side != side) continue;
    if (m.engaged) {
      if (e.kind != PlantEventKind::kEndStopImpact) continue;
      if (end_stop_impacts++ == 0) m.sleeve_speed_at_end_stop_m_per_s = std::fabs(e.sleeve_velocity_m_per_s);
      continue;
    }
    switch (e.kind) {
      case PlantEventKind::kSyncArrival:
      case PlantEventKind::kSyncPassed:
        if (m.sync_arrivals++ == 0) {
          m.sync_start_s = e.t_s;
          m.slip_at_sync_start_rad_per_s = e.slip_rad_per_s;
          m.sleeve_speed_at_sync_m_per_s = std::fabs(e.sleeve_velocity_m_per_s);
        }
        if (e.kind == PlantEventKind::kSyncArrival) m.blocked = true;
        else passed_at = e.t_s;
        break;
      case PlantEventKind::kSynchronized:
      case PlantEventKind::kSyncReleased:
        m.peak_sync_force_N = std::isnan(m.peak_sync_force_N) ? e.value : std::max(m.peak_sync_force_N, e.value);
        if (e.kind == PlantEventKind::kSynchronized) m.sync_end_s = e.t_s;
        break;
      case PlantEventKind::kToothOffsetDrawn:
        m.tooth_offset_at_release_m = e.value;
        break;
      case PlantEventKind::kToothTouch:
        if (m.chamfer_contacts++ == 0) {
          m.touched = true;
          m.first_touch_depth_m = e.detail;
          m.first_touch_flank = e.flank;
          m.first_touch_slip_rad_per_s = e.slip_rad_per_s;
          m.first_touch_sleeve_speed_m_per_s = side * e.sleeve_velocity_m_per_s;
        }
        break;
      case PlantEventKind::kToothRetreat:
        ++m.bounces;
        m.max_throw_back_speed_m_per_s = std::max(m.max_throw_back_speed_m_per_s, -side * e.sleeve_velocity_m_per_s);
        m.peak_chamfer_force_N = std::max(m.peak_chamfer_force_N, e.value);
        break;
      case PlantEventKind::kToothSeparation:
        m.peak_chamfer_force_N = std::max(m.peak_chamfer_force_N, e.value);
        break;
      case PlantEventKind::kToothRatchet:
        ++m.teeth_ratcheted;
        break;
      case PlantEventKind::kTeethMeshed:
        m.peak_chamfer_force_N = std::max(m.peak_chamfer_force_N, e.value);
        m.indexing_slip_rad_per_s = e.detail;
        m.slip_at_mesh_rad_per_s = e.slip_rad_per_s - e.detail;
        break;
      case PlantEventKind::kGearLocked:
        m.engaged = true;
        m.engaged_at_s = e.t_s;
        m.slip_at_lock_rad_per_s = e.slip_rad_per_s;
        m.lock_impulse_N_m_s = e.value;
        m.tooth_energy_dissipated_J = e.detail;
        if (std::isnan(m.sync_end_s)) m.sync_end_s = passed_at;  // nothing to synchronize
        break;
      default:
        break;
    }
  }
  m.end_stop_bounces = std::max(0, end_stop_impacts - 1);
  m.second_force_peak_ratio = m.peak_sync_force_N > 0.0 ? m.peak_chamfer_force_N / m.peak_sync_force_N : kNaN;
  Judge(m, clean);
  return m;
}

}  // namespace

EngagementWindow::EngagementWindow() : requested_at_s(kNaN), until_s(kInfinity) {}

EngagementMetrics::EngagementMetrics()
    : requested_at_s(kNaN),
      sync_start_s(kNaN),
      sync_end_s(kNaN),
      slip_at_sync_start_rad_per_s(kNaN),
      engaged_at_s(kNaN),
      sleeve_speed_at_sync_m_per_s(kNaN),
      sleeve_speed_at_end_stop_m_per_s(kNaN),
      peak_sync_force_N(kNaN),
      slip_at_lock_rad_per_s(kNaN),
      lock_impulse_N_m_s(kNaN),
      tooth_offset_at_release_m(kNaN),
      first_touch_depth_m(kNaN),
      first_touch_slip_rad_per_s(kNaN),
      first_touch_sleeve_speed_m_per_s(kNaN),
      slip_at_mesh_rad_per_s(kNaN),
      indexing_slip_rad_per_s(kNaN),
      tooth_energy_dissipated_J(kNaN),
      second_force_peak_ratio(kNaN),
      slip_at_request_rad_per_s(kNaN),
      sleeve_travel_left_m(kNaN),
      slip_left_rad_per_s(kNaN) {}

std::vector<EngagementWindow> RequestWindows(const ScenarioParams& scenario) {
  std::vector<EngagementWindow> out;
  const auto& requests = scenario.gear_requests;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    if (requests[i].gear == Gear::kNeutral) continue;
    EngagementWindow w;
    w.gear = requests[i].gear;
    w.requested_at_s = w.from_s = requests[i].time_s;
    if (i + 1 < requests.size()) w.until_s = requests[i + 1].time_s;
    out.push_back(w);
  }
  return out;
}

std::vector<EngagementWindow> ArrivalWindows(const std::vector<PlantEvent>& events) {
  std::vector<EngagementWindow> out;
  for (const PlantEvent& e : events) {
    if (!IsArrival(e) || (!out.empty() && out.back().gear == GearOf(e.side))) continue;
    if (!out.empty()) out.back().until_s = e.t_s;
    EngagementWindow w;
    w.gear = GearOf(e.side);
    w.from_s = e.t_s;
    out.push_back(w);
  }
  return out;
}

std::vector<EngagementMetrics> Summarize(const std::vector<PlantEvent>& events,
                                         const std::vector<EngagementWindow>& windows,
                                         const CleanEngagementParams& clean) {
  std::vector<EngagementMetrics> out;
  out.reserve(windows.size());
  for (const EngagementWindow& w : windows) out.push_back(SummarizeWindow(events, w, clean));
  return out;
}

double MaxEndStopPenetration(const std::vector<PlantEvent>& events) {
  double deepest = 0.0;
  for (const PlantEvent& e : events)
    if (e.kind == PlantEventKind::kEndStopImpact) deepest = std::max(deepest, e.value);
  return deepest;
}

namespace {

config::Json DogTeethJson(const EngagementMetrics& m) {
  using config::NumberOrNull;
  config::Json first = nullptr;
  if (m.touched)
    first = {{"depth_m", NumberOrNull(m.first_touch_depth_m)},
             {"flank", m.first_touch_flank},
             {"slip_rad_per_s", NumberOrNull(m.first_touch_slip_rad_per_s)},
             {"sleeve_speed_m_per_s", NumberOrNull(m.first_touch_sleeve_speed_m_per_s)}};
  return {{"tooth_offset_at_release_m", NumberOrNull(m.tooth_offset_at_release_m)},
          {"chamfer_contacts", m.chamfer_contacts},
          {"teeth_ratcheted", m.teeth_ratcheted},
          {"bounces", m.bounces},
          {"first_touch", std::move(first)},
          {"peak_indexing_force_N", m.peak_chamfer_force_N},
          {"slip_at_mesh_rad_per_s", NumberOrNull(m.slip_at_mesh_rad_per_s)},
          {"indexing_slip_rad_per_s", NumberOrNull(m.indexing_slip_rad_per_s)},
          {"energy_dissipated_J", NumberOrNull(m.tooth_energy_dissipated_J)}};
}

config::Json EngagementJson(const EngagementMetrics& m) {
  using config::NumberOrNull;
  return {{"gear", m.gear == Gear::kPositive ? "positive" : "negative"},
          {"requested_at_s", NumberOrNull(m.requested_at_s)},
          {"engaged", m.engaged},
          {"engaged_cleanly", m.engaged_cleanly},
          {"unclean_reason", m.unclean_reason},
          {"blocked", m.blocked},
          {"sync_arrivals", m.sync_arrivals},
          {"sync_start_s", NumberOrNull(m.sync_start_s)},
          {"sync_end_s", NumberOrNull(m.sync_end_s)},
          {"sync_time_s", NumberOrNull(m.sync_time_s())},
          {"slip_at_sync_start_rad_per_s", NumberOrNull(m.slip_at_sync_start_rad_per_s)},
          {"engaged_at_s", NumberOrNull(m.engaged_at_s)},
          {"engagement_time_s", NumberOrNull(m.engagement_time_s())},
          {"sleeve_speed_at_sync_m_per_s", NumberOrNull(m.sleeve_speed_at_sync_m_per_s)},
          {"sleeve_speed_at_end_stop_m_per_s", NumberOrNull(m.sleeve_speed_at_end_stop_m_per_s)},
          {"peak_sync_force_N", NumberOrNull(m.peak_sync_force_N)},
          {"slip_at_lock_rad_per_s", NumberOrNull(m.slip_at_lock_rad_per_s)},
          {"lock_impulse_N_m_s", NumberOrNull(m.lock_impulse_N_m_s)},
          {"chamfer_contacts", m.chamfer_contacts},
          {"max_throw_back_speed_m_per_s", m.max_throw_back_speed_m_per_s},
          {"peak_chamfer_force_N", m.peak_chamfer_force_N},
          {"second_force_peak_ratio", NumberOrNull(m.second_force_peak_ratio)},
          {"end_stop_bounces", m.end_stop_bounces},
          {"dog_teeth", DogTeethJson(m)},
          {"saturated_time_s", m.saturated_time_s},
          {"active_line_switches", m.active_line_switches},
          {"slip_at_request_rad_per_s", NumberOrNull(m.slip_at_request_rad_per_s)},
          {"sleeve_travel_left_m", NumberOrNull(m.sleeve_travel_left_m)},
          {"slip_left_rad_per_s", NumberOrNull(m.slip_left_rad_per_s)}};
}

config::Json EventsJson(const std::vector<PlantEvent>& events) {
  config::Json out = config::Json::array();
  for (const PlantEvent& e : events)
    out.push_back({{"kind", plant::EventKindName(e.kind)},
                   {"t_s", e.t_s},
                   {"side", e.side},
                   {"sleeve_position_m", e.sleeve_position_m},
                   {"sleeve_velocity_m_per_s", e.sleeve_velocity_m_per_s},
                   {"slip_rad_per_s", e.slip_rad_per_s},
                   {"value", e.value},
                   {"flank", e.flank},
                   {"tooth_offset_m", config::NumberOrNull(e.tooth_offset_m)},
                   {"detail", e.detail}});
  return out;
}

}  // namespace

config::Json MetricsJson(const RunSummary& run, const std::vector<EngagementMetrics>& engagements,
                         const std::vector<PlantEvent>& events) {
  const bool ok = std::string(run.status) == "ok";
  const auto all = [&](auto pred) { return ok && std::all_of(engagements.begin(), engagements.end(), pred); };
  config::Json list = config::Json::array();
  for (const EngagementMetrics& m : engagements) list.push_back(EngagementJson(m));
  return {{"status", run.status},
          {"message", run.message},
          {"all_engaged", all([](const EngagementMetrics& m) { return m.engaged; })},
          {"all_engaged_cleanly", all([](const EngagementMetrics& m) { return m.engaged_cleanly; })},
          {"end_time_s", run.end_time_s},
          {"integration_steps", run.integration_steps},
          {"max_pressure_Pa", run.max_pressure_Pa},
          {"max_end_stop_penetration_m", MaxEndStopPenetration(events)},
          {"engagements", std::move(list)},
          {"events", EventsJson(events)}};
}

}  // namespace dctsync::sim::metrics
