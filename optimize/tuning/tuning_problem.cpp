#include "optimize/tuning/tuning_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "optimize/parallel/parallel_map.hpp"
#include "optimize/tuning/default_design_vector.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::optimize {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Scales that make the constraints O(1) per unit of violation.
constexpr double kGainMarginScale_dB = 6.0;
constexpr double kPhaseMarginScale_deg = 45.0;
const char* const kStateNames[] = {"before_sync", "after_sync", "engaging", "disengaging"};

// g <= kTuneConstraintTolerance when |`margin`| >= `minimum`, so a point the solves accept meets the
// minimum exactly (the validation checks it on the same loops: 44.99999996° failed 45° without);
// a missing margin (no crossover) is infinitely large; an unstable loop violates by 1. The
// magnitude: of a stable loop, a negative margin is the gain decrease or phase lead that makes it
// critical (design/margins.hpp), as a predictor loop has.
double MarginConstraint(bool stable, const std::optional<double>& margin, double minimum, double scale) {
  if (!stable) return 1.0;
  if (!margin) return -1.0;
  return (minimum - std::abs(*margin)) / scale + kTuneConstraintTolerance;
}

}  // namespace

TuningGoal GoalOf(const sim::TuneParams& tune) {
  TuningGoal g;
  g.weights = tune.weights;
  g.aggregation = tune.aggregation;
  g.cvar_level = tune.cvar_level;
  g.min_gain_margin_dB = tune.min_gain_margin_dB;
  g.min_phase_margin_deg = tune.min_phase_margin_deg;
  g.clean_engagement = tune.clean_engagement;
  return g;
}

TuningProblem::TuningProblem(const config::Config& base, std::vector<TuningCase> cases,
                             std::vector<DesignVariable> variables, TuningGoal goal, int threads)
    : base_(base),
      cases_(std::move(cases)),
      vector_(std::move(variables), base, "tune.variables"),
      goal_(std::move(goal)),
      threads_(threads),
      task_order_(cases_.size() + 1) {
  std::iota(task_order_.begin(), task_order_.end(), std::size_t{0});
  std::stable_sort(task_order_.begin(), task_order_.end() - 1, [this](std::size_t a, std::size_t b) {
    return cases_[a].config.scenario.duration_s > cases_[b].config.scenario.duration_s;
  });
}

std::vector<std::string> TuningProblem::ConstraintNames() const {
  std::vector<std::string> names;
  for (const char* state : kStateNames) {
    names.push_back(std::string(state) + ".gain_margin");
    names.push_back(std::string(state) + ".phase_margin");
  }
  names.push_back("sync_force_reachable");
  if (goal_.clean_engagement)
    for (const char* m : {"all_engaged", "slip_at_lock", "tooth_faults", "second_force_peak"})
      names.push_back(std::string("clean_engagement.") + m);
  if (goal_.no_worse_than)
    for (const char* m : {"worst_sync_time", "worst_engagement_time", "worst_sleeve_speed_at_sync",
                          "worst_sleeve_speed_at_end_stop"})
      names.push_back(std::string("no_worse_than_baseline.") + m);
  if (goal_.end_stop_speed_cap_m_per_s) names.push_back("end_stop_speed_cap");
  return names;
}

std::vector<double> TuningProblem::MarginConstraintsOf(const std::vector<sim::StateLoopMargins>& margins) const {
  std::vector<double> g;
  for (const auto& m : margins) {
    g.push_back(MarginConstraint(m.stable, m.gain_margin_dB, goal_.min_gain_margin_dB, kGainMarginScale_dB));
    g.push_back(MarginConstraint(m.stable, m.phase_margin_deg, goal_.min_phase_margin_deg, kPhaseMarginScale_deg));
  }
  return g;
}

std::vector<double> TuningProblem::MarginConstraints(const std::vector<double>& x) const {
  try {
    const config::Config at = vector_.Apply(x);
    return MarginConstraintsOf(sim::TransportLoopMargins(at.plant, at.controller));
  } catch (const config::InputError&) {
    return std::vector<double>(2 * std::size(kStateNames), kNaN);
  }
}

std::vector<double> TuningProblem::Constraints(const config::Config& config, const TuningEvaluation& e) const {
  using R = ScoreReferences;
  std::vector<double> g = MarginConstraintsOf(e.margins);
  g.push_back(config.controller.sync.f_max_N / ReachableSyncForceLimit_N(config) - 1.0);
  if (goal_.clean_engagement) {
    // Worst case over every engagement of every case: the work a gear had left when its interval
    // ended (0 once engaged; a failed run counts 1), then each quality metric beyond its cap.
    double left = 0.0, slip = -1.0, faults = -1.0, peak = -1.0;
    for (std::size_t i = 0; i < e.cases.size(); ++i) {
      auto tolerance = cases_[i].config.simulation.clean_engagement;
      double fault_tolerance = 0.0;  // clean: no tooth ratcheted, no bounce
      if (goal_.no_worse_than) {
        const AggregateMetrics& b = *goal_.no_worse_than;
        tolerance.max_slip_at_lock_rad_per_s = std::max(tolerance.max_slip_at_lock_rad_per_s, b.worst_slip_at_lock_rad_per_s);
        fault_tolerance = b.worst_tooth_faults;
        tolerance.max_second_force_peak_ratio =
            std::max(tolerance.max_second_force_peak_ratio, b.worst_second_force_peak_ratio);
      }
      if (!e.cases[i].score.run_ok) left = std::max(left, 1.0);
      for (const auto& m : e.cases[i].score.engagements) {
        left = std::max(left, m.work_left);
        if (!m.engaged) continue;
        slip = std::max(slip, (m.slip_at_lock_rad_per_s - tolerance.max_slip_at_lock_rad_per_s) / R::kSlipAtLock_rad_per_s);
        faults = std::max(faults, (m.tooth_faults - fault_tolerance) / R::kToothFaults);
        peak = std::max(peak, (m.second_force_peak_ratio - tolerance.max_second_force_peak_ratio) / R::kForcePeakRatio);
      }
    }
    g.insert(g.end(), {left, slip, faults, peak});
  }
  if (const auto& b = goal_.no_worse_than) {
    const auto tuned = NoWorseMetrics(e.aggregate), bound = NoWorseMetrics(*b);
    for (std::size_t k = 0; k < tuned.size(); ++k) g.push_back((tuned[k].value - bound[k].value) / tuned[k].scale);
  }
  if (const auto& cap = goal_.end_stop_speed_cap_m_per_s)
    g.push_back((e.aggregate.worst_sleeve_speed_at_end_stop_m_per_s - *cap) / R::kEndStopSpeed_m_per_s);
  return g;
}

TuningEvaluation TuningProblem::Evaluate(const std::vector<double>& x) const {
  TuningEvaluation e;
  e.objective = kNaN;
  e.constraints.assign(ConstraintNames().size(), kNaN);
  config::Config at;
  try {
    at = vector_.Apply(x);
  } catch (const config::InputError& error) {
    e.error = error.what();
    return e;
  }
  // Task i < n simulates case i; task n computes the loop margins (a quarter of the work). Each
  // writes its own slot, so the order the threads take them in changes nothing in the result.
  e.cases.resize(cases_.size());
  ParallelFor(
      task_order_.size(),
      [&](std::size_t k) {
        const std::size_t i = task_order_[k];
        if (i == cases_.size()) {
          e.margins = sim::TransportLoopMargins(at.plant, at.controller);
          return;
        }
        CaseOutcome& o = e.cases[i];
        o.name = cases_[i].name;
        try {
          o.result = sim::closed_loop::RunClosedLoop(vector_.ApplyTo(cases_[i].config, x));
        } catch (const config::InputError& error) {
          o.result.message = error.what();
        }
        o.score = ScoreCase(o.result, cases_[i].config, goal_.weights);
      },
      threads_);
  std::vector<CaseScore> scores;
  std::vector<double> objectives;
  for (const auto& c : e.cases) {
    scores.push_back(c.score);
    objectives.push_back(c.score.objective);
  }
  e.aggregate = Aggregate(scores, e.margins);
  e.objective = AggregateValues(objectives, goal_.aggregation, goal_.cvar_level);
  e.constraints = Constraints(at, e);
  e.valid = true;
  return e;
}

TuningEvaluation TuningProblem::Reconstrained(TuningEvaluation e, const std::vector<double>& x) const {
  if (e.valid) e.constraints = Constraints(vector_.Apply(x), e);
  else e.constraints.assign(ConstraintNames().size(), kNaN);
  return e;
}

Problem TuningProblem::ToProblem() const {
  Problem p;
  for (const auto& v : vector_.variables()) {
    p.lower.push_back(v.lower);
    p.upper.push_back(v.upper);
    p.scale.push_back(v.scale > 0.0 ? v.scale : 1.0);
    p.variable_names.push_back(v.path);
  }
  p.start = vector_.start();
  p.constraint_names = ConstraintNames();
  p.num_constraints = static_cast<int>(p.constraint_names.size());
  p.evaluate = [this](const std::vector<double>& x) {
    const TuningEvaluation e = Evaluate(x);
    return Evaluation{e.objective, e.constraints};
  };
  return p;
}

}  // namespace dctsync::optimize
