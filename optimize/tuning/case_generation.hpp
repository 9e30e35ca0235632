#pragma once
// Case generation for the robust tune. A tuning set of a few draws does not hold the corners of
// the uncertainty set where a candidate fails: tuned on 3 scenarios and 4 draws, the controller
// lost 44 of 211 held-out cases that the thesis controller engages
// (docs/studies/2026-12-16-robust-tuning-decisions.md). So after each solve the tuned point is
// screened on a pool of further draws of the tuning stream — never the validation stream, which
// stays held out — and the pool cases where it does worse than the baseline join the tuning set
// before the solve resumes from the tuned point.

#include <cstddef>
#include <string>
#include <vector>

#include "optimize/tuning/tuning_problem.hpp"

namespace dctsync::optimize {

/// One solve of the generation and the screening after it.
struct GenerationRound {
  int tuning_cases = 0;               // size of the tuning set during this round's solve
  int evaluations = 0;                // of this round's solve
  std::string status;                 // the solver's stop
  double objective = 0.0;             // the round's best, over its own tuning set
  bool accepted = false;              // its point carried on (a later solve's only when feasible)
  int screened = 0;                   // pool cases simulated after the solve (0: none left, or the last round)
  std::vector<std::string> regressions;  // pool cases where the tuned point does worse than the baseline, worst first
  std::vector<std::string> added;     // the first of those, which joined the tuning set
  std::string algorithm;              // the solver that ran (as MakeOptimizer names it)
};

/// Returns the indices of the cases where `tuned` does worse than `baseline` (the same cases, in
/// order), worst first: first by EngagementGrade lost (a gear no longer engaged, an engagement no
/// longer clean), then by how much the case objective rose. Cases `skip[i]` are left out.
std::vector<std::size_t> RankRegressions(const TuningEvaluation& baseline, const TuningEvaluation& tuned,
                                         const std::vector<bool>& skip);

/// The screening pool: cases the tuning set may grow by, with the baseline's outcome on them.
class ScreeningPool {
 public:
  /// Keeps `pool` (tuning-stream draws, tuned gains frozen) for the design vector `variables` on `base`.
  ScreeningPool(const config::Config& base, std::vector<TuningCase> pool, std::vector<DesignVariable> variables,
                int threads);
  /// Simulates the baseline `baseline_x` (once) and `x` on the cases not yet taken, records in `round`
  /// those where `x` does worse (worst first), and appends the first `max_added` of them to `cases`.
  /// Returns the number of evaluations of the pool it ran (1 or 2).
  int Grow(const std::vector<double>& baseline_x, const std::vector<double>& x, int max_added,
           std::vector<TuningCase>& cases, GenerationRound& round);
  bool empty() const { return problem_.cases().empty(); }

 private:
  TuningProblem problem_;
  TuningEvaluation baseline_;
  std::vector<bool> taken_;
};

/// Returns the share of the remaining budget that solve `round` of `rounds` + 1 may spend: the
/// first solve weighs twice a later one (it starts from the baseline, the later ones from its result).
double RoundBudgetShare(int round, int rounds);

}  // namespace dctsync::optimize
