#pragma once
// Options: how to minimize — algorithm, budgets, tolerances, seed, multi-start, threads, progress.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace dctsync::optimize {

/// What the progress callback sees after each evaluation.
struct Progress {
  int evaluations = 0;  ///< evaluations so far, over all starts.
  double best_objective = std::numeric_limits<double>::infinity();  ///< best feasible f so far (inf if none).
  double elapsed_s = 0.0;  ///< wall time since Minimize began.
};

/// Called after every evaluation (serialized, never concurrently); return false to stop the run.
using ProgressCallback = std::function<bool(const Progress&)>;

/// How the multi-start points after the first (Problem::start) are drawn inside the bounds.
enum class StartSampling { latin_hypercube, uniform };

/// Plain options of Optimizer::Minimize, defaults beside each field.
struct Options {
  std::string algorithm = "nlopt:LN_BOBYQA";  ///< used by the free Minimize(); see SupportedAlgorithms().
  int max_evaluations = 1000;  ///< > 0; total over all starts, finite-difference evaluations included.
  double max_time_s = std::numeric_limits<double>::infinity();  ///< > 0; wall-time budget (inf = none).
  double xtol_rel = 1e-8;      ///< >= 0; stop when the scaled step is below xtol_rel*|u| (0 = off).
  double xtol_abs = 0.0;       ///< >= 0; stop when every scaled step is below this (0 = off).
  double ftol_rel = 1e-12;     ///< >= 0; stop when |Δf| < ftol_rel*|f| (0 = off).
  double ftol_abs = 0.0;       ///< >= 0; stop when |Δf| < ftol_abs (0 = off).
  double kkt_tolerance = 1e-8;         ///< > 0; Ipopt's "tol" (scaled KKT error).
  double constraint_tolerance = 1e-6;  ///< >= 0; g_i(x) <= this counts as satisfied (user units).
  std::uint64_t seed = 1;      ///< seeds every random draw (start points, stochastic NLopt algorithms).
  int multi_start = 1;         ///< >= 1; number of starts; the first is Problem::start.
  /// >= 0; when a start converges with budget left, restart it from its best point (a fresh
  /// trust region or simplex) up to this many times, while each restart improves on the best
  /// objective. Helps on objectives with small jumps (e.g. from sampled simulations).
  int restarts = 0;
  StartSampling start_sampling = StartSampling::latin_hypercube;  ///< how starts 2..k are drawn.
  int threads = 0;             ///< >= 0; 0 = hardware_concurrency. Results never depend on it.
  /// >= 0; objective value NLopt sees at a failed point (NaN/inf); 0 = automatic: the largest
  /// finite value seen so far in this start plus 10% of its magnitude plus 1 (a huge constant
  /// ruins the models of BOBYQA/COBYLA). A failed constraint is shown as max(1, 2 * largest |g_i|
  /// seen so far).
  double failure_penalty = 0.0;
  /// > 0; exact-penalty weight w in f + w*sum(max(0, g_i)) for the global NLopt algorithms without
  /// native constraints. Exact once w exceeds the largest Lagrange multiplier; much larger values
  /// stall DIRECT (on the test quadratic with multipliers 2/3, w = 100 stalls, w = 1..10 converge),
  /// so normalize f and g to O(1) (e.g. divide by baseline values).
  double penalty_weight = 10.0;
  bool central_differences = true;  ///< Ipopt gradients: central (2n evaluations) or forward (n).
  double fd_relative_step = 0.0;    ///< >= 0; finite-difference step relative to max(|u_i|, 1);
                                    ///< 0 = automatic: cbrt(eps) central, sqrt(eps) forward.
  bool record_history = true;       ///< keep one HistoryEntry per evaluation in the Summary.
  ProgressCallback progress;        ///< optional; the CLI hooks it to stderr.
};

/// Throws std::invalid_argument naming the field, value and rule if an option is out of range.
void ValidateOptions(const Options& options);

}  // namespace dctsync::optimize
