#include "optimize/tuning/case_score.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::optimize {

namespace {

double OrZero(double v) { return std::isfinite(v) ? v : 0.0; }

double WorkLeft(const sim::closed_loop::EngagementMetrics& e, double dogging_end_m) {
  if (e.engaged) return 0.0;
  if (!std::isfinite(e.slip_left_rad_per_s) || !std::isfinite(e.sleeve_travel_left_m)) return 1.0;
  const double slip = std::min(1.0, e.slip_left_rad_per_s / std::max(e.slip_at_request_rad_per_s, 1.0));
  const double travel = std::min(1.0, e.sleeve_travel_left_m / dogging_end_m);
  return 0.5 * (slip + travel);
}

}  // namespace

std::vector<CensoredEngagement> CensorEngagements(const sim::closed_loop::ClosedLoopResult& result,
                                                  double duration_s, double dogging_end_m) {
  const auto& list = result.engagements;
  const double run_end_s = std::min(duration_s, result.end_time_s);
  std::vector<CensoredEngagement> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& e = list[i];
    const double interval_end_s = i + 1 < list.size() ? std::min(list[i + 1].requested_at_s, run_end_s) : run_end_s;
    CensoredEngagement c;
    c.gear = e.gear;
    c.engaged = e.engaged;
    c.synchronized = std::isfinite(e.sync_time_s());
    c.engagement_time_s = e.engaged ? e.engagement_time_s() : interval_end_s - e.requested_at_s;
    const double sync_from_s = std::isfinite(e.sync_start_s) ? e.sync_start_s : e.requested_at_s;
    c.sync_time_s = c.synchronized ? e.sync_time_s() : std::max(0.0, interval_end_s - sync_from_s);
    c.sleeve_speed_at_sync_m_per_s = std::fabs(OrZero(e.sleeve_speed_at_sync_m_per_s));
    c.sleeve_speed_at_end_stop_m_per_s = std::fabs(OrZero(e.sleeve_speed_at_end_stop_m_per_s));
    c.saturated_time_s = e.saturated_time_s;
    c.active_line_switches = e.active_line_switches;
    c.work_left = WorkLeft(e, dogging_end_m);
    c.engaged_cleanly = e.engaged && e.engaged_cleanly;
    c.slip_at_lock_rad_per_s = std::fabs(OrZero(e.slip_at_lock_rad_per_s));
    c.throw_back_speed_m_per_s = std::fabs(OrZero(e.max_throw_back_speed_m_per_s));
    c.tooth_faults = e.teeth_ratcheted + e.bounces;
    c.second_force_peak_ratio = OrZero(e.second_force_peak_ratio);
    c.unclean_reason = e.engaged ? e.unclean_reason : "not engaged";
    out.push_back(c);
  }
  return out;
}

double ClashPenalty(const CensoredEngagement& e, const sim::CleanEngagementParams& clean, const sim::TuneWeights& w) {
  using R = ScoreReferences;
  constexpr double c = R::kClashSaturation;
  if (!e.engaged) return (w.slip_at_lock_excess + w.tooth_fault_excess + w.second_force_peak_excess) * c;
  const auto term = [c](double weight, double value, double tolerance, double scale) {
    return weight * c * std::tanh(std::max(0.0, value - tolerance) / scale / c);
  };
  return term(w.slip_at_lock_excess, e.slip_at_lock_rad_per_s, clean.max_slip_at_lock_rad_per_s,
              R::kSlipAtLock_rad_per_s) +
         term(w.tooth_fault_excess, e.tooth_faults, 0.0, R::kToothFaults) +
         term(w.second_force_peak_excess, e.second_force_peak_ratio, clean.max_second_force_peak_ratio,
              R::kForcePeakRatio);
}

CaseScore ScoreCase(const sim::closed_loop::ClosedLoopResult& result, const config::Config& config,
                    const sim::TuneWeights& w) {
  using R = ScoreReferences;
  CaseScore score;
  score.run_ok = result.status == sim::closed_loop::RunStatus::kOk;
  score.engagements = CensorEngagements(result, config.scenario.duration_s, config.plant.sleeve.dogging_end_m);
  score.all_engaged = score.run_ok;
  score.all_engaged_cleanly = score.run_ok;
  if (!score.run_ok) score.unclean_reason = "run " + std::string(sim::closed_loop::RunStatusName(result.status));
  double sum = 0.0;
  for (const auto& e : score.engagements) {
    score.all_engaged = score.all_engaged && e.engaged;
    if (score.all_engaged_cleanly && !e.engaged_cleanly)
      score.unclean_reason = std::string(e.gear == sim::Gear::kPositive ? "positive" : "negative") + ": " +
                             (e.unclean_reason.empty() ? "not clean" : e.unclean_reason);
    score.all_engaged_cleanly = score.all_engaged_cleanly && e.engaged_cleanly;
    sum += w.engagement_time * e.engagement_time_s / R::kEngagementTime_s +
           w.sync_time * e.sync_time_s / R::kSyncTime_s +
           w.sleeve_speed_at_sync * e.sleeve_speed_at_sync_m_per_s / R::kSleeveSpeedAtSync_m_per_s +
           w.sleeve_speed_at_end_stop * e.sleeve_speed_at_end_stop_m_per_s / R::kEndStopSpeed_m_per_s +
           w.saturation_penalty * e.saturated_time_s / R::kSaturatedTime_s +
           w.line_switch_penalty * e.active_line_switches + w.not_engaged_penalty * e.work_left +
           ClashPenalty(e, config.simulation.clean_engagement, w);
  }
  score.objective = score.engagements.empty() ? 0.0 : sum / static_cast<double>(score.engagements.size());
  if (!score.run_ok) score.objective += w.not_engaged_penalty;
  return score;
}

}  // namespace dctsync::optimize
