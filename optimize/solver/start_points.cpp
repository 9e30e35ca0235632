#include "optimize/solver/start_points.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "optimize/solver/random.hpp"

namespace dctsync::optimize {

std::vector<std::vector<double>> MakeStartPoints(const Problem& p, const Options& o) {
  const std::size_t n = p.start.size();
  const std::size_t k = static_cast<std::size_t>(o.multi_start);
  std::vector<std::vector<double>> points{p.start};
  if (k <= 1) return points;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(p.lower[i]) || !std::isfinite(p.upper[i]))
      throw std::invalid_argument(VariableField(p, "problem.lower/upper", static_cast<int>(i)) +
                                  " is infinite but options.multi_start = " +
                                  std::to_string(o.multi_start) +
                                  "; multi-start needs finite bounds");
  std::mt19937_64 rng(DeriveSeed(o.seed, 0));
  const std::size_t draws = k - 1;
  std::vector<std::vector<double>> u(draws, std::vector<double>(n));
  if (o.start_sampling == StartSampling::uniform) {
    for (auto& row : u)
      for (double& v : row) v = Uniform01(rng);
  } else {
    // Latin hypercube: per dimension one draw in each of `draws` strata, strata permuted
    // (Fisher-Yates with portable draws).
    std::vector<std::size_t> perm(draws);
    for (std::size_t d = 0; d < n; ++d) {
      std::iota(perm.begin(), perm.end(), std::size_t{0});
      for (std::size_t i = draws; i > 1; --i) std::swap(perm[i - 1], perm[UniformIndex(rng, i)]);
      for (std::size_t j = 0; j < draws; ++j)
        u[j][d] = (static_cast<double>(perm[j]) + Uniform01(rng)) / static_cast<double>(draws);
    }
  }
  for (const auto& row : u) {
    std::vector<double> x(n);
    for (std::size_t d = 0; d < n; ++d)
      x[d] = std::fmin(p.upper[d], p.lower[d] + row[d] * (p.upper[d] - p.lower[d]));
    points.push_back(std::move(x));
  }
  return points;
}

}  // namespace dctsync::optimize
