#include "optimize/solver/finite_difference.hpp"

#include <cmath>
#include <limits>

namespace dctsync::optimize {

FiniteDifferenceStencil::FiniteDifferenceStencil(const std::vector<double>& u,
                                                 const std::vector<double>& lower,
                                                 const std::vector<double>& upper, bool central,
                                                 double relative_step) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double rel = relative_step > 0 ? relative_step : (central ? std::cbrt(eps) : std::sqrt(eps));
  const std::size_t n = u.size();
  columns_.resize(n);
  auto add_point = [&](std::size_t i, double step) {
    std::vector<double> p = u;
    p[i] = u[i] + step;
    points_.push_back(std::move(p));
    return static_cast<int>(points_.size() - 1);
  };
  for (std::size_t i = 0; i < n; ++i) {
    Column& c = columns_[i];
    double h = rel * std::fmax(std::fabs(u[i]), 1.0);
    h = (u[i] + h) - u[i];  // exactly representable step
    const double room_up = upper[i] - u[i], room_down = u[i] - lower[i];
    if (central && room_up >= h && room_down >= h) {
      c = {Scheme::central, h, add_point(i, h), add_point(i, -h)};
    } else if (central && (room_up >= 2 * h || room_down >= 2 * h)) {
      c.scheme = Scheme::one_sided2;
      c.h = room_up >= 2 * h ? h : -h;
      c.first = add_point(i, c.h);
      c.second = add_point(i, 2 * c.h);
    } else if (!central && (room_up >= h || room_down >= h)) {
      c.scheme = Scheme::one_sided1;
      c.h = room_up >= h ? h : -h;
      c.first = add_point(i, c.h);
    } else {
      const double room = std::fmax(room_up, room_down);
      if (!(room > 0)) continue;  // fixed variable: derivative 0
      c.scheme = Scheme::one_sided1;
      c.h = room_up >= room_down ? room_up : -room_down;
      c.first = add_point(i, c.h);
    }
  }
}

bool FiniteDifferenceStencil::Combine(const std::vector<double>& center, bool center_ok,
                                      const std::vector<std::vector<double>>& values,
                                      const std::vector<bool>& ok,
                                      std::vector<double>& derivative) const {
  const std::size_t n = columns_.size();
  const std::size_t rows = center.size();
  derivative.assign(rows * n, 0.0);
  auto ok_at = [&](int k) { return k >= 0 && ok[static_cast<std::size_t>(k)]; };
  for (std::size_t i = 0; i < n; ++i) {
    const Column& c = columns_[i];
    for (std::size_t r = 0; r < rows; ++r) {
      double d = 0.0;
      switch (c.scheme) {
        case Scheme::none:
          break;
        case Scheme::central:
          if (ok_at(c.first) && ok_at(c.second)) {
            d = (values[c.first][r] - values[c.second][r]) / (2 * c.h);
          } else if (center_ok && ok_at(c.first)) {
            d = (values[c.first][r] - center[r]) / c.h;
          } else if (center_ok && ok_at(c.second)) {
            d = (center[r] - values[c.second][r]) / c.h;
          } else {
            return false;
          }
          break;
        case Scheme::one_sided2:
          if (!center_ok || !ok_at(c.first)) return false;
          d = ok_at(c.second)
                  ? (-3 * center[r] + 4 * values[c.first][r] - values[c.second][r]) / (2 * c.h)
                  : (values[c.first][r] - center[r]) / c.h;
          break;
        case Scheme::one_sided1:
          if (!center_ok || !ok_at(c.first)) return false;
          d = (values[c.first][r] - center[r]) / c.h;
          break;
      }
      derivative[r * n + i] = d;
    }
  }
  return true;
}

}  // namespace dctsync::optimize
