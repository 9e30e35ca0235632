#include "optimize/solver/scaling.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::optimize {

VariableScaling::VariableScaling(const Problem& p)
    : lower_(p.lower), upper_(p.upper) {
  const std::size_t n = p.start.size();
  offset_.resize(n);
  scale_.resize(n);
  lower_u_.resize(n);
  upper_u_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool box = std::isfinite(p.lower[i]) && std::isfinite(p.upper[i]);
    offset_[i] = box ? p.lower[i] : 0.0;
    double s = !p.scale.empty() ? p.scale[i]
               : box           ? p.upper[i] - p.lower[i]
                               : std::max(std::abs(p.start[i]), 1.0);
    if (!(s > 0)) s = 1.0;  // a fixed variable (lower == upper): any scale works
    scale_[i] = s;
    lower_u_[i] = std::isfinite(p.lower[i]) ? (p.lower[i] - offset_[i]) / s : -INFINITY;
    upper_u_[i] = std::isfinite(p.upper[i]) ? (p.upper[i] - offset_[i]) / s : INFINITY;
  }
}

std::vector<double> VariableScaling::ToScaled(const std::vector<double>& x) const {
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    u[i] = std::clamp((x[i] - offset_[i]) / scale_[i], lower_u_[i], upper_u_[i]);
  return u;
}

std::vector<double> VariableScaling::ToUser(const double* u) const {
  std::vector<double> x(offset_.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::clamp(offset_[i] + u[i] * scale_[i], lower_[i], upper_[i]);
  return x;
}

}  // namespace dctsync::optimize
