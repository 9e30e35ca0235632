#pragma once
// The objective of one simulated case: dimensionless, weighted terms of its engagements' metrics.

#include <string>
#include <vector>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/params/tune_params.hpp"

namespace dctsync::optimize {

/// Reference values that make the objective terms dimensionless (TuneWeights documents them).
struct ScoreReferences {
  static constexpr double kEngagementTime_s = 0.4;     // section 5.1, positive gear
  static constexpr double kSyncTime_s = 0.24;          // section 5.1
  static constexpr double kSleeveSpeedAtSync_m_per_s = 0.1;  // the fig. 5.1 bound
  static constexpr double kEndStopSpeed_m_per_s = 0.4;  // fig. 5.1
  static constexpr double kSaturatedTime_s = 0.1;
  // Scales of the clean-engagement constraints and clash penalty (one unit of excess each).
  static constexpr double kSlipAtLock_rad_per_s = 5.0;  // the thesis' Omega_end
  static constexpr double kToothFaults = 1.0;           // one ratcheted tooth or one bounce
  static constexpr double kForcePeakRatio = 1.0 / 3.0;  // the double-bump rule (docs/controller.md)
  // The clash penalty's terms saturate at this many units (ClashPenalty): beyond a plain clash
  // (10 rad/s, 0.2 m/s, a ratio 2/3 over the tolerances) more of it should not outweigh the
  // engagement itself, and a gear that did not engage pays the saturated value.
  static constexpr double kClashSaturation = 2.0;
};

/// One engagement's metrics with what did not happen replaced by its censored value: an
/// engagement or synchronization that did not finish counts until the end of its interval (the
/// next request or the end of the run), a speed that was never reached counts 0.
struct CensoredEngagement {
  sim::Gear gear = sim::Gear::kPositive;
  bool engaged = false;
  bool synchronized = false;  // the blocker released the sleeve (a sync_end was located)
  double engagement_time_s = 0.0;
  double sync_time_s = 0.0;
  double sleeve_speed_at_sync_m_per_s = 0.0;
  double sleeve_speed_at_end_stop_m_per_s = 0.0;
  double saturated_time_s = 0.0;
  int active_line_switches = 0;
  // The share of the engagement left when its interval ended, in [0, 1]: the mean of the slip
  // left (relative to the slip at the request) and the travel left to l_dogg,end (relative to
  // l_dogg,end); 0 when engaged, 1 when unknown. It falls to 0 as the engagement completes, so the
  // not-engaged penalty has no jump at the moment a gear engages just in time.
  double work_left = 0.0;
  // Engagement quality (0 where the event did not happen).
  bool engaged_cleanly = false;
  double slip_at_lock_rad_per_s = 0.0;    // |slip| when the shaft locked
  double throw_back_speed_m_per_s = 0.0;  // fastest throw-back from the dog teeth
  double tooth_faults = 0.0;              // teeth ratcheted plus bounces behind the tooth tips
  double second_force_peak_ratio = 0.0;   // double bump: indexing force peak / sync force peak
  std::string unclean_reason;             // empty when clean
};

/// The score of one case.
struct CaseScore {
  bool run_ok = false;        // the run reached its end (status "ok")
  bool all_engaged = false;   // ... and every requested gear engaged
  double objective = 0.0;     // mean over the engagements of the weighted terms, plus penalties
  std::vector<CensoredEngagement> engagements;
  bool all_engaged_cleanly = false;  // run ok, every gear engaged cleanly (else unclean_reason: "<gear>: <reason>")
  std::string unclean_reason;
};

/// Returns the censored metrics of every requested gear of `result` (a run of `duration_s` on a
/// sleeve whose dogging zone ends at `dogging_end_m`).
std::vector<CensoredEngagement> CensorEngagements(const sim::closed_loop::ClosedLoopResult& result,
                                                  double duration_s, double dogging_end_m);

/// Returns the clash term of one engagement: Σ w·C·tanh(u/C) over u = (|slip at lock| − tol)⁺/5 rad/s,
/// (throw-back − tol)⁺/0.1 m/s and (second force peak ratio − tol)⁺/(1/3), with the tolerances of
/// `clean` and C = kClashSaturation; a gear that did not engage pays (w_l + w_t + w_p)·C, so that not
/// engaging is never cheaper than any clash (graded over the clash, a step down when a gear engages).
double ClashPenalty(const CensoredEngagement& e, const sim::CleanEngagementParams& clean, const sim::TuneWeights& weights);

/// Scores `result`: per engagement  w_e·t_eng/0.4 s + w_s·t_sync/0.24 s + w_v·v_sync/0.1 m/s +
/// w_i·v_end/0.4 m/s + w_sat·t_saturated/0.1 s + w_sw·(active-line switches) + w_ne·work_left +
/// ClashPenalty (tolerances of config.simulation.clean_engagement), averaged over the case's
/// engagements; a run that did not reach its end adds w_ne once more.
CaseScore ScoreCase(const sim::closed_loop::ClosedLoopResult& result, const config::Config& config,
                    const sim::TuneWeights& weights);

}  // namespace dctsync::optimize
