#pragma once
// Combining the cases of the tuning set: the objective's aggregation (mean, worst, CVaR) and the
// aggregate metrics of tune.json.

#include <array>
#include <vector>

#include "optimize/tuning/case_score.hpp"
#include "sim/analysis/transport_margins.hpp"

namespace dctsync::optimize {

/// Returns the mean, the maximum, or the CVaR at `cvar_level` (the mean of the worst
/// ceil((1 − level)·n) values, at least one) of `values`; 0 for none.
double AggregateValues(std::vector<double> values, sim::Aggregation aggregation, double cvar_level);

/// The aggregate metrics of tune.json over every engagement of every case (docs/formats.md). Times
/// are +inf when some engagement (or synchronization) did not finish; a speed that was never
/// reached does not count. `censored_*` are the same worst cases with CensoredEngagement values
/// (always finite): they are what the no-worse-than-baseline constraints compare.
struct AggregateMetrics {
  bool all_engaged = true;
  int runs_not_ok = 0;
  double worst_sync_time_s = 0.0;
  double worst_engagement_time_s = 0.0;
  double worst_sleeve_speed_at_sync_m_per_s = 0.0;
  double worst_sleeve_speed_at_end_stop_m_per_s = 0.0;
  double mean_engagement_time_s = 0.0;
  double censored_worst_sync_time_s = 0.0;
  double censored_worst_engagement_time_s = 0.0;
  double censored_mean_engagement_time_s = 0.0;
  // Smallest |GM| and |PM| over the transport states (a stable loop's negative margin is a gain
  // decrease or phase lead, design/margins.hpp); +inf when no state has such a crossover.
  double min_gain_margin_dB = 0.0;
  double min_phase_margin_deg = 0.0;
  bool all_loops_stable = true;
  // Engagement quality over every engaged gear.
  bool all_engaged_cleanly = true;
  int cases = 0;
  int cases_engaged = 0;          // cases with every requested gear engaged
  int cases_engaged_cleanly = 0;  // ... and cleanly
  double worst_slip_at_lock_rad_per_s = 0.0;
  double worst_throw_back_speed_m_per_s = 0.0;
  double worst_tooth_faults = 0.0;  // teeth ratcheted plus bounces, in the worst engagement
  double worst_second_force_peak_ratio = 0.0;
};

/// Returns the aggregate metrics of `scores` and the transport loops' `margins`.
AggregateMetrics Aggregate(const std::vector<CaseScore>& scores, const std::vector<sim::StateLoopMargins>& margins);

/// A worst-case metric that the tuned controller may not make worse than the baseline's.
struct WorstCaseMetric {
  const char* name;  // as tune.json's validation criteria name it ("worst_sync_time_s", ...)
  double value;
  double scale;      // its ScoreReferences value
};

/// Returns the no-worse-than-baseline metrics of `a`: the censored worst sync and engagement times
/// and the worst sleeve speeds at sync and at the end stop, in that order.
std::array<WorstCaseMetric, 4> NoWorseMetrics(const AggregateMetrics& a);

}  // namespace dctsync::optimize
