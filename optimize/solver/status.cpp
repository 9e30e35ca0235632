#include "optimize/solver/status.hpp"

namespace dctsync::optimize {

std::string_view ToString(Status status) {
  switch (status) {
    case Status::not_run: return "not_run";
    case Status::converged: return "converged";
    case Status::converged_ftol: return "converged_ftol";
    case Status::converged_xtol: return "converged_xtol";
    case Status::max_evaluations: return "max_evaluations";
    case Status::max_time: return "max_time";
    case Status::stopped_by_callback: return "stopped_by_callback";
    case Status::roundoff_limited: return "roundoff_limited";
    case Status::infeasible: return "infeasible";
    case Status::solver_failure: return "solver_failure";
  }
  return "unknown";
}

bool IsUsable(Status status) {
  switch (status) {
    case Status::converged:
    case Status::converged_ftol:
    case Status::converged_xtol:
    case Status::max_evaluations:
    case Status::max_time:
    case Status::roundoff_limited:
      return true;
    default:
      return false;
  }
}

}  // namespace dctsync::optimize
