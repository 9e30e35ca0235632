#include "optimize/solver/nlopt_optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>
#include <cstring>
#include <stdexcept>

#include "sim/config/format.hpp"
#include "optimize/solver/multi_start.hpp"
#include "optimize/solver/random.hpp"
#include "optimize/solver/scaling.hpp"
#include "optimize/solver/start_points.hpp"

// How constraints g(x) <= 0 reach NLopt:
//  - LN_COBYLA and GN_ISRES take inequality constraints natively (tolerance
//    Options::constraint_tolerance per constraint).
//  - The local methods without constraint support (LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD) run as the
//    subsidiary optimizer of NLopt's AUGLAG (augmented Lagrangian): each subproblem is smooth and
//    bound-constrained, which suits them, and the multiplier updates make the limit exactly
//    feasible without a user-chosen weight.
//  - The global methods (GN_CRS2_LM, GN_DIRECT_L, GN_ESCH, G_MLSL_LDS) get an exact (l1) penalty,
//    f + penalty_weight * sum_i max(0, g_i). AUGLAG is a poor fit for them: AUGLAG gives its first
//    subproblem the whole remaining budget, and a global method never converges on its own, so the
//    outer multiplier loop would never run and the result would be the infeasible minimizer of the
//    first penalty. The l1 penalty is exact once penalty_weight exceeds the Lagrange multipliers,
//    and its kinks do not hurt these derivative-free global methods.
//  Whatever the route, the reported best point is chosen by our own bookkeeping (feasible first,
//  then lowest f; see IsBetter), not from NLopt's return value.
// Failed evaluations (NaN/inf) are shown to NLopt as a value worse than any seen so far (see
// Options::failure_penalty), so the search moves away and keeps going; a thrown callback stops it.

namespace dctsync::optimize {

using config::FormatNumber;

namespace {

enum class ConstraintRoute { none, native, auglag, penalty };

struct NloptSpec {
  std::string name;            // canonical, e.g. "nlopt:G_MLSL_LDS+LN_BOBYQA"
  nlopt_algorithm main;        // the algorithm named first
  bool has_local = false;      // MLSL's local method
  nlopt_algorithm local = NLOPT_LN_BOBYQA;
  bool global = false;         // needs finite bounds
  bool native_constraints = false;
};

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

// Everything the C callbacks need; they catch every exception (none may cross into NLopt).
struct CallbackContext {
  const Problem* problem = nullptr;
  const Options* options = nullptr;
  const VariableScaling* scaling = nullptr;
  StartRecorder* recorder = nullptr;
  ConstraintRoute route = ConstraintRoute::none;
  nlopt_opt opt = nullptr;  // the top-level opt, force-stopped on failure
  bool have_cache = false;
  std::vector<double> cache_u;
  PointValue cache;
  double worst_objective = -INFINITY;  // largest finite value returned to NLopt so far
  double largest_constraint = 0.0;     // largest finite |g_i| so far

  // Returns the objective NLopt sees at a failed point (see Options::failure_penalty).
  double FailedObjective() const {
    if (options->failure_penalty > 0) return options->failure_penalty;
    if (!std::isfinite(worst_objective)) return 1.0;
    return worst_objective + 0.1 * std::fabs(worst_objective) + 1.0;
  }
  // Returns the value NLopt sees for a failed constraint.
  double FailedConstraint() const {
    if (options->failure_penalty > 0) return options->failure_penalty;
    return std::fmax(1.0, 2.0 * largest_constraint);
  }

  // Returns the values at u, evaluating once per distinct point (NLopt asks for f and then g at
  // the same point); nullptr if the run must stop.
  const PointValue* At(unsigned n, const double* u) {
    if (have_cache && std::memcmp(cache_u.data(), u, n * sizeof(double)) == 0) return &cache;
    if (!recorder->CanEvaluate()) {
      if (!recorder->MustStop()) recorder->MarkBudgetSpent();
      nlopt_force_stop(opt);
      return nullptr;
    }
    cache = EvaluatePoint(*problem, scaling->ToUser(u));
    cache_u.assign(u, u + n);
    have_cache = true;
    recorder->Record(cache);
    if (recorder->MustStop()) nlopt_force_stop(opt);
    return &cache;
  }
};

double ObjectiveThunk(unsigned n, const double* u, double* /*grad: derivative-free*/, void* data) {
  auto* ctx = static_cast<CallbackContext*>(data);
  try {
    const PointValue* v = ctx->At(n, u);
    if (v == nullptr || v->failed) return ctx->FailedObjective();
    double f = v->objective;
    if (ctx->route == ConstraintRoute::penalty) {
      double violation = 0.0;
      for (double g : v->constraints) violation += g > 0 ? g : 0.0;
      f += ctx->options->penalty_weight * violation;
    }
    ctx->worst_objective = std::fmax(ctx->worst_objective, f);
    return f;
  } catch (...) {
    nlopt_force_stop(ctx->opt);
    return 0.0;  // ignored: the run is stopping
  }
}

void ConstraintThunk(unsigned m, double* result, unsigned n, const double* u, double* /*grad*/,
                     void* data) {
  auto* ctx = static_cast<CallbackContext*>(data);
  try {
    const PointValue* v = ctx->At(n, u);
    for (unsigned i = 0; i < m; ++i) {
      const double g = v != nullptr ? v->constraints[i] : NAN;
      if (std::isfinite(g)) ctx->largest_constraint = std::fmax(ctx->largest_constraint, std::fabs(g));
    }
    for (unsigned i = 0; i < m; ++i) {
      const double g = v != nullptr ? v->constraints[i] : NAN;
      result[i] = std::isfinite(g) ? g : ctx->FailedConstraint();
    }
  } catch (...) {
    for (unsigned i = 0; i < m; ++i) result[i] = 0.0;  // ignored: the run is stopping
    nlopt_force_stop(ctx->opt);
  }
}

void SetTolerances(nlopt_opt o, const Options& options) {
  nlopt_set_xtol_rel(o, options.xtol_rel);
  nlopt_set_xtol_abs1(o, options.xtol_abs);
  nlopt_set_ftol_rel(o, options.ftol_rel);
  nlopt_set_ftol_abs(o, options.ftol_abs);
}

StartOutcome MapResult(nlopt_result r, nlopt_opt o, const StartRecorder& recorder) {
  switch (r) {
    case NLOPT_SUCCESS: return {Status::converged, "NLopt: success"};
    case NLOPT_STOPVAL_REACHED: return {Status::converged, "NLopt: stopval reached"};
    case NLOPT_FTOL_REACHED: return {Status::converged_ftol, "NLopt: ftol_rel/ftol_abs reached"};
    case NLOPT_XTOL_REACHED: return {Status::converged_xtol, "NLopt: xtol_rel/xtol_abs reached"};
    case NLOPT_MAXEVAL_REACHED:
      return {Status::max_evaluations, "evaluation budget spent (" +
                                           std::to_string(recorder.Evaluations()) + " of " +
                                           std::to_string(recorder.Budget()) + ")"};
    case NLOPT_MAXTIME_REACHED: return {Status::max_time, "wall-time budget options.max_time_s spent"};
    case NLOPT_FORCED_STOP:
      if (recorder.ForcedStatus() != Status::not_run)
        return {recorder.ForcedStatus(), recorder.ForcedMessage()};
      return {Status::solver_failure, "NLopt: forced stop"};
    case NLOPT_ROUNDOFF_LIMITED: return {Status::roundoff_limited, "NLopt: roundoff limited"};
    default: {
      const char* msg = nlopt_get_errmsg(o);
      return {Status::solver_failure, std::string("NLopt failed (code ") + std::to_string(r) + ")" +
                                          (msg ? std::string(": ") + msg : std::string())};
    }
  }
}

class NloptOptimizer final : public Optimizer {
 public:
  explicit NloptOptimizer(NloptSpec spec) : spec_(std::move(spec)) {}
  std::string Name() const override { return spec_.name; }

  Summary Minimize(const Problem& problem, const Options& options) const override {
    ValidateProblem(problem);
    ValidateOptions(options);
    if (spec_.global) {
      for (int i = 0; i < problem.Dimension(); ++i) {
        const double lo = problem.lower[static_cast<std::size_t>(i)];
        const double hi = problem.upper[static_cast<std::size_t>(i)];
        if (!std::isfinite(lo) || !std::isfinite(hi))
          throw std::invalid_argument(VariableField(problem, "problem.lower/upper", i) + " = [" +
                                      FormatNumber(lo) + ", " + FormatNumber(hi) + "]; " +
                                      spec_.name + " is a global algorithm and needs finite bounds");
      }
    }
    const auto starts = MakeStartPoints(problem, options);
    const VariableScaling scaling(problem);
    const ConstraintRoute route = problem.num_constraints == 0 ? ConstraintRoute::none
                                  : spec_.native_constraints   ? ConstraintRoute::native
                                  : spec_.global               ? ConstraintRoute::penalty
                                                               : ConstraintRoute::auglag;
    auto runner = [&](int start, const std::vector<double>& x0, StartRecorder& recorder) {
      return RunStart(problem, options, scaling, route, start, x0, recorder);
    };
    return RunStarts(spec_.name, problem, options, starts, /*parallel_starts=*/true, runner);
  }

 private:
  StartOutcome RunStart(const Problem& problem, const Options& options,
                        const VariableScaling& scaling, ConstraintRoute route, int start,
                        const std::vector<double>& x0, StartRecorder& recorder) const {
    const unsigned n = static_cast<unsigned>(problem.Dimension());
    const unsigned m = static_cast<unsigned>(problem.num_constraints);
    OptPtr opt;
    if (route == ConstraintRoute::auglag) {
      opt.reset(nlopt_create(NLOPT_AUGLAG, n));
      OptPtr sub(nlopt_create(spec_.main, n));
      SetTolerances(sub.get(), options);
      nlopt_set_local_optimizer(opt.get(), sub.get());  // copies sub
    } else {
      opt.reset(nlopt_create(spec_.main, n));
    }
    if (!opt) return {Status::solver_failure, "NLopt could not create " + spec_.name};
    if (spec_.has_local) {
      OptPtr local(nlopt_create(spec_.local, n));
      SetTolerances(local.get(), options);
      nlopt_set_local_optimizer(opt.get(), local.get());
    }
    CallbackContext ctx;
    ctx.problem = &problem;
    ctx.options = &options;
    ctx.scaling = &scaling;
    ctx.recorder = &recorder;
    ctx.route = route;
    ctx.opt = opt.get();
    nlopt_set_min_objective(opt.get(), ObjectiveThunk, &ctx);
    if (route == ConstraintRoute::native || route == ConstraintRoute::auglag) {
      const std::vector<double> tol(m, options.constraint_tolerance);
      if (nlopt_add_inequality_mconstraint(opt.get(), m, ConstraintThunk, &ctx, tol.data()) < 0)
        return {Status::solver_failure, spec_.name + ": NLopt refused the constraints"};
    }
    nlopt_set_lower_bounds(opt.get(), scaling.ScaledLower().data());
    nlopt_set_upper_bounds(opt.get(), scaling.ScaledUpper().data());
    SetTolerances(opt.get(), options);
    if (spec_.main == NLOPT_GN_DIRECT_L) {
      // DIRECT often completes an iteration without improving the best value; NLopt would call
      // that ftol convergence, so DIRECT runs on budget (and xtol) only.
      nlopt_set_ftol_rel(opt.get(), 0.0);
      nlopt_set_ftol_abs(opt.get(), 0.0);
    }
    // No nlopt maxeval: NLopt counts repeated points (e.g. ESCH clipping to a bound) that our
    // cache answers without calling the user, so the budget is enforced by the recorder
    // (force stop once it is spent), counting only real evaluations.
    if (std::isfinite(options.max_time_s)) nlopt_set_maxtime(opt.get(), recorder.RemainingS());
    // NLopt's generator is thread-local, so seeding here (on the thread that optimizes) makes the
    // stochastic algorithms (CRS2, ISRES, ESCH, MLSL) reproducible per start.
    nlopt_srand(static_cast<unsigned long>(DeriveSeed(options.seed, 1 + static_cast<unsigned>(start))));
    std::vector<double> u = scaling.ToScaled(x0);
    double minf = 0.0;
    const nlopt_result r = nlopt_optimize(opt.get(), u.data(), &minf);
    return MapResult(r, opt.get(), recorder);
  }

  NloptSpec spec_;
};

bool ParseAlgorithm(const std::string& token, nlopt_algorithm* out) {
  const int a = nlopt_algorithm_from_string(token.c_str());
  if (a < 0) return false;
  *out = static_cast<nlopt_algorithm>(a);
  return true;
}

}  // namespace

std::unique_ptr<Optimizer> MakeNloptOptimizer(const std::string& algorithm) {
  static const std::vector<std::string> kMain = {"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX",
                                                 "LN_NELDERMEAD", "GN_CRS2_LM", "GN_ISRES",
                                                 "GN_DIRECT_L", "GN_ESCH", "G_MLSL_LDS"};
  static const std::vector<std::string> kLocal = {"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX",
                                                  "LN_NELDERMEAD"};
  if (algorithm.rfind("nlopt:", 0) != 0) return nullptr;
  std::string rest = algorithm.substr(6);
  std::string local_name;
  if (const auto plus = rest.find('+'); plus != std::string::npos) {
    local_name = rest.substr(plus + 1);
    rest = rest.substr(0, plus);
  }
  if (std::find(kMain.begin(), kMain.end(), rest) == kMain.end()) return nullptr;
  NloptSpec spec;
  if (!ParseAlgorithm(rest, &spec.main)) return nullptr;
  spec.global = rest[0] == 'G';
  spec.native_constraints = rest == "LN_COBYLA" || rest == "GN_ISRES";
  if (rest == "G_MLSL_LDS") {
    if (local_name.empty()) local_name = "LN_BOBYQA";
    if (std::find(kLocal.begin(), kLocal.end(), local_name) == kLocal.end()) return nullptr;
    spec.has_local = ParseAlgorithm(local_name, &spec.local);
    if (!spec.has_local) return nullptr;
  } else if (!local_name.empty()) {
    return nullptr;  // only MLSL takes a local method
  }
  spec.name = "nlopt:" + rest + (spec.has_local ? "+" + local_name : "");
  return std::make_unique<NloptOptimizer>(std::move(spec));
}

}  // namespace dctsync::optimize
