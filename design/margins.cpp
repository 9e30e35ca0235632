#include "design/margins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "design/frequency_response.hpp"
#include "design/scalar_solvers.hpp"

namespace dctsync::design {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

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

// lim sup over ω → ∞ of |S − 1/2| of a continuous loop: 1/2 when L(j∞) is 0 or infinite;
// |1 − ℓ|/(2|1 + ℓ|) for L(j∞) = ℓ without delay; (1 + |ℓ|)/(2|1 − |ℓ||) with a delay, whose
// phase ωτ sweeps every angle.
double DiskPeakAtInfinity(const FrequencyFunction& loop) {
  const Polynomial num = loop.num.Trimmed(), den = loop.den.Trimmed();
  if (num.Degree() != den.Degree()) return 0.5;
  const double l = num.Leading() / den.Leading();
  if (loop.delay_s == 0.0) return std::abs(1.0 - l) / (2.0 * std::abs(1.0 + l));
  return (1.0 + std::abs(l)) / (2.0 * std::abs(1.0 - std::abs(l)));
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

// Keeps the candidate frequencies in (0, top] where f (a real function of ω) changes sign within a
// relative 1e-6, refined there by Brent, or is already ~0.
std::vector<double> Refined(const std::vector<double>& candidates, double top, const std::function<double(double)>& f) {
  std::vector<double> out;
  for (double w : candidates) {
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

// The frequencies ω of the roots s = jω of q(s).
std::vector<double> ImaginaryAxisRoots(const Polynomial& q) {
  std::vector<double> out;
  if (q.Degree() < 1 || q.IsZero()) return out;
  for (const auto& r : q.Roots())
    if (std::abs(r.real()) <= 1e-6 * std::abs(r) && r.imag() > 0.0) out.push_back(r.imag());
  return out;
}

// Σ_i a_i·b_{i+k} and Σ_i |a_i·b_{i+k}| for the lags k = 0 … size(b) − 1.
struct Correlation {
  std::vector<double> value, size;
};
Correlation Correlate(const std::vector<double>& a, const std::vector<double>& b) {
  Correlation c{std::vector<double>(b.size(), 0.0), std::vector<double>(b.size(), 0.0)};
  for (std::size_t k = 0; k < b.size(); ++k)
    for (std::size_t i = 0; i < a.size() && i + k < b.size(); ++i) {
      c.value[k] += a[i] * b[i + k];
      c.size[k] += std::abs(a[i] * b[i + k]);
    }
  return c;
}

// The real roots x in [−1, 1] of Σ a_k·T_k(x) (`first_kind`) or Σ a_k·U_k(x) (Chebyshev polynomials of
// the first or second kind): the eigenvalues of the colleague matrix, which x·T_0 = T_1, x·U_0 = U_1/2
// and x·φ_k = (φ_{k+1} + φ_{k−1})/2 give, the top coefficients that cancelled to rounding
// (|a_k| <= 1e-12·size_k, the magnitudes that met in a_k) dropped first.
std::vector<double> ChebyshevRoots(std::vector<double> a, const std::vector<double>& size, bool first_kind) {
  while (a.size() > 1 && std::abs(a.back()) <= 1e-12 * size[a.size() - 1]) a.pop_back();
  std::vector<double> out;
  if (a.size() < 2) return out;
  const int m = static_cast<int>(a.size()) - 1;
  const double first_step = first_kind ? 1.0 : 0.5;  // x·φ_0 = first_step·φ_1
  Eigen::MatrixXd colleague = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k + 1 < m; ++k) {
    colleague(k, k + 1) = k == 0 ? first_step : 0.5;
    colleague(k + 1, k) = 0.5;
  }
  // x·φ_{m−1} = step·φ_m + ½·φ_{m−2}, with φ_m = −Σ_{j<m} (a_j/a_m)·φ_j at a root.
  const double step = m == 1 ? first_step : 0.5;
  for (int j = 0; j < m; ++j) colleague(m - 1, j) -= step * a[static_cast<std::size_t>(j)] / a.back();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(colleague, /*computeEigenvectors=*/false);
  for (const std::complex<double>& x : solver.eigenvalues())
    if (std::abs(x.imag()) <= 1e-6 && std::abs(x.real()) <= 1.0 + 1e-6) out.push_back(std::clamp(x.real(), -1.0, 1.0));
  return out;
}

// The frequencies in [0, π/T] where |N/D| = 1 (`gain`) or Im(N/D) = 0 on the unit circle z = e^{jωT},
// with θ = ωT: |N|² − |D|² = r_0 + 2·Σ r_k·cos kθ (r_k the lag-k autocorrelation of num less den's) and
// Im(N·D̄) = sin θ·Σ_{k≥1} (c_k − c_{−k})·U_{k−1}(cos θ) (c_k = Σ num_{i+k}·den_i), series of half the
// degree of the polynomials in z whose unit-circle roots they are (θ = 0 and π, the zeros of sin θ,
// are not crossovers here: ω > 0 is required and the Nyquist frequency is treated on its own).
std::vector<double> UnitCircleRoots(const Polynomial& num, const Polynomial& den, double sample_time_s, bool gain) {
  const std::vector<double>&a = num.Ascending(), &b = den.Ascending();
  std::vector<double> coefficients, size;
  bool first_kind = gain;
  if (gain) {
    const Correlation nn = Correlate(a, a), dd = Correlate(b, b);
    const std::size_t lags = std::max(nn.value.size(), dd.value.size());
    for (std::size_t k = 0; k < lags; ++k) {
      const double factor = k == 0 ? 1.0 : 2.0;
      const double v = (k < nn.value.size() ? nn.value[k] : 0.0) - (k < dd.value.size() ? dd.value[k] : 0.0);
      const double z = (k < nn.size.size() ? nn.size[k] : 0.0) + (k < dd.size.size() ? dd.size[k] : 0.0);
      coefficients.push_back(factor * v);
      size.push_back(factor * z);
    }
  } else {
    const Correlation ahead = Correlate(b, a), behind = Correlate(a, b);  // c_k and c_{−k}
    const std::size_t lags = std::max(ahead.value.size(), behind.value.size());
    for (std::size_t k = 1; k < lags; ++k) {
      coefficients.push_back((k < ahead.value.size() ? ahead.value[k] : 0.0) -
                             (k < behind.value.size() ? behind.value[k] : 0.0));
      size.push_back((k < ahead.size.size() ? ahead.size[k] : 0.0) + (k < behind.size.size() ? behind.size[k] : 0.0));
    }
  }
  std::vector<double> out;
  for (double x : ChebyshevRoots(std::move(coefficients), size, first_kind)) out.push_back(std::acos(x) / sample_time_s);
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
  return MarginGrid(loop, loop.NaturalRange(), options);
}

std::vector<double> MarginGrid(const FrequencyFunction& loop, std::pair<double, double> natural_range,
                               const MarginOptions& options) {
  const auto [natural_lo, natural_hi] = natural_range;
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

MarginGridSamples SampleOnMarginGrid(const FrequencyFunction& loop, const MarginOptions& options) {
  return SampleOnMarginGrid(loop, loop.NaturalRange(), options);
}

MarginGridSamples SampleOnMarginGrid(const FrequencyFunction& loop, std::pair<double, double> natural_range,
                                     const MarginOptions& options) {
  MarginGridSamples s{MarginGrid(loop, natural_range, options), {}, {}};
  const std::vector<double>& grid = s.frequency_rad_per_s;
  s.value.resize(grid.size());
  s.gain_above_one.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::complex<double> rational = loop.Rational(grid[i]);
    s.gain_above_one[i] = std::norm(rational) > 1.0;  // log|L| > 0 (|L|² > 1: no hypot)
    s.value[i] = rational * std::polar(1.0, -grid[i] * loop.delay_s);
  }
  return s;
}

Margins ComputeMargins(const FrequencyFunction& loop, const MarginOptions& options) {
  return ComputeMargins(loop, SampleOnMarginGrid(loop, options), options);
}

Margins ComputeMargins(const FrequencyFunction& loop, const MarginGridSamples& samples, const MarginOptions& options) {
  const std::vector<double>& grid = samples.frequency_rad_per_s;
  const std::vector<std::complex<double>>& values = samples.value;
  const std::vector<char>& above_one = samples.gain_above_one;
  Margins m;
  auto log_gain = [&](double w) { return std::log(std::abs(loop.Rational(w))); };
  auto imag = [&](double w) { return loop(w).imag(); };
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
  if (options.crossover_roots && discrete) {
    for (double w : Refined(UnitCircleRoots(loop.num, den, loop.sample_time_s, true), top, log_gain)) gain_w.push_back(w);
    for (double w : Refined(UnitCircleRoots(loop.num, den, loop.sample_time_s, false), top, imag)) phase_w.push_back(w);
  } else if (options.crossover_roots) {
    const Polynomial nr = Mirrored(loop.num), dr = Mirrored(den);
    for (double w : Refined(ImaginaryAxisRoots(Difference(loop.num, nr, den, dr)), top, log_gain)) gain_w.push_back(w);
    if (loop.delay_s == 0.0)
      for (double w : Refined(ImaginaryAxisRoots(Difference(loop.num, dr, nr, den)), top, imag)) phase_w.push_back(w);
  }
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
    if (!m.phase_margin_deg || std::abs(c.value) < std::abs(*m.phase_margin_deg)) {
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
  // S − 1/2 = (1 − L)/(2(1 + L)); its supremum, the limit ω → ∞ of a continuous loop included,
  // sets the symmetric disk margin.
  auto [disk_w, disk_peak] = peak([](std::complex<double> l) { return std::abs((1.0 - l) / (2.0 * (1.0 + l))); });
  if (!discrete) {
    const double at_infinity = DiskPeakAtInfinity(loop);
    if (at_infinity > disk_peak) std::tie(disk_w, disk_peak) = std::pair{kInfinity, at_infinity};
  }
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
