#pragma once
// The `tune` section: design vector, tuning set, objective weights, constraints, solver budget.

#include <string>
#include <vector>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

/// One tuned configuration field (any numeric path of `dctsync config --dump`).
struct TuneVariableParams {
  std::string path;
  double lower = 0.0;
  double upper = 0.0;
  double scale = 0.0;  // 0: upper − lower

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("path", s.path);
    v.Number("lower", s.lower);
    v.Number("upper", s.upper);
    v.Number("scale", s.scale, Rule::NonNegative());
  }
};

/// How the per-scenario objectives are combined.
enum class Aggregation { kMean, kWorst, kCvar };

/// Weights of the objective terms; each term is made dimensionless by its reference value and
/// averaged over a case's engagements (optimize/tuning/case_score.hpp). An engagement that did not
/// finish counts its time until the end of its interval.
struct TuneWeights {
  double engagement_time = 1.0;        // per 0.4 s (section 5.1's positive-gear engagement)
  double sync_time = 0.5;              // per 0.24 s (section 5.1)
  double sleeve_speed_at_sync = 0.5;   // per 0.1 m/s (fig. 5.1 bound)
  double sleeve_speed_at_end_stop = 1.0;  // per 0.4 m/s (fig. 5.1)
  double not_engaged_penalty = 10.0;   // per gear that does not engage (and once more per run that fails)
  double saturation_penalty = 0.5;     // per 0.1 s with an active line at p_max
  double line_switch_penalty = 0.2;    // per switch of the active line during synchronization
  // Clash: the excess of each engagement-quality metric over its simulation.clean_engagement
  // tolerance, graded (0 when within it), so the tuner sees how far from clean a gear is even
  // when no controller near the baseline engages cleanly. Per the scales of the constraints
  // (ScoreReferences): 5 rad/s of slip at lock (Ω_end), one tooth fault (a ratcheted tooth or a
  // bounce behind the tooth tips), 1/3 of second force peak ratio (the double-bump rule). One unit weighs as much as
  // 0.4 s of engagement time or an end-stop impact at 0.4 m/s: a clash is a defect the driver
  // hears and the teeth wear from, not a comfort term.
  double slip_at_lock_excess = 1.0;
  double tooth_fault_excess = 1.0;
  double second_force_peak_excess = 1.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("engagement_time", s.engagement_time, Rule::NonNegative());
    v.Number("sync_time", s.sync_time, Rule::NonNegative());
    v.Number("sleeve_speed_at_sync", s.sleeve_speed_at_sync, Rule::NonNegative());
    v.Number("sleeve_speed_at_end_stop", s.sleeve_speed_at_end_stop, Rule::NonNegative());
    v.Number("not_engaged_penalty", s.not_engaged_penalty, Rule::NonNegative());
    v.Number("saturation_penalty", s.saturation_penalty, Rule::NonNegative());
    v.Number("line_switch_penalty", s.line_switch_penalty, Rule::NonNegative());
    v.Number("slip_at_lock_excess", s.slip_at_lock_excess, Rule::NonNegative());
    v.Number("tooth_fault_excess", s.tooth_fault_excess, Rule::NonNegative());
    v.Number("second_force_peak_excess", s.second_force_peak_excess, Rule::NonNegative());
  }
};

/// Operating points of a gain schedule: every combination of the listed sample times and oil
/// temperatures is tuned on its own (an empty list keeps the configuration's value).
struct TuneScheduleParams {
  std::vector<double> sample_times_s;
  std::vector<double> oil_temperatures_C;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Numbers("sample_times_s", s.sample_times_s, Rule::Above(0.0, 1.0), "s");
    v.Numbers("oil_temperatures_C", s.oil_temperatures_C, Rule::Between(-40.0, 150.0), "degC");
  }
};

/// Most Monte Carlo draws of the tuning set: each costs one simulation per scenario per evaluation.
inline constexpr int kMaxMonteCarloDraws = 10000;

/// The `tune` section.
struct TuneParams {
  // Controlled random search (CRS2, global, seeded) with the exact-penalty route for the
  // constraints: on the default tuning set it ended lower than SBPLX, COBYLA with restarts and
  // MLSL+COBYLA, and the small jumps of the sampled metrics defeat Ipopt's finite-difference
  // gradients (docs/studies/2026-12-14-tuning-solver-choice.md). The local methods stop in the
  // first of many shallow minima.
  std::string solver = "nlopt:GN_CRS2_LM";
  // Shared evenly by the tunes of the ensemble (`ensemble`): 5000 each by default.
  int max_evaluations = 20000;
  double max_time_s = 240.0;
  int multi_start = 1;
  // Restarts of a converged local search from its best point while they improve (the sampled
  // metrics have small jumps that shrink a trust region early).
  int restarts = 10;
  int threads = 0;  // 0: all cores
  // Empty: the default design vector (transport PID per state and the seven manual parameters).
  std::vector<TuneVariableParams> variables;
  std::vector<std::string> scenarios = {"normal", "cold_positive_slip", "cold_negative_slip"};
  // Draws of the uncertainty set (optimize/tuning/uncertainty_set.hpp: table 5.1, detent, drag,
  // masses, J_i, sensor) on the base scenario, from the tuning stream of `seed`.
  int monte_carlo_draws = 4;
  double monte_carlo_factor_low = 0.5;   // the spread of every factor (the thesis' ±50 %), cut to
  double monte_carlo_factor_high = 1.5;  // the physical ranges of docs/reference.md
  // Held-out draws (an independent stream of `seed`), run after the solve with every built-in scenario.
  int validation_draws = 200;
  // An ensemble of `ensemble` tunes, each from its own seed (its tuning and screening draws, the
  // solvers' draws, the scenarios' contact draws; the first from `seed` itself). Each tuned point is
  // run on `selection_draws` draws of a third stream of `seed`, independent of the tuning and the
  // validation draws; kept is the first usable one with the fewest engagements lost to the baseline
  // there, then the best mean objective there; only it is validated. One tune's outcome follows its
  // path; the ensemble evens that out (docs/studies/2026-12-22-tuning-ensemble.md). The tunes
  // share tune.max_evaluations and tune.max_time_s evenly.
  int ensemble = 4;
  int selection_draws = 60;
  // Case generation (optimize/tuning/case_generation.hpp): after each solve the tuned point is
  // screened on `screening_draws` further draws of the tuning stream; up to `cases_added_per_round`
  // on which it loses to the baseline join the tuning set and the solve resumes, at most
  // `generation_rounds` times. The budget (max_evaluations, max_time_s) is shared by the solves.
  // The solves after the first repair and refine its result with the local `refine_solver`: a
  // new CRS2 population would spend most of its share on random points far from it. Three rounds,
  // not two: the point of the last solve is never screened, and with two the default tune lost
  // more held-out cases (docs/studies/2026-12-16-robust-tuning-decisions.md).
  int generation_rounds = 3;
  std::string refine_solver = "nlopt:LN_COBYLA";
  int screening_draws = 40;
  int cases_added_per_round = 3;
  // CVaR of the case objectives, the mean of the worse half, is the default: the mean let the
  // tuner trade a hard case for easy ones (better on the tuning cases, not on the held-out ones:
  // docs/studies/2026-12-16-robust-tuning-decisions.md); the worst case follows one case, the
  // others stop mattering, and a draw no controller in the box engages would freeze it. The tail
  // the CVaR weighs is where the generated cases land.
  Aggregation aggregation = Aggregation::kCvar;
  double cvar_level = 0.5;             // CVaR: mean of the worst (1 − level) share
  // Worst-case constraints over the tuning set: every gear engages, and the slip at lock, the
  // throw-back speed and the second force peak stay within simulation.clean_engagement — with
  // no_worse_than_baseline, within the larger of the tolerance and the baseline's worst value
  // (optimize/tuning/tuning_problem.hpp says why).
  bool clean_engagement = true;
  TuneWeights weights;
  double min_gain_margin_dB = 6.0;
  double min_phase_margin_deg = 45.0;
  // Constrain the worst-case sync time, engagement time and both sleeve speeds to the baseline's.
  bool no_worse_than_baseline = true;
  // Stopping tolerances on the scaled design vector and the objective, relative.
  double xtol_rel = 1.0e-4;
  double ftol_rel = 1.0e-6;
  // Finite-difference step of Ipopt's gradients, relative to the scaled variable (box = [0, 1]):
  // large enough to step over the sampling granularity of the simulated metrics.
  double fd_relative_step = 1.0e-3;
  // Points of the objective along the line from the baseline through the tuned point (0: none).
  int line_scan_points = 13;
  // Points of the ε-constraint front engagement time vs worst end-stop speed (0: none; --pareto N).
  int pareto_points = 0;
  TuneScheduleParams schedule;
  // A calibrate.json: its 95 % intervals replace the uncertainty set's range of every truth factor
  // whose plant leaf it estimated (optimize/calibration/calibrated_uncertainty.hpp); empty: none.
  std::string uncertainty_from;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("solver", s.solver);
    v.Integer("max_evaluations", s.max_evaluations, Rule::AtLeast(1));
    v.Number("max_time_s", s.max_time_s, Rule::Positive(), "s");
    v.Integer("multi_start", s.multi_start, Rule::AtLeast(1));
    v.Integer("restarts", s.restarts, Rule::Between(0, 1000));
    v.Integer("threads", s.threads, Rule::NonNegative());
    v.List("variables", s.variables);
    v.Strings("scenarios", s.scenarios);
    v.Integer("monte_carlo_draws", s.monte_carlo_draws, Rule::Between(0, kMaxMonteCarloDraws));
    v.Number("monte_carlo_factor_low", s.monte_carlo_factor_low, Rule::Positive());
    v.Number("monte_carlo_factor_high", s.monte_carlo_factor_high, Rule::Positive());
    v.Integer("validation_draws", s.validation_draws, Rule::Between(0, 100000));
    v.Integer("ensemble", s.ensemble, Rule::Between(1, 64));
    v.Integer("selection_draws", s.selection_draws, Rule::Between(0, 100000));
    v.Integer("generation_rounds", s.generation_rounds, Rule::Between(0, 20));
    v.Text("refine_solver", s.refine_solver);
    v.Integer("screening_draws", s.screening_draws, Rule::Between(0, 100000));
    v.Integer("cases_added_per_round", s.cases_added_per_round, Rule::Between(1, 100));
    v.Choice("aggregation", s.aggregation,
             config::Choices<Aggregation>{{"mean", Aggregation::kMean}, {"worst", Aggregation::kWorst},
                                          {"cvar", Aggregation::kCvar}});
    v.Number("cvar_level", s.cvar_level, Rule::Between(0.0, 0.99));
    v.Flag("clean_engagement", s.clean_engagement);
    v.Group("weights", s.weights);
    v.Number("min_gain_margin_dB", s.min_gain_margin_dB, Rule::Any(), "dB");
    v.Number("min_phase_margin_deg", s.min_phase_margin_deg, Rule::Any(), "deg");
    v.Flag("no_worse_than_baseline", s.no_worse_than_baseline);
    v.Number("xtol_rel", s.xtol_rel, Rule::NonNegative());
    v.Number("ftol_rel", s.ftol_rel, Rule::NonNegative());
    v.Number("fd_relative_step", s.fd_relative_step, Rule::Between(1.0e-8, 0.1));
    v.Integer("line_scan_points", s.line_scan_points, Rule::Between(0, 1000));
    v.Integer("pareto_points", s.pareto_points, Rule::Between(0, 100));
    v.Group("schedule", s.schedule);
    v.Text("uncertainty_from", s.uncertainty_from);
  }
  void Check(const config::Checker& c) const {
    c.Require(monte_carlo_factor_low <= monte_carlo_factor_high, "monte_carlo_factor_low", monte_carlo_factor_low, "",
              "must be <= monte_carlo_factor_high (" + config::FormatNumber(monte_carlo_factor_high) + ")");
  }
};

}  // namespace dctsync::sim
