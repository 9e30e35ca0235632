#pragma once
// Finite-difference gradient of f and Jacobian of g on the scaled variables.
//
// Step per variable i: h_i = rel * max(|u_i|, 1) on the scaled variable u_i (rel = cbrt(eps) ~ 6e-6
// for central, sqrt(eps) ~ 1.5e-8 for forward differences unless Options::fd_relative_step is set),
// rounded so that u_i + h_i is exactly representable. Central differences (u +- h) are used where
// both points are inside the bounds; next to a bound the second-order one-sided formula
// (-3 v0 + 4 v(u+h) - v(u+2h)) / 2h pointing inwards (same cost, same order); in a box narrower
// than 2h a first-order difference with the step shrunk to fit. If a stencil point fails
// (NaN/inf), a first-order difference with the other point (or the centre) is used instead.

#include <vector>

namespace dctsync::optimize {

/// The points to evaluate for one finite-difference gradient and how to combine them.
class FiniteDifferenceStencil {
 public:
  /// Plans the stencil at scaled point u inside [lower, upper].
  FiniteDifferenceStencil(const std::vector<double>& u, const std::vector<double>& lower,
                          const std::vector<double>& upper, bool central, double relative_step);

  /// Returns the points (scaled) to evaluate, besides the centre u.
  const std::vector<std::vector<double>>& Points() const { return points_; }

  /// Combines values ([f, g_1..g_m] per point; ok[k] false if point k failed) and the centre's
  /// values into d(values)/du as a row-major (1+m) x n matrix; returns false if some derivative
  /// cannot be formed (all usable points failed).
  bool Combine(const std::vector<double>& center, bool center_ok,
               const std::vector<std::vector<double>>& values, const std::vector<bool>& ok,
               std::vector<double>& derivative) const;

 private:
  enum class Scheme { none, central, one_sided2, one_sided1 };
  struct Column {
    Scheme scheme = Scheme::none;
    double h = 0.0;      // signed step (negative = backward)
    int first = -1;      // index of the point u + h in points_
    int second = -1;     // index of u - h (central) or u + 2h (one_sided2)
  };
  std::vector<Column> columns_;
  std::vector<std::vector<double>> points_;
};

}  // namespace dctsync::optimize
