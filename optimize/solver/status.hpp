#pragma once
// Why an optimization run stopped.

#include <string_view>

namespace dctsync::optimize {

/// Outcome of an optimization run (or of one start of a multi-start run).
enum class Status {
  not_run,              ///< Minimize has not run (the initial state of a Summary).
  converged,            ///< the solver reports success (Ipopt optimal/acceptable, NLopt success).
  converged_ftol,       ///< the change of the objective fell below ftol_rel / ftol_abs.
  converged_xtol,       ///< the change of the (scaled) variables fell below xtol_rel / xtol_abs.
  max_evaluations,      ///< the evaluation budget (or Ipopt's iteration limit) is spent.
  max_time,             ///< the wall-time budget is spent.
  stopped_by_callback,  ///< the progress callback returned false.
  roundoff_limited,     ///< the solver could not make progress because of rounding / noisy values.
  infeasible,           ///< the solver concluded that the constraints cannot be satisfied.
  solver_failure,       ///< the solver failed, or a user function threw (see the message).
};

/// Returns the snake_case name of a status, e.g. "converged_xtol" (stable, used in tune.json).
std::string_view ToString(Status status);

/// Returns true for the converged_* statuses and for stops on budget or time (a usable result).
bool IsUsable(Status status);

}  // namespace dctsync::optimize
