#include "optimize/solver/multi_start.hpp"

#include <cmath>
#include <memory>

#include "optimize/parallel/parallel_map.hpp"

namespace dctsync::optimize {

namespace {

bool IsConverged(Status s) {
  return s == Status::converged || s == Status::converged_ftol || s == Status::converged_xtol ||
         s == Status::roundoff_limited;
}

StartOutcome RunOne(const StartRunner& runner, int start, const std::vector<double>& point, int restarts,
                    StartRecorder& recorder) {
  StartOutcome outcome;
  if (!recorder.MustStop()) {
    try {
      outcome = runner(start, point, recorder);
      int restarted = 0;
      while (restarted < restarts && IsConverged(outcome.status) && recorder.Evaluations() > 0 &&
             !recorder.MustStop()) {
        const double before = recorder.Best().objective;
        const StartOutcome again = runner(start, recorder.Best().x, recorder);
        ++restarted;
        if (again.status != Status::not_run) outcome = again;
        if (!(recorder.Best().objective < before)) break;  // no progress: a converged stop
      }
      if (restarted > 0) outcome.message += " (" + std::to_string(restarted) + " restarts from the best point)";
    } catch (const std::exception& e) {  // a back end must not throw; be safe anyway
      outcome = {Status::solver_failure, std::string("internal error: ") + e.what()};
    }
  }
  // A thrown user callback and global stops override what the solver says about itself.
  const Status forced = recorder.ForcedStatus();
  if (forced == Status::solver_failure || outcome.status == Status::not_run ||
      (forced != Status::not_run && forced != Status::max_evaluations)) {
    if (forced != Status::not_run) outcome = {forced, recorder.ForcedMessage()};
  }
  if (outcome.status == Status::not_run)
    outcome = {Status::solver_failure, "the solver returned without a status"};
  return outcome;
}

}  // namespace

Summary RunStarts(const std::string& algorithm, const Problem& problem, const Options& options,
                  const std::vector<std::vector<double>>& points, bool parallel_starts,
                  const StartRunner& runner) {
  RunState run(options);
  const int k = static_cast<int>(points.size());
  std::vector<std::unique_ptr<StartRecorder>> recorders;
  for (int s = 0; s < k; ++s) {
    const int budget = options.max_evaluations / k + (s < options.max_evaluations % k ? 1 : 0);
    recorders.push_back(std::make_unique<StartRecorder>(s, budget, options, run));
  }
  std::vector<StartOutcome> outcomes(static_cast<std::size_t>(k));
  ParallelFor(
      static_cast<std::size_t>(k),
      [&](std::size_t s) {
        outcomes[s] = RunOne(runner, static_cast<int>(s), points[s], options.restarts, *recorders[s]);
      },
      parallel_starts ? ResolveThreadCount(options.threads) : 1);

  Summary summary;
  summary.algorithm = algorithm;
  summary.seed = options.seed;
  int best = -1;
  int failed_start = -1;
  for (int s = 0; s < k; ++s) {
    const StartRecorder& r = *recorders[static_cast<std::size_t>(s)];
    const StartOutcome& o = outcomes[static_cast<std::size_t>(s)];
    StartResult sr;
    sr.start = s;
    sr.start_point = points[static_cast<std::size_t>(s)];
    sr.status = o.status;
    sr.message = o.message;
    sr.evaluations = r.Evaluations();
    sr.budget = r.Budget();
    if (r.Evaluations() > 0) {
      sr.x = r.Best().x;
      sr.objective = r.Best().objective;
      sr.max_violation = r.Best().max_violation;
      sr.feasible = !r.Best().failed && r.Best().max_violation <= options.constraint_tolerance;
      if (best < 0 || IsBetter(r.Best(), recorders[static_cast<std::size_t>(best)]->Best(),
                               options.constraint_tolerance))
        best = s;
    }
    if (o.status == Status::solver_failure && failed_start < 0) failed_start = s;
    summary.evaluations += r.Evaluations();
    summary.failed_evaluations += r.FailedEvaluations();
    for (HistoryEntry h : r.History()) {
      h.evaluation = static_cast<int>(summary.history.size());
      h.best_objective = summary.history.empty()
                             ? h.best_objective
                             : std::fmin(summary.history.back().best_objective, h.best_objective);
      summary.history.push_back(h);
    }
    summary.starts.push_back(std::move(sr));
  }
  summary.best_start = best;
  if (best >= 0) {
    const PointValue& b = recorders[static_cast<std::size_t>(best)]->Best();
    summary.x = b.x;
    summary.objective = b.objective;
    summary.constraints = b.constraints;
    summary.max_violation = b.max_violation;
    summary.feasible = !b.failed && b.max_violation <= options.constraint_tolerance;
  } else {
    summary.x = problem.start;
  }
  const std::string prefix = k > 1 ? "start " : "";
  if (failed_start >= 0) {
    const StartResult& f = summary.starts[static_cast<std::size_t>(failed_start)];
    summary.status = Status::solver_failure;
    summary.message = k > 1 ? "start " + std::to_string(failed_start) + ": " + f.message : f.message;
  } else {
    const StartResult& b = summary.starts[static_cast<std::size_t>(best >= 0 ? best : 0)];
    summary.status = b.status;
    summary.message = k > 1 ? "best of " + std::to_string(k) + " starts is start " +
                                  std::to_string(b.start) + ": " + b.message
                            : b.message;
  }
  summary.wall_s = run.ElapsedS();
  return summary;
}

}  // namespace dctsync::optimize
