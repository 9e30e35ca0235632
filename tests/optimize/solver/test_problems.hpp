#pragma once
// Test problems with known optima, shared by the solver tests.

#include <cmath>
#include <vector>

#include "optimize/solver/problem.hpp"

namespace dctsync::optimize::testing {

/// Rosenbrock in 2-D on [-2, 2]^2 from (-1.2, 1): minimum f = 0 at (1, 1).
inline Problem Rosenbrock() {
  Problem p;
  p.lower = {-2.0, -2.0};
  p.upper = {2.0, 2.0};
  p.start = {-1.2, 1.0};
  p.variable_names = {"x", "y"};
  p.objective = [](const std::vector<double>& v) {
    const double a = 1.0 - v[0], b = v[1] - v[0] * v[0];
    return a * a + 100.0 * b * b;
  };
  return p;
}

/// min (x-2)^2 + (y-1)^2  s.t.  g1 = x + y - 2 <= 0,  g2 = x^2 - y <= 0,  (x, y) in [-2, 2]^2.
///
/// Hand solution: the unconstrained minimum (2, 1) violates both constraints. Try both active:
/// x + y = 2 and y = x^2 give x^2 + x - 2 = 0, x = 1 (or -2), so (1, 1). KKT at (1, 1):
/// grad f = (2(x-2), 2(y-1)) = (-2, 0), grad g1 = (1, 1), grad g2 = (2x, -1) = (2, -1);
/// -2 + l1 + 2 l2 = 0 and l1 - l2 = 0 give l1 = l2 = 2/3 >= 0, so (1, 1) is a KKT point, and as f
/// and both g_i are convex it is the global minimum: x* = (1, 1), f* = 1, multipliers 2/3.
inline Problem ConstrainedQuadratic() {
  Problem p;
  p.lower = {-2.0, -2.0};
  p.upper = {2.0, 2.0};
  p.start = {0.0, 0.0};
  p.variable_names = {"x", "y"};
  p.num_constraints = 2;
  p.constraint_names = {"x + y <= 2", "x^2 <= y"};
  p.objective = [](const std::vector<double>& v) {
    return (v[0] - 2.0) * (v[0] - 2.0) + (v[1] - 1.0) * (v[1] - 1.0);
  };
  p.constraints = [](const std::vector<double>& v) {
    return std::vector<double>{v[0] + v[1] - 2.0, v[0] * v[0] - v[1]};
  };
  return p;
}

/// Returns max_i |a_i - b_i|.
inline double MaxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::fmax(d, std::fabs(a[i] - b[i]));
  return a.size() == b.size() ? d : INFINITY;
}

}  // namespace dctsync::optimize::testing
