#pragma once
// Multi-start points: the given start, then seeded Latin-hypercube or uniform points in the box.

#include <vector>

#include "optimize/solver/options.hpp"
#include "optimize/solver/problem.hpp"

namespace dctsync::optimize {

/// Returns Options::multi_start points (user units): Problem::start first, the others drawn from
/// std::mt19937_64(DeriveSeed(seed, 0)). Throws std::invalid_argument if more than one start is
/// asked for and some bound is infinite.
std::vector<std::vector<double>> MakeStartPoints(const Problem& problem, const Options& options);

}  // namespace dctsync::optimize
