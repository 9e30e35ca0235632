#include "design/stability.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace dctsync::design {

namespace {

constexpr double kPi = std::numbers::pi;

// Upper bound of |num(s)/den(s)| on |s| = R given den's roots (den = lead·Π(s − r_i)).
double LoopBoundOnCircle(const Polynomial& num, const Polynomial& den,
                         const std::vector<std::complex<double>>& den_roots, double R) {
  double n = 0.0;
  for (int i = 0; i <= num.Degree(); ++i) n += std::abs(num.Coefficient(i)) * std::pow(R, i);
  double d = std::abs(den.Leading());
  for (const auto& r : den_roots) d *= std::max(R - std::abs(r), 0.0);
  return d > 0.0 ? n / d : std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<std::complex<double>> ClosedLoopPoles(const DiscreteTransferFunction& loop) {
  const DiscreteTransferFunction f = FoldDelay(loop);
  return (f.den + f.num).Roots();
}

std::vector<std::complex<double>> ClosedLoopPoles(const TransferFunction& loop) {
  if (loop.input_delay_s != 0.0) {
    throw std::invalid_argument("input_delay_s = " + std::to_string(loop.input_delay_s) +
                                " s; closed-loop poles are only finite in number without delay (use "
                                "CountClosedLoopRhpRoots)");
  }
  return (loop.den + loop.num).Roots();
}

bool IsSchurStable(const Polynomial& p) {
  if (!p.IsFinite()) {
    const auto roots = p.Roots();
    return std::all_of(roots.begin(), roots.end(), [](auto r) { return std::abs(r) < 1.0; });
  }
  std::vector<double> a = p.Trimmed().Ascending();
  if (a.empty()) throw std::invalid_argument("roots of the zero polynomial are undefined; need a nonzero coefficient");
  // Schur–Cohn: with k = a_0/a_n, p has all roots in |z| < 1 iff |k| < 1 and (p − k·z^n·p(1/z))/z,
  // of degree n − 1, has; its coefficients are a_{i+1} − k·a_{n−1−i}.
  std::vector<double> b(a.size());
  for (std::size_t n = a.size() - 1; n > 0; --n) {
    const double k = a[0] / a[n];
    if (!(std::abs(k) < 1.0)) return false;
    for (std::size_t i = 0; i < n; ++i) b[i] = a[i + 1] - k * a[n - 1 - i];
    std::swap(a, b);
  }
  return true;
}

bool IsClosedLoopStable(const DiscreteTransferFunction& loop) {
  const DiscreteTransferFunction f = FoldDelay(loop);
  return IsSchurStable(f.den + f.num);
}

bool IsClosedLoopStable(const TransferFunction& loop) {
  if (loop.input_delay_s == 0.0) {
    const auto poles = ClosedLoopPoles(loop);
    return std::all_of(poles.begin(), poles.end(), [](auto p) { return p.real() < 0.0; });
  }
  const RightHalfPlaneCount c = CountClosedLoopRhpRoots(loop);
  return c.roots == 0 && !c.root_on_imaginary_axis && !c.neutral_unstable && !c.undetermined;
}

RightHalfPlaneCount CountClosedLoopRhpRoots(const TransferFunction& loop) {
  ValidateStructure(loop);
  const Polynomial num = loop.num.Trimmed();
  const Polynomial& den = loop.den;
  const double tau = loop.input_delay_s;
  if (num.Degree() > den.Degree()) {
    throw std::invalid_argument("loop num degree " + std::to_string(num.Degree()) + " > den degree " +
                                std::to_string(den.Degree()) + "; the loop must be proper");
  }
  RightHalfPlaneCount count;
  const double neutral = num.Degree() == den.Degree() ? std::abs(num.Leading() / den.Leading()) : 0.0;
  if (tau > 0.0 && neutral >= 1.0) {
    count.neutral_unstable = true;
    return count;
  }
  const auto den_roots = den.Degree() >= 1 ? den.Roots() : std::vector<std::complex<double>>{};
  double root_scale = 1.0;
  for (const auto& r : den_roots) root_scale = std::max(root_scale, std::abs(r));
  for (const auto& r : (num.Degree() >= 1 ? num.Roots() : std::vector<std::complex<double>>{}))
    root_scale = std::max(root_scale, std::abs(r));
  // Radius with |L| <= target on the whole right half-plane beyond it (|e^{−sτ}| <= 1 there).
  const double target = (1.0 + neutral) / 2.0 < 0.5 ? 0.5 : (1.0 + neutral) / 2.0;
  double R = 2.0 * root_scale;
  while (LoopBoundOnCircle(num, den, den_roots, R) > target && R * tau <= 0.3 * kMaxNyquistPoints) R *= 2.0;
  if (R * tau > 0.3 * kMaxNyquistPoints) {
    count.undetermined = true;
    return count;
  }

  // Δ(jω) = den + num·e^{−jωτ}, flagged as zero when |Δ| <= 1e-12·√(|den|² + |num|²).
  struct Value {
    std::complex<double> delta;
    bool zero;
  };
  auto at = [&](double w) {
    const std::complex<double> s(0.0, w), d = den(s), n = num(s), v = d + n * std::polar(1.0, -w * tau);
    const double scale = std::norm(d) + std::norm(n);  // squares: no hypot on the hot path
    return Value{v, std::isfinite(scale) ? std::norm(v) <= 1e-24 * scale
                                         : std::abs(v) <= 1e-12 * (std::abs(d) + std::abs(n))};
  };
  // Base grid: 0, then log spacing (ratio 1.02) merged with steps of 0.3 rad of delay phase.
  std::vector<double> grid{0.0};
  for (double w = root_scale * 1e-6; w < R; ) {
    grid.push_back(w);
    double next = w * 1.02;
    if (tau > 0.0) next = std::min(next, w + 0.3 / tau);
    w = next;
  }
  grid.push_back(R);
  double total = 0.0;  // unwrapped change of arg Δ(jω) over [0, R]
  Value previous = at(0.0);
  if (previous.zero) { count.root_on_imaginary_axis = true; return count; }
  // Accumulates the phase change from (a, va) to (b, vb), bisecting while it exceeds 0.5 rad.
  std::function<bool(double, std::complex<double>, double, std::complex<double>, int)> track =
      [&](double a, std::complex<double> va, double b, std::complex<double> vb, int depth) {
        const double step = std::arg(vb * std::conj(va));
        if (std::abs(step) <= 0.5) { total += step; return true; }
        if (depth > 60) return false;
        const double m = 0.5 * (a + b);
        const Value vm = at(m);
        if (vm.zero) return false;
        return track(a, va, m, vm.delta, depth + 1) && track(m, vm.delta, b, vb, depth + 1);
      };
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const Value v = at(grid[i]);
    if (v.zero || !track(grid[i - 1], previous.delta, grid[i], v.delta, 0)) {
      count.root_on_imaginary_axis = true;
      return count;
    }
    previous = v;
  }
  // Arc from −jR through +R to +jR: den's factors exactly, (1 + L) stays in Re > 0.
  const std::complex<double> top(0.0, R);
  double arc = 0.0;
  // Each factor (s − r) turns by arg(jR − r) − arg(−jR − r): in (0, π) for Re r < 0, π on the
  // axis, (π, 2π) for Re r > 0 — the raw difference of principal arguments, no wrapping needed.
  for (const auto& r : den_roots) arc += std::arg(top - r) - std::arg(-top - r);
  const std::complex<double> l_top = num(top) / den(top) * std::polar(1.0, -R * tau);
  arc += 2.0 * std::arg(1.0 + l_top);
  count.roots = static_cast<int>(std::lround((arc - 2.0 * total) / (2 * kPi)));
  return count;
}

}  // namespace dctsync::design
