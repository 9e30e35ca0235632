#include "optimize/solver/evaluation.hpp"

#include <cmath>
#include <exception>

namespace dctsync::optimize {

PointValue EvaluatePoint(const Problem& problem, const std::vector<double>& x) {
  PointValue v;
  v.x = x;
  const std::size_t m = static_cast<std::size_t>(problem.num_constraints);
  try {
    if (problem.evaluate) {
      Evaluation e = problem.evaluate(x);
      v.objective = e.objective;
      v.constraints = std::move(e.constraints);
    } else {
      v.objective = problem.objective(x);
      if (m > 0) v.constraints = problem.constraints(x);
    }
    if (v.constraints.size() != m) {
      v.error = "the constraint callback returned " + std::to_string(v.constraints.size()) +
                " values; problem.num_constraints = " + std::to_string(m);
    }
  } catch (const std::exception& e) {
    v.error = std::string("a problem callback threw: ") + e.what();
  } catch (...) {
    v.error = "a problem callback threw a non-standard exception";
  }
  if (!v.error.empty()) {
    v.objective = std::numeric_limits<double>::quiet_NaN();
    v.constraints.assign(m, std::numeric_limits<double>::quiet_NaN());
  }
  v.failed = !std::isfinite(v.objective);
  v.max_violation = 0.0;
  for (double g : v.constraints) {
    if (!std::isfinite(g)) {
      v.failed = true;
      v.max_violation = std::numeric_limits<double>::infinity();
    } else if (g > v.max_violation) {
      v.max_violation = g;
    }
  }
  return v;
}

bool IsBetter(const PointValue& a, const PointValue& b, double tol) {
  if (a.failed != b.failed) return !a.failed;
  if (a.failed) return false;
  const bool fa = a.max_violation <= tol, fb = b.max_violation <= tol;
  if (fa != fb) return fa;
  if (fa) return a.objective < b.objective;
  if (a.max_violation != b.max_violation) return a.max_violation < b.max_violation;
  return a.objective < b.objective;
}

RunState::RunState(const Options& options)
    : options_(options), t0_(std::chrono::steady_clock::now()) {}

double RunState::ElapsedS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

double RunState::RemainingS() const {
  if (std::isinf(options_.max_time_s)) return options_.max_time_s;
  const double left = options_.max_time_s - ElapsedS();
  return left > 0 ? left : 0.0;
}

Status RunState::StopReason() const {
  std::lock_guard lock(mutex_);
  return stop_reason_;
}

void RunState::RequestStop(Status reason) {
  // Caller holds mutex_.
  if (stop_reason_ == Status::not_run) stop_reason_ = reason;
  stop_.store(true);
}

void RunState::OnEvaluation(const PointValue& value, bool feasible) {
  std::lock_guard lock(mutex_);
  ++evaluations_;
  if (feasible && value.objective < best_) best_ = value.objective;
  const double elapsed = ElapsedS();
  if (elapsed >= options_.max_time_s) RequestStop(Status::max_time);
  if (options_.progress) {
    bool keep_going = true;
    try {
      keep_going = options_.progress(Progress{evaluations_, best_, elapsed});
    } catch (...) {
      keep_going = false;  // a throwing progress callback stops the run like returning false
    }
    if (!keep_going) RequestStop(Status::stopped_by_callback);
  }
}

StartRecorder::StartRecorder(int start, int budget, const Options& options, RunState& run)
    : start_(start), budget_(budget), options_(options), run_(run) {
  best_.failed = true;
}

bool StartRecorder::CanEvaluate(int n) const {
  return !MustStop() && evaluations_ + n <= budget_;
}

bool StartRecorder::MustStop() const {
  return budget_spent_ || evaluations_ >= budget_ || !error_.empty() || run_.StopRequested();
}

Status StartRecorder::ForcedStatus() const {
  if (!error_.empty()) return Status::solver_failure;
  if (run_.StopRequested()) return run_.StopReason();
  if (budget_spent_ || evaluations_ >= budget_) return Status::max_evaluations;
  return Status::not_run;
}

std::string StartRecorder::ForcedMessage() const {
  switch (ForcedStatus()) {
    case Status::solver_failure: return error_;
    case Status::max_time: return "wall-time budget options.max_time_s spent";
    case Status::stopped_by_callback: return "the progress callback asked to stop";
    case Status::max_evaluations:
      return "evaluation budget spent (" + std::to_string(evaluations_) + " of " +
             std::to_string(budget_) + ")";
    default: return "";
  }
}

void StartRecorder::Record(const PointValue& value) {
  const int index = evaluations_++;
  if (value.failed) ++failed_;
  if (!value.error.empty() && error_.empty())
    error_ = "evaluation " + std::to_string(index) + " of start " + std::to_string(start_) + ": " +
             value.error;
  const double tol = options_.constraint_tolerance;
  const bool feasible = !value.failed && value.max_violation <= tol;
  if (!have_best_ || IsBetter(value, best_, tol)) {
    best_ = value;
    have_best_ = true;
  }
  if (feasible && value.objective < best_feasible_f_) best_feasible_f_ = value.objective;
  if (options_.record_history)
    history_.push_back(HistoryEntry{index, start_, value.objective, value.max_violation,
                                    best_feasible_f_, value.failed});
  run_.OnEvaluation(value, feasible);
}

}  // namespace dctsync::optimize
