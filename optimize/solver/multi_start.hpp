#pragma once
// Runs one back end from each start point and merges the starts into one Summary.

#include <functional>
#include <string>
#include <vector>

#include "optimize/solver/evaluation.hpp"
#include "optimize/solver/options.hpp"
#include "optimize/solver/problem.hpp"
#include "optimize/solver/summary.hpp"

namespace dctsync::optimize {

/// What a back end reports for one start (before forced stops are folded in).
struct StartOutcome {
  Status status = Status::not_run;  ///< the back end's own reason.
  std::string message;              ///< its wording.
};

/// Runs one start from start_point (user units); must record every evaluation in `recorder`
/// and must not throw.
using StartRunner =
    std::function<StartOutcome(int start, const std::vector<double>& start_point, StartRecorder& recorder)>;

/// Splits Options::max_evaluations over the starts (earlier starts get the remainder), runs them
/// (concurrently on Options::threads threads if parallel_starts, else in order) and merges them.
/// The merged result is independent of the thread count.
Summary RunStarts(const std::string& algorithm, const Problem& problem, const Options& options,
                  const std::vector<std::vector<double>>& start_points, bool parallel_starts,
                  const StartRunner& runner);

}  // namespace dctsync::optimize
