#pragma once
// The algorithm names MakeOptimizer accepts, and "did you mean" for typos.

#include <string>
#include <vector>

namespace dctsync::optimize {

/// Returns every accepted algorithm name, e.g. "nlopt:LN_BOBYQA", "nlopt:G_MLSL_LDS+LN_BOBYQA", "ipopt".
const std::vector<std::string>& SupportedAlgorithms();

/// Returns a one-line description of an accepted algorithm name (for --help), "" if unknown.
std::string DescribeAlgorithm(const std::string& name);

/// Returns the accepted name closest to `name` (case-insensitive edit distance), for "did you mean".
std::string ClosestAlgorithm(const std::string& name);

/// Returns the message for an unknown name: the name, the closest match and the accepted list.
std::string UnknownAlgorithmMessage(const std::string& name);

}  // namespace dctsync::optimize
