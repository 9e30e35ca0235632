#pragma once
// Held-out validation: baseline and tuned controller on every built-in scenario (each with its own
// settings, only the tuned leaves applied) and on draws the tuner never saw.

#include <optional>
#include <string>
#include <vector>

#include "optimize/tuning/tuning_problem.hpp"

namespace dctsync::optimize {

/// How well a case went: 0 a gear did not engage (or the run failed), 1 every gear engaged, 2 every gear engaged cleanly.
int EngagementGrade(const CaseScore& score);

/// Returns `case_config` with the design vector's leaves set to `x` and nothing else changed (the
/// case's own sample time, prediction, detent compensation kept; tuned transport gains frozen).
/// Throws config::InputError when the result breaks a rule.
config::Config WithTunedLeaves(const DesignVector& vector, const config::Config& case_config, const std::vector<double>& x);

/// A few trace columns of one run, for the figures of tune.html (figs. 5.1/5.2).
struct TraceExcerpt {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // one vector per column
};

/// One held-out case, baseline beside tuned.
struct ValidationCase {
  std::string name;
  bool monte_carlo = false;
  UncertaintyDraw draw;
  CaseOutcome baseline, tuned;
};

/// The figures' runs: a case name and both traces.
struct ValidationFigure {
  std::string case_name;
  std::string why;  // "normal conditions", "worst validation case (highest tuned objective)"
  TraceExcerpt baseline, tuned;
};

/// A case in which the tuned controller lost an engagement the baseline made, run again with the
/// tuned controller for longer: does the gear engage late, or never?
struct LostCaseRerun {
  std::string name;
  double duration_s = 0.0;            // the rerun's end: the case's own plus kLostCaseExtension_s
  bool all_engaged = false;           // every requested gear engaged by then
  std::optional<double> after_end_s;  // when it did: the last engagement, after the case's own end
};

/// How much longer a lost case is rerun: the 0.6 s each gear of the chapter-5 schedule gets.
inline constexpr double kLostCaseExtension_s = 0.6;

/// The whole held-out validation of one operating point.
struct ValidationResult {
  std::vector<ValidationCase> cases;  // built-in scenarios, then draws
  AggregateMetrics baseline_aggregate, tuned_aggregate;
  double baseline_mean_objective = 0.0, tuned_mean_objective = 0.0;
  // Cases where the tuned controller does worse than the baseline by EngagementGrade, by name.
  std::vector<std::string> regressions;
  std::vector<LostCaseRerun> lost_reruns;  // the regressions with an engagement lost, in that order
  std::vector<ValidationFigure> figures;   // `normal` and the worst case
};

/// True when the baseline engaged every gear of a case and the tuned controller did not.
bool LostEngagement(const CaseScore& baseline, const CaseScore& tuned);

/// Runs every case with its own configuration (the baseline), scored with `weights`, on `threads`
/// threads (results in case order, independent of the count).
std::vector<CaseOutcome> RunBaseline(const std::vector<TuningCase>& cases, const sim::TuneWeights& weights, int threads);

/// Runs every case with the design vector's leaves set to `tuned_x` (WithTunedLeaves), as RunBaseline.
std::vector<CaseOutcome> RunTuned(const std::vector<TuningCase>& cases, const DesignVector& vector,
                                  const std::vector<double>& tuned_x, const sim::TuneWeights& weights, int threads);

/// Returns the mean case objective of `scores` (0 when there are none).
double MeanObjective(const std::vector<CaseScore>& scores);

/// One acceptance criterion of a tuned controller on the validation set (docs/commands/tune.md).
struct ValidationCriterion {
  std::string name;
  bool pass = false;
  std::string detail;  // the numbers that decide it
};

/// Returns the criteria: every case the baseline engages the tuned engages too; the tuned engages
/// cleanly in every built-in scenario and in >= 95 % of the draws; it is no worse than the baseline
/// on the worst sync time, engagement time and both sleeve speeds, and >= 20 % better on the mean
/// objective; its transport loops keep `min_gain_margin_dB` and `min_phase_margin_deg`.
std::vector<ValidationCriterion> ValidationCriteria(const ValidationResult& v, double min_gain_margin_dB,
                                                    double min_phase_margin_deg);

/// Runs the baseline (each case's own configuration) and the tuned controller (WithTunedLeaves at
/// `tuned_x`) on `cases`, on `threads` threads (results in case order, independent of the count),
/// scored with `weights`; `margins_*` are the transport loops of the two controllers.
ValidationResult RunValidation(const std::vector<TuningCase>& cases, const DesignVector& vector,
                               const std::vector<double>& tuned_x, const sim::TuneWeights& weights,
                               const std::vector<sim::StateLoopMargins>& margins_baseline,
                               const std::vector<sim::StateLoopMargins>& margins_tuned, int threads);

}  // namespace dctsync::optimize
