#pragma once
// VariableScaling: maps user variables x to the solver's scaled variables u = (x - offset) / scale.

#include <vector>

#include "optimize/solver/problem.hpp"

namespace dctsync::optimize {

/// The affine map between user variables x and scaled variables u (see Problem::scale).
class VariableScaling {
 public:
  /// Builds the map of a validated problem.
  explicit VariableScaling(const Problem& problem);

  /// Returns u for x.
  std::vector<double> ToScaled(const std::vector<double>& x) const;
  /// Returns x for u, clamped to the problem's bounds (rounding never leaves the box).
  std::vector<double> ToUser(const double* u) const;
  /// Returns the scaled lower bounds (may be -inf).
  const std::vector<double>& ScaledLower() const { return lower_u_; }
  /// Returns the scaled upper bounds (may be +inf).
  const std::vector<double>& ScaledUpper() const { return upper_u_; }
  /// Returns the number of variables.
  int Dimension() const { return static_cast<int>(offset_.size()); }

 private:
  std::vector<double> offset_, scale_, lower_, upper_, lower_u_, upper_u_;
};

}  // namespace dctsync::optimize
