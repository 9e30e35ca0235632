#include "optimize/tuning/validation.hpp"

#include <algorithm>

#include "optimize/parallel/parallel_map.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::optimize {

namespace {

// The columns of figs. 5.1/5.2: sleeve position with the reference, sleeve velocity, sync force, slip, state.
const char* const kFigureColumns[] = {"t_s",           "sleeve_position_m", "position_reference_m", "sleeve_velocity_m_per_s",
                                      "sync_force_N", "slip_rad_per_s",    "state"};
constexpr double kFigureRowInterval_s = 0.002;
// Acceptance: clean in at least this share of the draws; the mean objective at least this much better.
constexpr double kMinCleanDrawShare = 0.95;
constexpr double kMinMeanImprovement = 0.20;

CaseOutcome Simulate(const std::string& name, const std::function<config::Config()>& build,
                     const sim::TuneWeights& weights) {
  CaseOutcome o;
  o.name = name;
  config::Config config;
  try {
    config = build();
    o.result = sim::closed_loop::RunClosedLoop(config);
  } catch (const config::InputError& error) {
    o.result.message = error.what();
  }
  o.score = ScoreCase(o.result, config, weights);
  return o;
}

// Empty when the configuration cannot be built (its row in the validation table says why).
TraceExcerpt Excerpt(const std::function<config::Config()>& build) {
  TraceExcerpt e;
  sim::closed_loop::ClosedLoopResult result;
  try {
    config::Config config = build();
    config.simulation.trace_interval_s = kFigureRowInterval_s;
    sim::closed_loop::ClosedLoopOptions options;
    options.record_trace = true;
    result = sim::closed_loop::RunClosedLoop(config, options);
  } catch (const config::InputError&) {
    return e;
  }
  if (!result.trace) return e;
  for (const char* column : kFigureColumns) {
    e.columns.emplace_back(column);
    std::vector<double> values;
    for (std::size_t row = 0; row < result.trace->rows(); ++row) values.push_back(result.trace->Value(row, column));
    e.values.push_back(std::move(values));
  }
  return e;
}

// The tuned controller on a case `kLostCaseExtension_s` longer than the case's own.
LostCaseRerun RerunLonger(const TuningCase& c, const DesignVector& vector, const std::vector<double>& tuned_x) {
  LostCaseRerun rerun;
  rerun.name = c.name;
  const double own_end_s = c.config.scenario.duration_s;
  rerun.duration_s = own_end_s + kLostCaseExtension_s;
  try {
    config::Config config = WithTunedLeaves(vector, c.config, tuned_x);
    config.scenario.duration_s = rerun.duration_s;
    const auto result = sim::closed_loop::RunClosedLoop(config);
    rerun.all_engaged = result.status == sim::closed_loop::RunStatus::kOk && !result.engagements.empty();
    double last_s = 0.0;
    for (const auto& e : result.engagements) {
      rerun.all_engaged = rerun.all_engaged && e.engaged;
      if (e.engaged) last_s = std::max(last_s, e.engaged_at_s);
    }
    if (rerun.all_engaged) rerun.after_end_s = last_s - own_end_s;
  } catch (const config::InputError&) {
    // the configuration breaks a rule: not engaged (all_engaged stays false)
  }
  return rerun;
}

}  // namespace

bool LostEngagement(const CaseScore& baseline, const CaseScore& tuned) { return baseline.all_engaged && !tuned.all_engaged; }

namespace {

// Every case with the configuration `build` makes of it, on `threads` threads.
template <class Build>
std::vector<CaseOutcome> RunEach(const std::vector<TuningCase>& cases, Build build, const sim::TuneWeights& weights,
                                 int threads) {
  std::vector<CaseOutcome> out(cases.size());
  ParallelFor(
      cases.size(), [&](std::size_t i) { out[i] = Simulate(cases[i].name, [&] { return build(cases[i]); }, weights); },
      threads);
  return out;
}

}  // namespace

std::vector<CaseOutcome> RunBaseline(const std::vector<TuningCase>& cases, const sim::TuneWeights& weights, int threads) {
  return RunEach(cases, [](const TuningCase& c) { return c.config; }, weights, threads);
}

std::vector<CaseOutcome> RunTuned(const std::vector<TuningCase>& cases, const DesignVector& vector,
                                  const std::vector<double>& tuned_x, const sim::TuneWeights& weights, int threads) {
  return RunEach(cases, [&](const TuningCase& c) { return WithTunedLeaves(vector, c.config, tuned_x); }, weights,
                 threads);
}

double MeanObjective(const std::vector<CaseScore>& scores) {
  double sum = 0.0;
  for (const auto& s : scores) sum += s.objective;
  return scores.empty() ? 0.0 : sum / static_cast<double>(scores.size());
}

int EngagementGrade(const CaseScore& score) {
  if (!score.all_engaged) return 0;
  return score.all_engaged_cleanly ? 2 : 1;
}

config::Config WithTunedLeaves(const DesignVector& vector, const config::Config& case_config,
                               const std::vector<double>& x) {
  config::Config config = case_config;
  for (const auto& v : vector.variables())
    if (v.path.rfind("controller.transport.", 0) == 0) config.controller.transport.derive_from_model = false;
  return vector.ApplyTo(config, x);
}

ValidationResult RunValidation(const std::vector<TuningCase>& cases, const DesignVector& vector,
                               const std::vector<double>& tuned_x, const sim::TuneWeights& weights,
                               const std::vector<sim::StateLoopMargins>& margins_baseline,
                               const std::vector<sim::StateLoopMargins>& margins_tuned, int threads) {
  ValidationResult r;
  std::vector<CaseOutcome> baseline_runs = RunBaseline(cases, weights, threads);
  std::vector<CaseOutcome> tuned_runs = RunTuned(cases, vector, tuned_x, weights, threads);
  for (std::size_t i = 0; i < cases.size(); ++i)
    r.cases.push_back({cases[i].name, cases[i].monte_carlo, cases[i].draw, std::move(baseline_runs[i]),
                       std::move(tuned_runs[i])});
  std::vector<CaseScore> baseline, tuned;
  for (const auto& v : r.cases) {
    baseline.push_back(v.baseline.score);
    tuned.push_back(v.tuned.score);
    if (EngagementGrade(v.tuned.score) < EngagementGrade(v.baseline.score)) r.regressions.push_back(v.name);
  }
  std::vector<std::size_t> lost;
  for (std::size_t i = 0; i < r.cases.size(); ++i)
    if (LostEngagement(r.cases[i].baseline.score, r.cases[i].tuned.score)) lost.push_back(i);
  r.lost_reruns.resize(lost.size());
  ParallelFor(
      lost.size(), [&](std::size_t k) { r.lost_reruns[k] = RerunLonger(cases[lost[k]], vector, tuned_x); }, threads);
  r.baseline_aggregate = Aggregate(baseline, margins_baseline);
  r.tuned_aggregate = Aggregate(tuned, margins_tuned);
  r.baseline_mean_objective = MeanObjective(baseline);
  r.tuned_mean_objective = MeanObjective(tuned);

  // The figures: `normal` and the case the tuned controller does worst on (the first of equals).
  std::vector<std::pair<std::size_t, std::string>> shown;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].name == "normal") shown.emplace_back(i, "normal conditions (5.1)");
  std::size_t worst = cases.size();
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].name != "normal" && (worst == cases.size() || tuned[i].objective > tuned[worst].objective)) worst = i;
  if (worst < cases.size()) shown.emplace_back(worst, "the worst validation case (highest tuned objective)");
  r.figures.resize(shown.size());
  ParallelFor(
      2 * shown.size(),
      [&](std::size_t task) {
        const std::size_t index = shown[task / 2].first;  // not a structured binding: clang 14 cannot capture one
        ValidationFigure& f = r.figures[task / 2];
        if (task % 2 == 0) {
          f.case_name = cases[index].name;
          f.why = shown[task / 2].second;
          f.baseline = Excerpt([&] { return cases[index].config; });
        } else {
          f.tuned = Excerpt([&] { return WithTunedLeaves(vector, cases[index].config, tuned_x); });
        }
      },
      threads);
  return r;
}

std::vector<ValidationCriterion> ValidationCriteria(const ValidationResult& v, double min_gain_margin_dB,
                                                    double min_phase_margin_deg) {
  using config::FormatNumber;
  std::vector<ValidationCriterion> out;
  std::vector<std::string> lost, unclean_scenarios;
  int draws = 0, clean_draws = 0;
  for (const auto& c : v.cases) {
    if (LostEngagement(c.baseline.score, c.tuned.score)) lost.push_back(c.name);
    if (c.monte_carlo) {
      ++draws;
      clean_draws += c.tuned.score.all_engaged_cleanly ? 1 : 0;
    } else if (!c.tuned.score.all_engaged_cleanly) {
      unclean_scenarios.push_back(c.name + " (" + c.tuned.score.unclean_reason + ")");
    }
  }
  auto joined = [](const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? std::string("none") : s;
  };
  out.push_back({"engages_where_baseline_engages", lost.empty(), "lost: " + joined(lost)});
  out.push_back({"clean_in_every_builtin_scenario", unclean_scenarios.empty(), "unclean: " + joined(unclean_scenarios)});
  const double share = draws > 0 ? static_cast<double>(clean_draws) / draws : 1.0;
  out.push_back({"clean_in_95_pct_of_draws", share >= kMinCleanDrawShare,
                 std::to_string(clean_draws) + " of " + std::to_string(draws) + " draws clean"});
  const auto baseline = NoWorseMetrics(v.baseline_aggregate), tuned = NoWorseMetrics(v.tuned_aggregate);
  for (std::size_t k = 0; k < tuned.size(); ++k)
    out.push_back({std::string("no_worse.") + tuned[k].name, tuned[k].value <= baseline[k].value,
                   "baseline " + FormatNumber(baseline[k].value) + ", tuned " + FormatNumber(tuned[k].value)});
  const double improvement = 1.0 - v.tuned_mean_objective / v.baseline_mean_objective;
  out.push_back({"mean_objective_20_pct_better",
                 v.tuned_mean_objective <= (1.0 - kMinMeanImprovement) * v.baseline_mean_objective,
                 "baseline " + FormatNumber(v.baseline_mean_objective) + ", tuned " +
                     FormatNumber(v.tuned_mean_objective) + " (" + FormatNumber(100.0 * improvement) + " % better)"});
  const AggregateMetrics& t = v.tuned_aggregate;
  out.push_back({"margins", t.all_loops_stable && t.min_gain_margin_dB >= min_gain_margin_dB &&
                                t.min_phase_margin_deg >= min_phase_margin_deg,
                 "GM " + FormatNumber(t.min_gain_margin_dB) + " dB, PM " + FormatNumber(t.min_phase_margin_deg) + " deg"});
  return out;
}

}  // namespace dctsync::optimize
