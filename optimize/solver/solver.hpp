#pragma once
// The public solver API in one include: Problem, Options, Summary, Optimizer, MakeOptimizer.

#include "optimize/solver/algorithms.hpp"  // IWYU pragma: export
#include "optimize/solver/optimizer.hpp"   // IWYU pragma: export
#include "optimize/solver/options.hpp"     // IWYU pragma: export
#include "optimize/solver/problem.hpp"     // IWYU pragma: export
#include "optimize/solver/status.hpp"      // IWYU pragma: export
#include "optimize/solver/summary.hpp"     // IWYU pragma: export
