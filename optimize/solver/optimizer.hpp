#pragma once
// Optimizer: one interface over the NLopt and Ipopt back ends, and the factory by name.

#include <memory>
#include <string>

#include "optimize/solver/options.hpp"
#include "optimize/solver/problem.hpp"
#include "optimize/solver/summary.hpp"

namespace dctsync::optimize {

/// A minimizer of Problem (derivative-free or finite-difference based).
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  /// Returns the algorithm name this optimizer was made for, e.g. "nlopt:LN_BOBYQA".
  virtual std::string Name() const = 0;
  /// Minimizes the problem; throws std::invalid_argument on bad problem/options before any
  /// evaluation; every other outcome (failure, budget, exceptions of the callbacks) is in the
  /// Summary. Ignores options.algorithm (the optimizer's own algorithm is used).
  virtual Summary Minimize(const Problem& problem, const Options& options) const = 0;
};

/// Returns the optimizer for `algorithm` (one of SupportedAlgorithms(); "nlopt:G_MLSL_LDS" alone
/// means "+LN_BOBYQA"); throws std::invalid_argument with a "did you mean" for unknown names.
std::unique_ptr<Optimizer> MakeOptimizer(const std::string& algorithm);

/// Minimizes with MakeOptimizer(options.algorithm); throws like MakeOptimizer and Optimizer::Minimize.
Summary Minimize(const Problem& problem, const Options& options);

}  // namespace dctsync::optimize
