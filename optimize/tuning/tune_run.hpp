#pragma once
// `dctsync tune`: for each operating point of the schedule, evaluate the baseline, optimize the
// design vector over the tuning set, scan the objective along the line baseline → tuned, and
// optionally trace the Pareto front engagement time vs end-stop speed.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimize/solver/options.hpp"
#include "optimize/solver/summary.hpp"
#include "optimize/tuning/case_generation.hpp"
#include "optimize/tuning/tuning_problem.hpp"
#include "optimize/tuning/validation.hpp"

namespace dctsync::optimize {

/// The physical lower bound of one engagement's synchronization time and the tuned time's ratio to
/// it: t_min = J_i·|Δω|·sin θ / (r_m·μ_cone·n_r·F_max), F_max = A·p_max of the active line (the
/// case's true plant; drag neglected).
struct SyncTimeBound {
  std::string case_name;
  sim::Gear gear = sim::Gear::kPositive;
  double slip_at_sync_start_rad_per_s = 0.0;
  double sync_time_s = 0.0;   // NaN if it did not synchronize
  double min_sync_time_s = 0.0;
  double ratio = 0.0;         // sync_time_s / min_sync_time_s
};

/// One point of the objective along the line x(t) = baseline + t·(tuned − baseline), clamped to the bounds.
struct LineScanPoint {
  double t = 0.0;
  double objective = 0.0;
  double max_violation = 0.0;  // max(0, max_i g_i)
};

/// One point of the ε-constraint front: min engagement-time objective s.t. worst end-stop speed <= ε.
struct ParetoPoint {
  double end_stop_speed_cap_m_per_s = 0.0;
  std::string status;
  bool feasible = false;
  int evaluations = 0;
  std::vector<double> x;
  TuningEvaluation evaluation;
};

/// One tune of the ensemble (tune.ensemble) and how it did on the selection draws.
struct EnsembleMember {
  std::uint64_t seed = 0;              // its tuning draws', solvers' and scenarios' contact draws' seed
  bool usable = false;                 // every constraint of its final tuning set met
  double tuning_objective = 0.0;       // on its final tuning set
  int evaluations = 0;                 // its own: solves, screening, line scan
  int selection_lost = 0;              // selection draws the baseline engages and it does not
  double selection_mean_objective = 0.0;           // its mean case objective on the selection draws
  double selection_baseline_mean_objective = 0.0;  // the baseline's there
  bool chosen = false;
};

/// True when `a` is to be kept over `b`: usable first, then fewer engagements lost on the selection
/// draws, then a lower mean objective there (a tie keeps `b`, the earlier one).
bool BetterEnsembleMember(const EnsembleMember& a, const EnsembleMember& b);

/// The result of tuning one operating point.
struct TunePointResult {
  std::vector<std::string> operating_point;  // the "PATH=VALUE" overrides of this point (empty: the base)
  config::Config baseline_config;             // the base at this point, derived gains frozen
  config::Config tuned_config;                // the same with the tuned design vector applied
  std::vector<DesignVariable> variables;
  std::vector<UncertainParameter> uncertainty_set;
  // Per case of the final tuning set (the generated cases last), in order: the values of a Monte
  // Carlo draw, nullopt for a scenario.
  std::vector<std::optional<UncertaintyDraw>> case_draws;
  std::vector<std::string> constraint_names;
  std::vector<double> baseline_x, tuned_x;
  // Where the search began: baseline_x, or — when the baseline gains break a margin constraint —
  // the closest point (scaled distance) that keeps them all, found without simulating.
  std::vector<double> start_x;
  TuningEvaluation baseline, tuned;  // on the final tuning set
  Summary summary;                   // the last solve's
  std::vector<GenerationRound> generation;  // one per solve, in order
  bool tuned_usable = false;  // usable stop, feasible, every gear engaged
  std::vector<SyncTimeBound> sync_time_bounds;  // tuned run's engagements
  std::vector<LineScanPoint> line_scan;
  std::vector<ParetoPoint> pareto;
  ValidationResult validation;  // held out: built-in scenarios and tune.validation_draws draws
  std::vector<EnsembleMember> ensemble;  // every tune of the ensemble, in order; the chosen one's details above
};

/// The whole `dctsync tune` result.
struct TuneResult {
  std::vector<TunePointResult> points;  // one per operating point, in schedule order
  double wall_s = 0.0;
  int evaluations = 0;  // over every point, baseline, line scan and Pareto evaluations included
  /// Returns true when every point's solver stopped usably with a feasible, all-engaging result.
  bool AllUsable() const;
};

/// What `dctsync tune` is doing, for a progress line.
struct TuneProgress {
  Progress solver;             // the solver's own progress (evaluations, best objective, elapsed)
  int point = 0, points = 1;   // operating point index and count
  int member = 0, members = 1;  // tune of the ensemble and their count
  int round = 0, rounds = 1;   // solve of the case generation, and the most there may be
  int tuning_cases = 0;        // the tuning set's size in this solve
  int evaluations_before = 0;  // spent by this point's earlier solves
  double elapsed_before_s = 0.0;  // since this point's first solve began
  // At the best feasible point so far: the case with the highest objective, and its objective.
  std::string worst_case;
  double worst_case_objective = 0.0;
  // Its first unclean engagement ("<case> <gear>: <reason>"), empty when every gear is clean.
  std::string unclean;
};

/// Receives a TuneProgress after every solver evaluation; return false to stop the run: the solve
/// ends at once and RunTune throws TuneStopped.
using TuneProgressCallback = std::function<bool(const TuneProgress&)>;

/// Thrown by RunTune when its progress callback asked it to stop; nothing of the run is kept.
struct TuneStopped : std::runtime_error {
  TuneStopped() : std::runtime_error("tune: stopped by its progress callback") {}
};

/// Returns the operating points of `schedule`: every (sample time, oil temperature) combination as
/// "PATH=VALUE" overrides; one empty point when the schedule is empty.
std::vector<std::vector<std::string>> OperatingPoints(const sim::TuneScheduleParams& schedule);

/// Returns the optimizer options of the `tune` section (seed from config.seed, evaluations in sequence).
Options OptimizerOptions(const config::Config& config);

/// Checks the `tune` section before any simulation (the algorithm name, and the design vector
/// against `base`); throws config::InputError naming the field.
void CheckTuneInput(const config::Config& base);

/// Runs `dctsync tune` on `base` (its tune section), resolving scenarios through `resolve`, then
/// the held-out validation of every point; `progress` (optional) sees every solver evaluation. Throws config::InputError on bad input before
/// any simulation; solver trouble is a status in the result.
TuneResult RunTune(const config::Config& base, const CaseResolver& resolve, const TuneProgressCallback& progress = {});

}  // namespace dctsync::optimize
