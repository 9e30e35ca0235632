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

// Returns the argument of the peak of f over the grid, refined between the neighbours.
std::pair<double, double> Peak(const std::function<double(double)>& f, const std::vector<double>& grid) {
  std::size_t best = 0;
  std::vector<double> v(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    v[i] = f(grid[i]);
    if (v[i] > v[best]) best = i;
  }
  if (best == 0 || best + 1 == grid.size()) return {grid[best], v[best]};
  const double w = MaximizeGolden(f, grid[best - 1], grid[best + 1]);
  return f(w) > v[best] ? std::pair{w, f(w)} : std::pair{grid[best], v[best]};
}

}  // namespace

std::vector<double> MarginGrid(const FrequencyFunction& loop, const MarginOptions& options) {
  const auto [natural_lo, natural_hi] = loop.NaturalRange();
  const double lo = options.low_rad_per_s.value_or(natural_lo / 10.0);
  const double hi = options.high_rad_per_s.value_or(natural_hi);
  const std::vector<double> base = LogGrid(lo, hi, options.grid_points);
  std::vector<double> grid{base.front()};
  for (std::size_t i = 1; i < base.size(); ++i) {
    const double span = base[i] - base[i - 1];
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
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double a = grid[i - 1], b = grid[i];
    if ((log_gain(a) > 0) != (log_gain(b) > 0)) {
      const double w = FindRootBrent(log_gain, a, b);
      const double pm = std::remainder(std::arg(loop(w)) * kDegPerRad + 180.0, 360.0);
      m.gain_crossovers.push_back({w, pm == -180.0 ? 180.0 : pm});
    }
    if ((imag(a) > 0) != (imag(b) > 0)) {
      const double w = FindRootBrent(imag, a, b);
      if (loop(w).real() < 0) m.phase_crossovers.push_back({w, 1.0 / std::abs(loop(w))});
    }
  }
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
  std::tie(m.ms_frequency_rad_per_s, m.ms) = Peak([&](double w) { return 1.0 / std::abs(1.0 + loop(w)); }, grid);
  std::tie(m.mt_frequency_rad_per_s, m.mt) = Peak([&](double w) { return std::abs(loop(w) / (1.0 + loop(w))); }, grid);
  return m;
}

Margins ComputeMargins(const TransferFunction& loop, const MarginOptions& options) {
  return ComputeMargins(ToFrequencyFunction(loop), options);
}

Margins ComputeMargins(const DiscreteTransferFunction& loop, const MarginOptions& options) {
  return ComputeMargins(ToFrequencyFunction(loop), options);
}

}  // namespace dctsync::design
