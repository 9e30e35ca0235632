#include "optimize/solver/optimizer.hpp"

#include <stdexcept>

#include "optimize/solver/algorithms.hpp"
#include "optimize/solver/ipopt_optimizer.hpp"
#include "optimize/solver/nlopt_optimizer.hpp"

namespace dctsync::optimize {

std::unique_ptr<Optimizer> MakeOptimizer(const std::string& algorithm) {
  if (algorithm == "ipopt") return MakeIpoptOptimizer();
  if (auto nlopt = MakeNloptOptimizer(algorithm)) return nlopt;
  throw std::invalid_argument(UnknownAlgorithmMessage(algorithm));
}

Summary Minimize(const Problem& problem, const Options& options) {
  return MakeOptimizer(options.algorithm)->Minimize(problem, options);
}

}  // namespace dctsync::optimize
