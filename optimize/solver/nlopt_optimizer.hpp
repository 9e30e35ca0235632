#pragma once
// NLopt back end: the "nlopt:..." algorithms of SupportedAlgorithms().

#include <memory>
#include <string>

#include "optimize/solver/optimizer.hpp"

namespace dctsync::optimize {

/// Returns the NLopt optimizer for an "nlopt:..." name, or nullptr if the name is not one.
std::unique_ptr<Optimizer> MakeNloptOptimizer(const std::string& algorithm);

}  // namespace dctsync::optimize
