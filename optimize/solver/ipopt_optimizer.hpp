#pragma once
// Ipopt back end ("ipopt"): interior point, finite-difference derivatives, L-BFGS Hessian.

#include <memory>

#include "optimize/solver/optimizer.hpp"

namespace dctsync::optimize {

/// Returns the Ipopt optimizer. Gradients and the constraint Jacobian come from finite
/// differences on the scaled variables (see finite_difference.hpp), evaluated in parallel on
/// Options::threads threads; every evaluation counts toward Options::max_evaluations. Starts run
/// one after another (Ipopt's linear solver is not thread-safe). Nothing is printed.
std::unique_ptr<Optimizer> MakeIpoptOptimizer();

}  // namespace dctsync::optimize
