#include "optimize/tuning/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

namespace dctsync::optimize {

double AggregateValues(std::vector<double> values, sim::Aggregation aggregation, double cvar_level) {
  if (values.empty()) return 0.0;
  const double n = static_cast<double>(values.size());
  switch (aggregation) {
    case sim::Aggregation::kMean:
      return std::accumulate(values.begin(), values.end(), 0.0) / n;
    case sim::Aggregation::kWorst:
      return *std::max_element(values.begin(), values.end());
    case sim::Aggregation::kCvar: {
      const auto tail = static_cast<std::size_t>(std::max(1.0, std::ceil((1.0 - cvar_level) * n - 1e-9)));
      std::sort(values.begin(), values.end(), std::greater<>());
      return std::accumulate(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(tail), 0.0) /
             static_cast<double>(tail);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

AggregateMetrics Aggregate(const std::vector<CaseScore>& scores, const std::vector<sim::StateLoopMargins>& margins) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  AggregateMetrics a;
  int engagements = 0;
  double engagement_sum = 0.0;
  for (const auto& s : scores) {
    a.runs_not_ok += s.run_ok ? 0 : 1;
    a.all_engaged = a.all_engaged && s.all_engaged;
    a.all_engaged_cleanly = a.all_engaged_cleanly && s.all_engaged_cleanly;
    ++a.cases;
    a.cases_engaged += s.all_engaged ? 1 : 0;
    a.cases_engaged_cleanly += s.all_engaged_cleanly ? 1 : 0;
    for (const auto& e : s.engagements) {
      a.worst_slip_at_lock_rad_per_s = std::max(a.worst_slip_at_lock_rad_per_s, e.slip_at_lock_rad_per_s);
      a.worst_throw_back_speed_m_per_s = std::max(a.worst_throw_back_speed_m_per_s, e.throw_back_speed_m_per_s);
      a.worst_tooth_faults = std::max(a.worst_tooth_faults, e.tooth_faults);
      a.worst_second_force_peak_ratio = std::max(a.worst_second_force_peak_ratio, e.second_force_peak_ratio);
      ++engagements;
      engagement_sum += e.engagement_time_s;
      a.censored_worst_engagement_time_s = std::max(a.censored_worst_engagement_time_s, e.engagement_time_s);
      a.censored_worst_sync_time_s = std::max(a.censored_worst_sync_time_s, e.sync_time_s);
      a.worst_engagement_time_s = std::max(a.worst_engagement_time_s, e.engaged ? e.engagement_time_s : kInf);
      a.worst_sync_time_s = std::max(a.worst_sync_time_s, e.synchronized ? e.sync_time_s : kInf);
      a.worst_sleeve_speed_at_sync_m_per_s = std::max(a.worst_sleeve_speed_at_sync_m_per_s, e.sleeve_speed_at_sync_m_per_s);
      a.worst_sleeve_speed_at_end_stop_m_per_s =
          std::max(a.worst_sleeve_speed_at_end_stop_m_per_s, e.sleeve_speed_at_end_stop_m_per_s);
    }
  }
  a.censored_mean_engagement_time_s = engagements > 0 ? engagement_sum / engagements : 0.0;
  a.mean_engagement_time_s = a.all_engaged ? a.censored_mean_engagement_time_s : kInf;
  a.min_gain_margin_dB = kInf;
  a.min_phase_margin_deg = kInf;
  for (const auto& m : margins) {
    if (m.K_N_per_m <= 0.0) continue;  // a state without feedback has no loop
    a.all_loops_stable = a.all_loops_stable && m.stable;
    if (m.gain_margin_dB) a.min_gain_margin_dB = std::min(a.min_gain_margin_dB, std::abs(*m.gain_margin_dB));
    if (m.phase_margin_deg) a.min_phase_margin_deg = std::min(a.min_phase_margin_deg, std::abs(*m.phase_margin_deg));
  }
  return a;
}

std::array<WorstCaseMetric, 4> NoWorseMetrics(const AggregateMetrics& a) {
  using R = ScoreReferences;
  return {{{"worst_sync_time_s", a.censored_worst_sync_time_s, R::kSyncTime_s},
           {"worst_engagement_time_s", a.censored_worst_engagement_time_s, R::kEngagementTime_s},
           {"worst_sleeve_speed_at_sync_m_per_s", a.worst_sleeve_speed_at_sync_m_per_s, R::kSleeveSpeedAtSync_m_per_s},
           {"worst_sleeve_speed_at_end_stop_m_per_s", a.worst_sleeve_speed_at_end_stop_m_per_s,
            R::kEndStopSpeed_m_per_s}}};
}

}  // namespace dctsync::optimize
