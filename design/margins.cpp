#include "design/margins.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "design/frequency_response.hpp"
#include "design/scalar_solvers.hpp"

namespace dctsync::design {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / kPi;

// Returns the argument of the peak of f over the grid (values[i] = f(grid[i])), refined between the neighbours.
std::pair<double, double> Peak(const std::function<double(double)>& f, const std::vector<double>& grid,
                               const std::vector<double>& values) {
  const std::size_t best =
      static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  if (best == 0 || best + 1 == grid.size()) return {grid[best], values[best]};
  const double w = MaximizeGolden(f, grid[best - 1], grid[best + 1]);
  const double at_w = f(w);
  return at_w > values[best] ? std::pair{w, at_w} : std::pair{grid[best], values[best]};
}

// p(−x): the coefficient of x^i times (−1)^i.
Polynomial Mirrored(const Polynomial& p) {
  std::vector<double> a = p.Ascending();
  for (std::size_t i = 1; i < a.size(); i += 2) a[i] = -a[i];
  return Polynomial::FromAscending(std::move(a));
}

Polynomial Magnitudes(const Polynomial& p) {
  std::vector<double> a = p.Ascending();
  for (double& c : a) c = std::abs(c);
  return Polynomial::FromAscending(std::move(a));
}

// a·b − c·d without the leading coefficients that cancel to rounding (|coefficient| <= 1e-12 of
// the magnitudes that met in it), which would otherwise appear as spurious huge roots.
Polynomial Difference(const Polynomial& a, const Polynomial& b, const Polynomial& c, const Polynomial& d) {
  std::vector<double> v = (a * b - c * d).Ascending();
  const Polynomial size = Magnitudes(a) * Magnitudes(b) + Magnitudes(c) * Magnitudes(d);
  while (!v.empty() && std::abs(v.back()) <= 1e-12 * size.Coefficient(static_cast<int>(v.size()) - 1)) v.pop_back();
  return Polynomial::FromAscending(std::move(v));
}

// Frequencies in (0, top] where the boundary values of `q` vanish: roots s = jω of q(s)
// (continuous) or z = e^{jωT} of q(z) (discrete), each refined on f (a real function of ω that
// changes sign there) or kept when f is already ~0 there.
std::vector<double> BoundaryRoots(const Polynomial& q, const FrequencyFunction& loop, double top,
                                  const std::function<double(double)>& f) {
  std::vector<double> out;
  if (q.Degree() < 1 || q.IsZero()) return out;
  for (const auto& r : q.Roots()) {
    double w = 0.0;
    if (loop.IsDiscrete()) {
      if (std::abs(std::abs(r) - 1.0) > 1e-6 || r.imag() < 0.0) continue;
      w = std::abs(std::arg(r)) / loop.sample_time_s;
    } else {
      if (std::abs(r.real()) > 1e-6 * std::abs(r) || r.imag() <= 0.0) continue;
      w = r.imag();
    }
    if (!(w > 0.0) || w > top * (1 + 1e-12)) continue;
    w = std::min(w, top);
    const double a = w * (1 - 1e-6), b = std::min(w * (1 + 1e-6), top);
    if ((f(a) > 0) != (f(b) > 0)) {
      out.push_back(FindRootBrent(f, a, b));
    } else if (std::abs(f(w)) < 1e-9) {
      out.push_back(w);
    }
  }
  return out;
}

// Sorts and removes frequencies within a relative 1e-9 of the previous one.
std::vector<double> Unique(std::vector<double> w) {
  std::sort(w.begin(), w.end());
  std::vector<double> out;
  for (double x : w)
    if (out.empty() || x > out.back() * (1 + 1e-9)) out.push_back(x);
  return out;
}

}  // namespace

DiskMargin DiskMarginFromAlpha(double alpha, double frequency_rad_per_s) {
  DiskMargin d;
  d.alpha = alpha;
  d.frequency_rad_per_s = frequency_rad_per_s;
  d.gain_lower = std::max(0.0, (1 - alpha / 2) / (1 + alpha / 2));
  if (alpha < 2.0) d.gain_upper = (1 + alpha / 2) / (1 - alpha / 2);
  d.phase_deg = 2.0 * std::atan(alpha / 2) * kDegPerRad;
  return d;
}

std::vector<double> MarginGrid(const FrequencyFunction& loop, const MarginOptions& options) {
  const auto [natural_lo, natural_hi] = loop.NaturalRange();
  const double lo = options.low_rad_per_s.value_or(natural_lo / 10.0);
  const double hi = options.high_rad_per_s.value_or(natural_hi);
  const std::vector<double> base = LogGrid(lo, hi, options.grid_points);
  std::vector<double> grid{base.front()};
  const bool gated = options.delay_points_min_gain > 0.0 && loop.delay_s > 0.0;
  auto below_gate = [&](double w) { return gated && std::abs(loop.Rational(w)) <= options.delay_points_min_gain; };
  bool previous_below = below_gate(base.front());
  for (std::size_t i = 1; i < base.size(); ++i) {
    const double span = base[i] - base[i - 1];
    const bool below = below_gate(base[i]);
    const bool skip = previous_below && below;
    previous_below = below;
    if (skip) {
      grid.push_back(base[i]);
      continue;
    }
    const int parts = std::max(1, static_cast<int>(std::ceil(span * loop.delay_s / options.max_phase_step_rad)));
    for (int p = 1; p < parts; ++p) grid.push_back(base[i - 1] + span * p / parts);
    grid.push_back(base[i]);
  }
  return grid;
}

Margins ComputeMargins(const FrequencyFunction& loop, const MarginOptions& options) {
  const std::vector<double> grid = MarginGrid(loop, options);
  Margins m;
  auto log_gain = [&](double w) { return std::log(std::abs(loop.Rational(w))); };
  auto imag = [&](double w) { return loop(w).imag(); };
  // L on the grid, evaluated once (as loop(w) computes it): the brackets and the peaks read it.
  std::vector<std::complex<double>> values(grid.size());
  std::vector<char> above_one(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::complex<double> rational = loop.Rational(grid[i]);
    above_one[i] = std::abs(rational) > 1.0;  // log|L| > 0
    values[i] = rational * std::polar(1.0, -grid[i] * loop.delay_s);
  }
  std::vector<double> gain_w, phase_w;
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double a = grid[i - 1], b = grid[i];
    if (above_one[i - 1] != above_one[i]) gain_w.push_back(FindRootBrent(log_gain, a, b));
    if ((values[i - 1].imag() > 0) != (values[i].imag() > 0)) phase_w.push_back(FindRootBrent(imag, a, b));
  }
  // The same crossings as roots of polynomials, wherever they lie: |L| = 1 for any loop, and
  // Im L = 0 when the delay is a whole number of samples (folded into den) or absent.
  const double top = grid.back();
  const bool discrete = loop.IsDiscrete();
  const int folded = discrete ? static_cast<int>(std::lround(loop.delay_s / loop.sample_time_s)) : 0;
  const Polynomial den = discrete ? loop.den * Polynomial::Monomial(1.0, folded) : loop.den;
  const int n = std::max(den.Degree(), loop.num.Degree());
  auto reflect = [&](const Polynomial& p) { return discrete ? p.Reciprocal(n) : Mirrored(p); };
  const Polynomial nr = reflect(loop.num), dr = reflect(den);
  if (options.crossover_roots)
    for (double w : BoundaryRoots(Difference(loop.num, nr, den, dr), loop, top, log_gain)) gain_w.push_back(w);
  if (options.crossover_roots && (discrete || loop.delay_s == 0.0))
    for (double w : BoundaryRoots(Difference(loop.num, dr, nr, den), loop, top, imag)) phase_w.push_back(w);
  for (double w : Unique(gain_w)) {
    const double pm = std::remainder(std::arg(loop(w)) * kDegPerRad + 180.0, 360.0);
    m.gain_crossovers.push_back({w, pm == -180.0 ? 180.0 : pm});
  }
  for (double w : Unique(phase_w))
    if (loop(w).real() < 0 && (!discrete || w < top * (1 - 1e-12))) m.phase_crossovers.push_back({w, 1.0 / std::abs(loop(w))});
  // On the Nyquist frequency of a discrete loop L is real: a crossover if it is negative there.
  if (loop.IsDiscrete() && std::abs(grid.back() - kPi / loop.sample_time_s) < 1e-12 * grid.back() &&
      loop(grid.back()).real() < 0) {
    m.phase_crossovers.push_back({grid.back(), 1.0 / std::abs(loop(grid.back()))});
  }
  if (!m.phase_crossovers.empty()) {
    const auto c = *std::min_element(m.phase_crossovers.begin(), m.phase_crossovers.end(),
                                     [](auto x, auto y) { return std::abs(std::log(x.value)) < std::abs(std::log(y.value)); });
    m.gain_margin = c.value;
    m.gain_margin_dB = 20.0 * std::log10(c.value);
    m.phase_crossover_rad_per_s = c.frequency_rad_per_s;
  }
  for (const auto& c : m.gain_crossovers) {
    if (!m.phase_margin_deg || c.value < *m.phase_margin_deg) {
      m.phase_margin_deg = c.value;
      m.gain_crossover_rad_per_s = c.frequency_rad_per_s;
    }
    const double dm = std::fmod(c.value + 360.0, 360.0) / kDegPerRad / c.frequency_rad_per_s;
    if (!m.delay_margin_s || dm < *m.delay_margin_s) m.delay_margin_s = dm;
  }
  if (m.delay_margin_s && loop.IsDiscrete()) m.delay_margin_samples = *m.delay_margin_s / loop.sample_time_s;
  if (!options.peaks) return m;
  auto peak = [&](auto&& of_l) {
    std::vector<double> on_grid(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) on_grid[i] = of_l(values[i]);
    return Peak([&](double w) { return of_l(loop(w)); }, grid, on_grid);
  };
  std::tie(m.ms_frequency_rad_per_s, m.ms) = peak([](std::complex<double> l) { return 1.0 / std::abs(1.0 + l); });
  std::tie(m.mt_frequency_rad_per_s, m.mt) = peak([](std::complex<double> l) { return std::abs(l / (1.0 + l)); });
  // S − 1/2 = (1 − L)/(2(1 + L)); its peak sets the symmetric disk margin.
  const auto [disk_w, disk_peak] =
      peak([](std::complex<double> l) { return std::abs((1.0 - l) / (2.0 * (1.0 + l))); });
  m.disk = DiskMarginFromAlpha(1.0 / disk_peak, disk_w);
  return m;
}

Margins ComputeMargins(const TransferFunction& loop, const MarginOptions& options) {
  return ComputeMargins(ToFrequencyFunction(loop), options);
}

Margins ComputeMargins(const DiscreteTransferFunction& loop, const MarginOptions& options) {
  return ComputeMargins(ToFrequencyFunction(loop), options);
}

}  // namespace dctsync::design
