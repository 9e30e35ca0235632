#pragma once
// Evaluating the user's functions safely, and recording evaluations of one start (budget, best, history).

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "optimize/solver/options.hpp"
#include "optimize/solver/problem.hpp"
#include "optimize/solver/status.hpp"
#include "optimize/solver/summary.hpp"

namespace dctsync::optimize {

/// The values of the user's functions at one point.
struct PointValue {
  std::vector<double> x;            ///< user units, inside the bounds.
  double objective = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> constraints;  ///< m values (NaN-filled if the evaluation threw).
  double max_violation = 0.0;       ///< max(0, max_i g_i); inf if some g_i is NaN/inf.
  bool failed = false;              ///< f or some g_i not finite, or a callback threw.
  std::string error;                ///< what() of the exception, empty if none was thrown.
};

/// Evaluates f and g at x; never throws (an exception becomes failed + error). Thread-safe if the
/// user's callbacks are.
PointValue EvaluatePoint(const Problem& problem, const std::vector<double>& x);

/// Returns true if a is a better point than b: feasible beats infeasible, then lower f; among
/// infeasible ones lower violation; failed points are worst. Ties keep b (the earlier point).
bool IsBetter(const PointValue& a, const PointValue& b, double constraint_tolerance);

/// State shared by all starts of one run: clock, global stop request, progress reporting.
class RunState {
 public:
  /// Starts the clock.
  explicit RunState(const Options& options);
  /// Returns seconds since construction.
  double ElapsedS() const;
  /// Returns seconds left of Options::max_time_s (may be inf, never < 0).
  double RemainingS() const;
  /// Returns true once the time budget is spent or the callback asked to stop.
  bool StopRequested() const { return stop_.load(); }
  /// Returns the reason of the global stop (max_time or stopped_by_callback).
  Status StopReason() const;
  /// Counts one evaluation, checks the clock and calls the progress callback (serialized).
  void OnEvaluation(const PointValue& value, bool feasible);

 private:
  void RequestStop(Status reason);

  const Options& options_;
  std::chrono::steady_clock::time_point t0_;
  std::atomic<bool> stop_{false};
  Status stop_reason_ = Status::not_run;
  mutable std::mutex mutex_;  // guards stop_reason_, evaluations_, best_, the callback
  int evaluations_ = 0;
  double best_ = std::numeric_limits<double>::infinity();
};

/// Records the evaluations of one start: counts them against its budget, keeps the best point
/// and the history. Not thread-safe: record in a fixed order (e.g. index order after a ParallelMap).
class StartRecorder {
 public:
  /// Creates a recorder for start `start` allowed `budget` evaluations.
  StartRecorder(int start, int budget, const Options& options, RunState& run);

  /// Returns true if n more evaluations fit the budget and no stop is pending.
  bool CanEvaluate(int n = 1) const;
  /// Records one evaluation (history, best, progress); a thrown error stops this start.
  void Record(const PointValue& value);
  /// Marks the budget as spent (a solver wanted more evaluations than were left).
  void MarkBudgetSpent() { budget_spent_ = true; }
  /// Returns true if the start must stop: budget spent, an evaluation threw, time or callback.
  bool MustStop() const;
  /// Returns the status implied by a forced stop, or not_run if none applies.
  Status ForcedStatus() const;
  /// Returns the message of the forced stop ("" if none).
  std::string ForcedMessage() const;

  /// Returns the best point so far (objective NaN and failed if none was recorded).
  const PointValue& Best() const { return best_; }
  /// Returns the number of recorded evaluations.
  int Evaluations() const { return evaluations_; }
  /// Returns the number of failed evaluations.
  int FailedEvaluations() const { return failed_; }
  /// Returns the budget.
  int Budget() const { return budget_; }
  /// Returns the history (evaluation indices local to this start).
  const std::vector<HistoryEntry>& History() const { return history_; }
  /// Returns the start index.
  int Start() const { return start_; }
  /// Returns seconds left of the run's time budget (inf if none).
  double RemainingS() const { return run_.RemainingS(); }

 private:
  int start_;
  int budget_;
  const Options& options_;
  RunState& run_;
  int evaluations_ = 0;
  int failed_ = 0;
  bool budget_spent_ = false;
  std::string error_;  // first exception message; non-empty = stop with solver_failure
  bool have_best_ = false;
  PointValue best_;
  double best_feasible_f_ = std::numeric_limits<double>::infinity();
  std::vector<HistoryEntry> history_;
};

}  // namespace dctsync::optimize
