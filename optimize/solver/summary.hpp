#pragma once
// Summary: what a run found and why it stopped (starts as "not run").

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "optimize/solver/status.hpp"

namespace dctsync::optimize {

/// One evaluation of the user's functions, in run order (start-major for multi-start runs).
struct HistoryEntry {
  int evaluation = 0;  ///< 0-based index over the whole run.
  int start = 0;       ///< which start produced it.
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< f as returned (NaN/inf if failed).
  double max_violation = 0.0;  ///< max(0, max_i g_i); inf if a constraint failed.
  double best_objective = std::numeric_limits<double>::infinity();  ///< best feasible f so far.
  bool failed = false;  ///< f or some g_i was NaN/inf, or a callback threw.
};

/// Result of one start of a multi-start run.
struct StartResult {
  int start = 0;                    ///< index (0 = Problem::start).
  std::vector<double> start_point;  ///< where it began (user units).
  Status status = Status::not_run;  ///< why it stopped.
  std::string message = "not run";  ///< human-readable reason.
  std::vector<double> x;            ///< best point of this start (user units).
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< f(x).
  double max_violation = std::numeric_limits<double>::quiet_NaN();  ///< at x.
  bool feasible = false;            ///< max_violation <= constraint_tolerance and not failed.
  int evaluations = 0;              ///< evaluations spent by this start.
  int budget = 0;                   ///< evaluations this start was allowed.
};

/// Result of Optimizer::Minimize.
struct Summary {
  std::string algorithm;             ///< e.g. "nlopt:LN_BOBYQA".
  Status status = Status::not_run;   ///< why the run stopped (that of the best start, or solver_failure).
  std::string message = "not run";  ///< human-readable reason.
  std::vector<double> x;             ///< best point found (user units); feasible ones win.
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< f(x).
  std::vector<double> constraints;   ///< g(x).
  double max_violation = std::numeric_limits<double>::quiet_NaN();  ///< max(0, max_i g_i(x)).
  bool feasible = false;             ///< max_violation <= constraint_tolerance at x.
  int evaluations = 0;               ///< all evaluations, finite differences included.
  int failed_evaluations = 0;        ///< evaluations whose f or g was NaN/inf or threw.
  double wall_s = 0.0;               ///< wall time of the run.
  std::uint64_t seed = 0;            ///< Options::seed used.
  int best_start = -1;               ///< index into starts of the start that found x.
  std::vector<HistoryEntry> history; ///< one entry per evaluation (if Options::record_history).
  std::vector<StartResult> starts;   ///< one per start.

  /// Returns a one-line report: status, f, feasibility, evaluations, time.
  std::string BriefReport() const;
};

}  // namespace dctsync::optimize
