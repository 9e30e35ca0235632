#include "optimize/tuning/tune_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimize/parallel/parallel_map.hpp"
#include "optimize/solver/optimizer.hpp"
#include "optimize/solver/random.hpp"
#include "optimize/tuning/case_generation.hpp"
#include "optimize/tuning/default_design_vector.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"
#include "sim/plant/plant.hpp"

namespace dctsync::optimize {

namespace {

using config::InputError;

std::vector<DesignVariable> VariablesOf(const config::Config& base) {
  if (base.tune.variables.empty()) return DefaultDesignVariables(base);
  std::vector<DesignVariable> out;
  for (const auto& v : base.tune.variables) out.push_back({v.path, v.lower, v.upper, v.scale});
  return out;
}

// When the transport gains are tuned they are design variables, no longer derived from the model:
// their resolved values (the ZN seed of this operating point) are the start.
void FreezeTunedGains(config::Config& config, const std::vector<DesignVariable>& variables) {
  for (const auto& v : variables)
    if (v.path.rfind("controller.transport.", 0) == 0) config.controller.transport.derive_from_model = false;
}

double MaxViolation(const std::vector<double>& g) {
  double worst = 0.0;
  for (double v : g) worst = std::isfinite(v) ? std::max(worst, v) : std::numeric_limits<double>::infinity();
  return worst;
}

std::vector<SyncTimeBound> SyncTimeBounds(const TuningEvaluation& e, const std::vector<TuningCase>& cases) {
  std::vector<SyncTimeBound> out;
  for (std::size_t i = 0; i < e.cases.size(); ++i) {
    const sim::PlantParams truth = sim::plant::TruePlantParams(cases[i].config);
    const auto& cone = truth.synchronizer;
    const auto& h = truth.hydraulics;
    for (const auto& m : e.cases[i].result.engagements) {
      if (!std::isfinite(m.slip_at_sync_start_rad_per_s)) continue;
      const double force_N = (m.gear == sim::Gear::kPositive ? h.area_1_m2 : h.area_2_m2) * h.max_pressure_Pa;
      SyncTimeBound b{e.cases[i].name, m.gear, m.slip_at_sync_start_rad_per_s, m.sync_time_s()};
      b.min_sync_time_s = truth.shafts.input_inertia_kg_m2 * std::fabs(m.slip_at_sync_start_rad_per_s) *
                          std::sin(cone.cone_half_angle_deg * M_PI / 180.0) /
                          (cone.cone_mean_radius_m * cone.cone_friction * cone.friction_surfaces * force_N);
      b.ratio = b.sync_time_s / b.min_sync_time_s;
      out.push_back(b);
    }
  }
  return out;
}

// The ZN seed of table 4.5 may break the margin constraints (at 0.3·K̃ with K_i = 1/(2L) its phase
// margin is ≈7°). The search then starts from the point closest to it, in scaled units, that keeps
// every margin with a little slack: a linear-analysis-only solve (COBYLA), no simulation.
std::vector<double> MarginFeasibleStart(const TuningProblem& problem, const std::vector<double>& x0,
                                        const Options& options) {
  const auto margins_ok = [](const std::vector<double>& g) {
    return std::all_of(g.begin(), g.end(), [](double v) { return std::isfinite(v) && v <= 0.0; });
  };
  if (margins_ok(problem.MarginConstraints(x0))) return x0;
  constexpr double kSlack = 0.01;
  Problem p = problem.ToProblem();
  p.start = x0;
  p.constraint_names.resize(2 * TransportStatePaths().size());
  p.num_constraints = static_cast<int>(p.constraint_names.size());
  p.evaluate = [&](const std::vector<double>& x) {
    double distance = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) distance += std::pow((x[i] - x0[i]) / p.scale[i], 2);
    std::vector<double> g = problem.MarginConstraints(x);
    for (double& v : g) v += kSlack;
    return Evaluation{distance, g};
  };
  Options o = options;
  o.algorithm = "nlopt:LN_COBYLA";
  o.max_evaluations = 4000;
  o.multi_start = 1;
  o.restarts = 0;
  o.progress = {};
  o.record_history = false;
  const Summary s = Minimize(p, o);
  return s.feasible && margins_ok(problem.MarginConstraints(s.x)) ? s.x : x0;
}

// The worst case of an evaluation (highest objective) and its first unclean engagement.
void DescribeWorst(const TuningEvaluation& e, TuneProgress& out) {
  out.worst_case.clear();
  out.unclean.clear();
  for (const auto& c : e.cases) {
    if (out.worst_case.empty() || c.score.objective > out.worst_case_objective) {
      out.worst_case = c.name;
      out.worst_case_objective = c.score.objective;
    }
    if (out.unclean.empty() && !c.score.all_engaged_cleanly) out.unclean = c.name + " " + c.score.unclean_reason;
  }
}

// Solves `problem` from `start`; `progress` (optional) sees after every evaluation the best feasible
// point's worst case.
Summary Solve(const TuningProblem& problem, const std::vector<double>& start, Options options,
                          const TuneProgressCallback& progress, TuneProgress state) {
  Problem p = problem.ToProblem();
  p.start = start;
  bool stopped = false;
  if (progress) {
    // Evaluations run in sequence (OptimizerOptions: threads = 1), so the state needs no lock.
    double best = std::numeric_limits<double>::infinity();
    p.evaluate = [&](const std::vector<double>& x) {
      const TuningEvaluation e = problem.Evaluate(x);
      if (e.valid && MaxViolation(e.constraints) <= options.constraint_tolerance && e.objective < best) {
        best = e.objective;
        DescribeWorst(e, state);
      }
      return Evaluation{e.objective, e.constraints};
    };
    options.progress = [&](const Progress& solver) {
      state.solver = solver;
      stopped = stopped || !progress(state);
      return !stopped;
    };
  }
  const Summary summary = Minimize(p, options);
  if (stopped) throw TuneStopped();
  return summary;
}

std::vector<LineScanPoint> LineScan(const TuningProblem& problem, const std::vector<double>& from,
                                    const std::vector<double>& to, int points) {
  const auto& vars = problem.vector().variables();
  std::vector<LineScanPoint> out;
  for (int j = 0; j < points; ++j) {
    const double t = points == 1 ? 1.0 : -0.25 + 1.5 * j / (points - 1);
    std::vector<double> x(from.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = std::clamp(from[i] + t * (to[i] - from[i]), vars[i].lower, vars[i].upper);
    const TuningEvaluation e = problem.Evaluate(x);
    out.push_back({t, e.objective, MaxViolation(e.constraints)});
  }
  return out;
}

// The ε-constraint front: first the fastest engagement without a cap, then caps on the worst
// end-stop speed from that point's speed down to 30% of it, each warm-started from the previous.
std::vector<ParetoPoint> ParetoFront(const config::Config& base, const std::vector<TuningCase>& cases,
                                     const std::vector<DesignVariable>& variables, const TuningGoal& goal,
                                     const std::vector<double>& start, Options options, int threads, int& evaluations) {
  const int n_points = base.tune.pareto_points;
  TuningGoal front_goal = goal;
  // Engagement time alone (every other term zero), a gear that does not engage still paying its penalty.
  front_goal.weights = sim::TuneWeights{.engagement_time = 1.0,
                                        .sync_time = 0.0,
                                        .sleeve_speed_at_sync = 0.0,
                                        .sleeve_speed_at_end_stop = 0.0,
                                        .not_engaged_penalty = goal.weights.not_engaged_penalty,
                                        .saturation_penalty = 0.0,
                                        .line_switch_penalty = 0.0,
                                        .slip_at_lock_excess = 0.0,
                                        .tooth_fault_excess = 0.0,
                                        .second_force_peak_excess = 0.0};
  front_goal.no_worse_than.reset();
  options.max_evaluations =
      std::max(4 * static_cast<int>(variables.size()), base.tune.max_evaluations / (n_points + 1));
  auto solve = [&](std::optional<double> cap, const std::vector<double>& from) {
    front_goal.end_stop_speed_cap_m_per_s = cap;
    const TuningProblem problem(base, cases, variables, front_goal, threads);
    const Summary s = Solve(problem, from, options, {}, {});
    ParetoPoint p;
    p.end_stop_speed_cap_m_per_s = cap.value_or(std::numeric_limits<double>::infinity());
    p.status = std::string(ToString(s.status));
    p.feasible = s.feasible;
    p.evaluations = s.evaluations + 1;
    p.x = s.x.empty() ? from : s.x;
    p.evaluation = problem.Evaluate(p.x);
    evaluations += p.evaluations;
    return p;
  };
  std::vector<ParetoPoint> front{solve(std::nullopt, start)};
  const double fastest_speed = front.front().evaluation.aggregate.worst_sleeve_speed_at_end_stop_m_per_s;
  for (int k = 1; k < n_points; ++k) {
    const double cap = fastest_speed * (1.0 - 0.7 * k / std::max(1, n_points - 1));
    front.push_back(solve(cap, front.back().x));
  }
  return front;
}

// The tuning problem on `cases` with the goal of `tune`, its baseline evaluation, and — with
// tune.no_worse_than_baseline — the baseline's worst-case metrics on these cases as constraints.
struct ProblemOnCases {
  TuningProblem problem;
  TuningEvaluation baseline;
};

ProblemOnCases ProblemOn(const config::Config& baseline_config, const std::vector<TuningCase>& cases,
                         const std::vector<DesignVariable>& variables, const std::vector<double>& baseline_x,
                         int threads) {
  TuningGoal goal = GoalOf(baseline_config.tune);
  const TuningProblem plain(baseline_config, cases, variables, goal, threads);
  const TuningEvaluation first = plain.Evaluate(baseline_x);
  if (baseline_config.tune.no_worse_than_baseline && first.valid) goal.no_worse_than = first.aggregate;
  TuningProblem problem(baseline_config, cases, variables, goal, threads);
  TuningEvaluation baseline = problem.Reconstrained(first, baseline_x);
  return {std::move(problem), std::move(baseline)};
}

// Spends `share` of what is left of the evaluation and wall-time budgets of `full`.
Options RoundOptions(const Options& full, double share, int evaluations_spent, double seconds_spent) {
  Options o = full;
  o.max_evaluations = std::max(1, static_cast<int>(share * (full.max_evaluations - evaluations_spent)));
  if (std::isfinite(full.max_time_s)) o.max_time_s = std::max(1.0, share * (full.max_time_s - seconds_spent));
  return o;
}

// One tune of an operating point: the solves of the case generation, the line scan and the Pareto
// front (no validation).
TunePointResult TuneMember(const config::Config& base, const CaseResolver& resolve,
                           const std::vector<std::string>& point, const TuneProgressCallback& progress,
                           TuneProgress state, int& evaluations) {
  const auto started = std::chrono::steady_clock::now();
  const auto seconds_since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  TunePointResult r;
  r.operating_point = point;
  r.baseline_config = resolve(std::nullopt, point);
  r.variables = VariablesOf(r.baseline_config);
  FreezeTunedGains(r.baseline_config, r.variables);
  r.uncertainty_set = UncertaintySetOf(r.baseline_config);
  std::vector<TuningCase> cases = BuildTuningCases(r.baseline_config, resolve, point);
  std::vector<TuningCase> pool = BuildScreeningCases(r.baseline_config, resolve, point);
  for (auto* set : {&cases, &pool})
    for (auto& c : *set) FreezeTunedGains(c.config, r.variables);
  const int threads = ResolveThreadCount(base.tune.threads);
  ScreeningPool screening(r.baseline_config, std::move(pool), r.variables, threads);
  const int rounds = screening.empty() ? 0 : r.baseline_config.tune.generation_rounds;

  const Options full = OptimizerOptions(base);
  int spent = 0;
  std::optional<ProblemOnCases> on;
  std::vector<double> x;
  state.rounds = rounds + 1;
  r.baseline_x = DesignVector(r.variables, r.baseline_config, "tune.variables").start();
  for (int round = 0; round <= rounds; ++round) {
    on.emplace(ProblemOn(r.baseline_config, cases, r.variables, r.baseline_x, threads));
    ++evaluations;
    if (round == 0) {
      r.start_x = MarginFeasibleStart(on->problem, r.baseline_x, full);
      x = r.start_x;
    }
    const double elapsed_s = seconds_since_start();
    state.round = round;
    state.tuning_cases = static_cast<int>(cases.size());
    state.evaluations_before = spent;
    state.elapsed_before_s = elapsed_s;
    Options options = RoundOptions(full, RoundBudgetShare(round, rounds), spent, elapsed_s);
    if (round > 0) options.algorithm = base.tune.refine_solver;
    r.summary = Solve(on->problem, x, options, progress, state);
    spent += r.summary.evaluations;
    // A repair that found no feasible point keeps the point it started from.
    const bool accepted = !r.summary.x.empty() && (round == 0 || r.summary.feasible);
    if (accepted) x = r.summary.x;
    GenerationRound g{static_cast<int>(cases.size()), r.summary.evaluations, std::string(ToString(r.summary.status)),
                      r.summary.objective, accepted, 0, {}, {}, r.summary.algorithm};
    const bool budget_left = spent < full.max_evaluations &&
                             (!std::isfinite(full.max_time_s) || seconds_since_start() < full.max_time_s);
    if (round < rounds && budget_left)
      evaluations += screening.Grow(r.baseline_x, x, r.baseline_config.tune.cases_added_per_round, cases, g);
    r.generation.push_back(g);
    if (g.added.empty()) break;
  }
  evaluations += spent;
  const TuningProblem& problem = on->problem;
  for (const auto& c : cases) r.case_draws.push_back(c.monte_carlo ? std::optional(c.draw) : std::nullopt);
  r.constraint_names = problem.ConstraintNames();
  r.baseline = on->baseline;
  r.tuned_x = x;
  r.tuned = problem.Evaluate(r.tuned_x);
  ++evaluations;
  r.tuned_config = r.tuned.valid ? problem.ConfigAt(r.tuned_x) : r.baseline_config;
  r.tuned_usable = IsUsable(r.summary.status) && r.tuned.valid &&
                   MaxViolation(r.tuned.constraints) <= full.constraint_tolerance && r.tuned.aggregate.all_engaged;
  r.sync_time_bounds = SyncTimeBounds(r.tuned, cases);
  r.line_scan = LineScan(problem, r.baseline_x, r.tuned_x, base.tune.line_scan_points);
  evaluations += base.tune.line_scan_points;
  if (base.tune.pareto_points > 0)
    r.pareto = ParetoFront(r.baseline_config, cases, r.variables, problem.goal(), r.tuned_x, full, threads, evaluations);
  return r;
}

// The point `r` reports: the tuned one, or the baseline where the tuned one is invalid.
const std::vector<double>& ReportedX(const TunePointResult& r) { return r.tuned.valid ? r.tuned_x : r.baseline_x; }

DesignVector VectorOf(const TunePointResult& r) { return DesignVector(r.variables, r.baseline_config, "tune.variables"); }

// Sets `m`'s engagements lost to the baseline and both mean objectives on the selection draws, the
// tuned runs of `r` against `baseline`, the baseline's runs there (made once for every member).
void Select(const TunePointResult& r, const std::vector<TuningCase>& selection, const std::vector<CaseOutcome>& baseline,
            const sim::TuneWeights& weights, int threads, EnsembleMember& m) {
  const std::vector<CaseOutcome> tuned = RunTuned(selection, VectorOf(r), ReportedX(r), weights, threads);
  std::vector<CaseScore> tuned_scores, baseline_scores;
  for (std::size_t i = 0; i < tuned.size(); ++i) {
    m.selection_lost += LostEngagement(baseline[i].score, tuned[i].score) ? 1 : 0;
    tuned_scores.push_back(tuned[i].score);
    baseline_scores.push_back(baseline[i].score);
  }
  m.selection_mean_objective = MeanObjective(tuned_scores);
  m.selection_baseline_mean_objective = MeanObjective(baseline_scores);
}

// Member k's seed: `seed` itself for the first, a derived one for every other.
std::uint64_t MemberSeed(std::uint64_t seed, int k) {
  constexpr std::uint64_t kEnsembleStream = 0x656e'7365'0000'0000ULL;
  return k == 0 ? seed : DeriveSeed(seed, kEnsembleStream + static_cast<std::uint64_t>(k));
}

// The tune.ensemble tunes of an operating point, the one that does best on the selection draws
// (usable first, then the fewest engagements lost to the baseline, then the mean objective), and
// its held-out validation.
TunePointResult TuneOperatingPoint(const config::Config& base, const CaseResolver& resolve,
                                   const std::vector<std::string>& point, const TuneProgressCallback& progress,
                                   TuneProgress state, int& evaluations) {
  const int members = base.tune.ensemble;
  const int threads = ResolveThreadCount(base.tune.threads);
  const config::Config at_point = resolve(std::nullopt, point);
  const std::vector<TuningCase> selection = members > 1 ? BuildSelectionCases(at_point, resolve, point)
                                                        : std::vector<TuningCase>{};
  const sim::TuneWeights weights = GoalOf(at_point.tune).weights;
  const std::vector<CaseOutcome> selection_baseline = RunBaseline(selection, weights, threads);
  state.members = members;
  std::optional<TunePointResult> chosen;
  std::vector<EnsembleMember> ensemble;
  std::size_t best = 0;
  for (int k = 0; k < members; ++k) {
    config::Config member_base = base;
    member_base.seed = MemberSeed(base.seed, k);
    member_base.tune.max_time_s = base.tune.max_time_s / members;
    member_base.tune.max_evaluations = std::max(1, base.tune.max_evaluations / members);
    std::vector<std::string> member_point = point;
    if (k > 0) member_point.push_back("seed=" + std::to_string(member_base.seed));
    state.member = k;
    const int before = evaluations;
    TunePointResult r = TuneMember(member_base, resolve, member_point, progress, state, evaluations);
    EnsembleMember m{member_base.seed, r.tuned_usable, r.tuned.objective, evaluations - before, 0, 0.0, 0.0, false};
    if (!selection.empty()) Select(r, selection, selection_baseline, weights, threads, m);
    const bool best_so_far = ensemble.empty() || BetterEnsembleMember(m, ensemble[best]);
    ensemble.push_back(m);
    if (best_so_far) {
      best = ensemble.size() - 1;
      chosen = std::move(r);
    }
  }
  ensemble[best].chosen = true;
  TunePointResult r = std::move(*chosen);
  r.operating_point = point;
  r.ensemble = std::move(ensemble);
  r.validation = RunValidation(BuildValidationCases(at_point, resolve, point), VectorOf(r), ReportedX(r), weights,
                               r.baseline.margins, r.tuned.valid ? r.tuned.margins : r.baseline.margins, threads);
  return r;
}

}  // namespace

bool BetterEnsembleMember(const EnsembleMember& a, const EnsembleMember& b) {
  if (a.usable != b.usable) return a.usable;
  if (a.selection_lost != b.selection_lost) return a.selection_lost < b.selection_lost;
  return a.selection_mean_objective < b.selection_mean_objective;
}

bool TuneResult::AllUsable() const {
  return std::all_of(points.begin(), points.end(), [](const TunePointResult& p) { return p.tuned_usable; });
}

std::vector<std::vector<std::string>> OperatingPoints(const sim::TuneScheduleParams& schedule) {
  auto or_unset = [](const std::vector<double>& v) {
    std::vector<std::optional<double>> out(v.begin(), v.end());
    if (out.empty()) out.push_back(std::nullopt);
    return out;
  };
  std::vector<std::vector<std::string>> points;
  for (const auto& ts : or_unset(schedule.sample_times_s))
    for (const auto& temperature : or_unset(schedule.oil_temperatures_C)) {
      std::vector<std::string> sets;
      if (ts) sets.push_back("controller.sample_time_s=" + config::ShortestNumber(*ts));
      if (temperature) sets.push_back("scenario.oil_temperature_C=" + config::ShortestNumber(*temperature));
      points.push_back(sets);
    }
  return points;
}

Options OptimizerOptions(const config::Config& config) {
  const auto& tune = config.tune;
  Options o;
  o.algorithm = tune.solver;
  o.max_evaluations = tune.max_evaluations;
  o.max_time_s = tune.max_time_s;
  o.xtol_rel = tune.xtol_rel;
  o.ftol_rel = tune.ftol_rel;
  o.kkt_tolerance = 1.0e-4;
  o.constraint_tolerance = kTuneConstraintTolerance;
  o.seed = config.seed;
  o.multi_start = tune.multi_start;
  o.restarts = tune.restarts;
  o.threads = 1;  // evaluations in sequence; each one simulates its cases on tune.threads threads
  o.fd_relative_step = tune.fd_relative_step;
  return o;
}

void CheckTuneInput(const config::Config& base) {
  try {
    MakeOptimizer(base.tune.solver);
  } catch (const std::invalid_argument& e) {
    throw InputError("tune.solver = \"" + base.tune.solver + "\"; " + e.what());
  }
  try {
    MakeOptimizer(base.tune.refine_solver);
  } catch (const std::invalid_argument& e) {
    throw InputError("tune.refine_solver = \"" + base.tune.refine_solver + "\"; " + e.what());
  }
  try {
    ValidateOptions(OptimizerOptions(base));
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("tune: ") + e.what());
  }
  DesignVector(VariablesOf(base), base, "tune.variables");
}

TuneResult RunTune(const config::Config& base, const CaseResolver& resolve, const TuneProgressCallback& progress) {
  CheckTuneInput(base);
  const auto started = std::chrono::steady_clock::now();
  TuneResult result;
  const auto points = OperatingPoints(base.tune.schedule);
  // Every operating point's configuration and tuning set is resolved before the first simulation,
  // so that bad input (a scenario name, a schedule value) stops the run before any work.
  for (const auto& point : points) {
    const config::Config at = resolve(std::nullopt, point);
    CheckTuneInput(at);
    BuildTuningCases(at, resolve, point);
    BuildValidationCases(at, resolve, point);
  }
  TuneProgress state;
  state.points = static_cast<int>(points.size());
  for (const auto& point : points) {
    result.points.push_back(TuneOperatingPoint(base, resolve, point, progress, state, result.evaluations));
    ++state.point;
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace dctsync::optimize
