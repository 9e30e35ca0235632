#pragma once
// Problem: what to minimize — bounds, start, scales, objective and inequality constraints g(x) <= 0.

#include <functional>
#include <string>
#include <vector>

namespace dctsync::optimize {

/// Objective and constraint values of one evaluation (constraints g_i(x) <= 0 when feasible).
struct Evaluation {
  double objective = 0.0;          ///< f(x); NaN or inf marks a failed evaluation (e.g. a failed simulation).
  std::vector<double> constraints; ///< g(x), exactly num_constraints values; NaN/inf marks a failure.
};

/// A bound-constrained minimization problem with optional inequality constraints.
/// The dimension n is start.size(); lower, upper (and scale, names if given) have n entries.
/// The callbacks must be thread-safe when Options::threads > 1 (they may run concurrently) and
/// are never called outside [lower, upper]. They may throw: the run then stops with solver_failure.
struct Problem {
  std::vector<double> lower;  ///< lower bounds; -inf allowed for local algorithms only.
  std::vector<double> upper;  ///< upper bounds; +inf allowed for local algorithms only.
  std::vector<double> start;  ///< starting point, inside [lower, upper]; the first multi-start start.
  /// Scale per variable (> 0); empty = automatic: upper - lower where both are finite, else
  /// max(|start|, 1). The solvers work on u = (x - offset) / scale with offset = lower where both
  /// bounds are finite (so a finite box becomes [0, 1] with automatic scales), else offset = 0.
  /// Tolerances on x (xtol_abs) and finite-difference steps are in these scaled units.
  std::vector<double> scale;
  std::vector<std::string> variable_names;  ///< optional (empty or n names), used in messages.

  int num_constraints = 0;                    ///< m, the number of inequality constraints g_i(x) <= 0.
  std::vector<std::string> constraint_names;  ///< optional (empty or m names).

  /// f(x). Either set objective (and constraints when m > 0), or set evaluate.
  std::function<double(const std::vector<double>& x)> objective;
  /// g(x), returning all m constraint values at once.
  std::function<std::vector<double>(const std::vector<double>& x)> constraints;
  /// Alternative to objective + constraints: computes both from one run (e.g. one simulation).
  std::function<Evaluation(const std::vector<double>& x)> evaluate;

  /// Returns n, the number of variables.
  int Dimension() const { return static_cast<int>(start.size()); }
};

/// Throws std::invalid_argument naming the field, value and rule if the problem is malformed
/// (sizes, NaN, lower > upper, start outside bounds, scale <= 0, missing callbacks).
void ValidateProblem(const Problem& problem);

/// Returns "problem.start[1] (gain_K)"-style field path for variable i (name appended when known).
std::string VariableField(const Problem& problem, const std::string& field, int i);

}  // namespace dctsync::optimize
