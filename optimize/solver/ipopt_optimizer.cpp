#include "optimize/solver/ipopt_optimizer.hpp"

#include <IpIpoptApplication.hpp>

#include <algorithm>
#include <cmath>

#include "optimize/solver/ipopt_tnlp.hpp"
#include "optimize/solver/multi_start.hpp"
#include "optimize/solver/start_points.hpp"

namespace dctsync::optimize {

namespace {

StartOutcome MapStatus(Ipopt::ApplicationReturnStatus s, const FiniteDifferenceTnlp& nlp,
                       const StartRecorder& recorder) {
  using namespace Ipopt;
  // Stops we forced (budget, time, callback, throwing callback) first: Ipopt then reports
  // User_Requested_Stop or a failure caused by the refused evaluations.
  if (recorder.ForcedStatus() != Status::not_run && s != Solve_Succeeded &&
      s != Solved_To_Acceptable_Level)
    return {recorder.ForcedStatus(), recorder.ForcedMessage()};
  const std::string internal =
      nlp.InternalError().empty() ? "" : " (internal error: " + nlp.InternalError() + ")";
  switch (s) {
    case Solve_Succeeded: return {Status::converged, "Ipopt: optimal solution found"};
    case Solved_To_Acceptable_Level:
      return {Status::converged, "Ipopt: solved to acceptable level"};
    case Feasible_Point_Found: return {Status::converged, "Ipopt: feasible point found"};
    case Infeasible_Problem_Detected:
      return {Status::infeasible, "Ipopt: converged to a point of local infeasibility"};
    case Search_Direction_Becomes_Too_Small:
      return {Status::roundoff_limited, "Ipopt: search direction becomes too small"};
    case Maximum_Iterations_Exceeded:
      return {Status::max_evaluations, "Ipopt: max_iter (= the evaluation budget) exceeded"};
    case Maximum_CpuTime_Exceeded: return {Status::max_time, "Ipopt: max_cpu_time exceeded"};
    case User_Requested_Stop: return {Status::stopped_by_callback, "Ipopt: user requested stop"};
    case Diverging_Iterates: return {Status::solver_failure, "Ipopt: diverging iterates"};
    case Restoration_Failed: return {Status::solver_failure, "Ipopt: restoration failed" + internal};
    case Error_In_Step_Computation:
      return {Status::solver_failure, "Ipopt: error in step computation" + internal};
    case Invalid_Number_Detected:
      return {Status::solver_failure,
              "Ipopt: invalid number detected (failed evaluation at an iterate)" + internal};
    case Not_Enough_Degrees_Of_Freedom:
      return {Status::solver_failure, "Ipopt: not enough degrees of freedom"};
    case Invalid_Problem_Definition: return {Status::solver_failure, "Ipopt: invalid problem definition"};
    case Invalid_Option: return {Status::solver_failure, "Ipopt: invalid option"};
    case Insufficient_Memory: return {Status::solver_failure, "Ipopt: insufficient memory"};
    default:
      return {Status::solver_failure,
              "Ipopt failed (ApplicationReturnStatus " + std::to_string(static_cast<int>(s)) + ")" +
                  internal};
  }
}

StartOutcome RunIpoptStart(const Problem& problem, const Options& options,
                           const VariableScaling& scaling, const std::vector<double>& x0,
                           StartRecorder& recorder) {
  using namespace Ipopt;
  // No console journal: Ipopt prints nothing to stdout (the CLI owns stdout).
  SmartPtr<IpoptApplication> app = new IpoptApplication(/*create_console_out=*/false);
  SmartPtr<OptionsList> o = app->Options();
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");
  o->SetStringValue("hessian_approximation", "limited-memory");
  o->SetIntegerValue("max_iter", recorder.Budget());  // >= 1 evaluation per iteration
  if (std::isfinite(options.max_time_s))
    o->SetNumericValue("max_cpu_time", std::max(recorder.RemainingS(), 1e-3));
  o->SetNumericValue("tol", options.kkt_tolerance);
  o->SetNumericValue("constr_viol_tol", std::max(options.constraint_tolerance, 1e-14));
  o->SetStringValue("honor_original_bounds", "yes");
  if (app->Initialize("") != Solve_Succeeded)  // "" = read no ipopt.opt file
    return {Status::solver_failure, "Ipopt: initialization failed"};
  SmartPtr<FiniteDifferenceTnlp> nlp = new FiniteDifferenceTnlp(problem, options, scaling, x0, recorder);
  ApplicationReturnStatus status;
  try {
    status = app->OptimizeTNLP(GetRawPtr(nlp));
  } catch (...) {
    return {Status::solver_failure, "Ipopt threw an exception"};
  }
  return MapStatus(status, *nlp, recorder);
}

class IpoptOptimizer final : public Optimizer {
 public:
  std::string Name() const override { return "ipopt"; }

  Summary Minimize(const Problem& problem, const Options& options) const override {
    ValidateProblem(problem);
    ValidateOptions(options);
    const auto starts = MakeStartPoints(problem, options);
    const VariableScaling scaling(problem);
    auto runner = [&](int, const std::vector<double>& x0, StartRecorder& recorder) {
      return RunIpoptStart(problem, options, scaling, x0, recorder);
    };
    // Starts run in order: Ipopt's MUMPS linear solver is not thread-safe. The finite
    // differences inside each start run in parallel instead.
    return RunStarts(Name(), problem, options, starts, /*parallel_starts=*/false, runner);
  }
};

}  // namespace

std::unique_ptr<Optimizer> MakeIpoptOptimizer() { return std::make_unique<IpoptOptimizer>(); }

}  // namespace dctsync::optimize
