#pragma once
// The tuning problem: a design vector, the tuning set, the objective over simulated cases and the
// constraints (transport-loop margins, reachable synchronization force, no worse than baseline).

#include <optional>
#include <string>
#include <vector>

#include "optimize/solver/problem.hpp"
#include "optimize/tuning/aggregate.hpp"
#include "optimize/tuning/design_vector.hpp"
#include "optimize/tuning/tuning_cases.hpp"

namespace dctsync::optimize {

/// One simulated case at one design point.
struct CaseOutcome {
  std::string name;
  sim::closed_loop::ClosedLoopResult result;  // status "not_run" with the message when the case could not be built
  CaseScore score;
};

/// Everything one evaluation of the tuning problem computed.
struct TuningEvaluation {
  bool valid = false;     // the design point gave a valid configuration (else `error` says why)
  std::string error;
  double objective = 0.0; // NaN when not valid
  std::vector<double> constraints;  // g(x) <= 0, in the order of ConstraintNames()
  std::vector<CaseOutcome> cases;
  std::vector<sim::StateLoopMargins> margins;
  AggregateMetrics aggregate;
};

/// The violation the tuner's solves accept as met (their Options::constraint_tolerance, scaled g).
inline constexpr double kTuneConstraintTolerance = 1.0e-6;

/// The terms the tuning objective is made of and the extra constraints it carries.
struct TuningGoal {
  sim::TuneWeights weights;
  sim::Aggregation aggregation = sim::Aggregation::kMean;
  double cvar_level = 0.8;
  double min_gain_margin_dB = 6.0;
  double min_phase_margin_deg = 45.0;
  // Every gear of every case engages, and the quality metrics stay within the tolerances of
  // simulation.clean_engagement — with no_worse_than set, within the larger of the tolerance and
  // the baseline's worst value: the thesis controller itself clashes on every tuning case
  // (throw-back 0.45 m/s, a second force peak 3.5× the sync force in `normal`), and with the
  // tolerances alone CRS2 found no feasible point (docs/studies/2026-12-16-robust-tuning-decisions.md).
  bool clean_engagement = true;
  // When set: the censored worst-case metrics may not exceed these (no worse than the baseline).
  std::optional<AggregateMetrics> no_worse_than;
  // When set: worst end-stop speed <= this (the ε of the ε-constraint Pareto front), m/s.
  std::optional<double> end_stop_speed_cap_m_per_s;
};

/// Returns the goal of the `tune` section (weights, aggregation, margins; no baseline, no cap).
TuningGoal GoalOf(const sim::TuneParams& tune);

/// The tuning problem over a fixed tuning set; Evaluate is thread-safe and deterministic.
class TuningProblem {
 public:
  /// Binds `variables` to `base` (throws config::InputError for a bad variable) and keeps the cases.
  TuningProblem(const config::Config& base, std::vector<TuningCase> cases, std::vector<DesignVariable> variables,
                TuningGoal goal, int threads);

  /// Simulates every case at `x` (on `threads` threads, results in case order) and computes the
  /// objective and constraints; never throws for a bad design point (valid = false instead).
  TuningEvaluation Evaluate(const std::vector<double>& x) const;
  /// Returns `e` (an evaluation at `x`, possibly of a problem with another goal) with its
  /// constraints recomputed for this problem's goal from what it simulated: no simulation.
  TuningEvaluation Reconstrained(TuningEvaluation e, const std::vector<double>& x) const;
  /// Returns the margin constraints alone (the first 8 of ConstraintNames()) at `x`, without
  /// simulating; NaN when `x` gives no valid configuration.
  std::vector<double> MarginConstraints(const std::vector<double>& x) const;
  /// Returns the names of the constraints, in order.
  std::vector<std::string> ConstraintNames() const;
  /// Returns the problem for the optimizer layer: bounds, start, scales, names, evaluate.
  Problem ToProblem() const;

  const DesignVector& vector() const { return vector_; }
  const std::vector<TuningCase>& cases() const { return cases_; }
  const TuningGoal& goal() const { return goal_; }
  /// Returns the base configuration with the variables set to `x` (throws config::InputError).
  config::Config ConfigAt(const std::vector<double>& x) const { return vector_.Apply(x); }

 private:
  std::vector<double> Constraints(const config::Config& config, const TuningEvaluation& e) const;
  std::vector<double> MarginConstraintsOf(const std::vector<sim::StateLoopMargins>& margins) const;

  config::Config base_;
  std::vector<TuningCase> cases_;
  DesignVector vector_;
  TuningGoal goal_;
  int threads_;
  // The tasks of an evaluation (case i < n, the loop margins n), longest simulated case first, so
  // that the last tasks the threads take are short ones.
  std::vector<std::size_t> task_order_;
};

}  // namespace dctsync::optimize
