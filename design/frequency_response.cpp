#include "design/frequency_response.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace dctsync::design {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Fills magnitude, dB and phase; the delay phase −ω·delay_s is added after unwrapping.
FrequencyResponse Assemble(const std::vector<double>& grid, std::vector<std::complex<double>> rational,
                           double delay_s) {
  FrequencyResponse r;
  r.frequency_rad_per_s = grid;
  const std::size_t n = grid.size();
  r.value.resize(n);
  r.magnitude.resize(n);
  r.magnitude_dB.resize(n);
  r.phase_deg.resize(n);
  double previous = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double phase = std::arg(rational[i]);
    if (i > 0) phase += 2 * std::numbers::pi * std::round((previous - phase) / (2 * std::numbers::pi));
    previous = phase;
    // Without a delay the phasor is polar(1, −0) = (1, −0) for every ω: no sincos needed.
    r.value[i] = rational[i] * (delay_s == 0.0 ? std::complex<double>(1.0, -0.0) : std::polar(1.0, -grid[i] * delay_s));
    r.magnitude[i] = std::abs(rational[i]);
    r.magnitude_dB[i] = 20.0 * std::log10(r.magnitude[i]);
    r.phase_deg[i] = (phase - grid[i] * delay_s) * kDegPerRad;
  }
  return r;
}

}  // namespace

std::vector<double> LogGrid(double low_rad_per_s, double high_rad_per_s, int points) {
  if (!(low_rad_per_s > 0.0) || !(high_rad_per_s > low_rad_per_s) || points < 2) {
    std::ostringstream m;
    m << "frequency grid [" << low_rad_per_s << ", " << high_rad_per_s << "] rad/s with " << points
      << " points; need 0 < low < high and points >= 2";
    throw std::invalid_argument(m.str());
  }
  std::vector<double> g(static_cast<std::size_t>(points));
  const double step = std::log(high_rad_per_s / low_rad_per_s) / (points - 1);
  for (int i = 0; i < points; ++i) g[static_cast<std::size_t>(i)] = low_rad_per_s * std::exp(step * i);
  g.back() = high_rad_per_s;
  return g;
}

std::vector<double> DefaultGrid(const FrequencyFunction& f, int points) {
  const auto [lo, hi] = f.NaturalRange();
  return LogGrid(lo, hi, points);
}

FrequencyResponse ComputeFrequencyResponse(const FrequencyFunction& f, const std::vector<double>& grid) {
  std::vector<std::complex<double>> rational(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) rational[i] = f.Rational(grid[i]);
  return Assemble(grid, std::move(rational), f.delay_s);
}

FrequencyResponse ComputeFrequencyResponse(const TransferFunction& g, const std::vector<double>& grid) {
  return ComputeFrequencyResponse(ToFrequencyFunction(g), grid);
}

FrequencyResponse ComputeFrequencyResponse(const DiscreteTransferFunction& g, const std::vector<double>& grid) {
  return ComputeFrequencyResponse(ToFrequencyFunction(g), grid);
}

SensitivityResponses ComputeSensitivities(const FrequencyFunction& loop, const std::vector<double>& grid) {
  std::vector<std::complex<double>> l(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) l[i] = loop(grid[i]);
  return ComputeSensitivities(grid, l);
}

SensitivityResponses ComputeSensitivities(const FrequencyResponse& open_loop) {
  return ComputeSensitivities(open_loop.frequency_rad_per_s, open_loop.value);
}

SensitivityResponses ComputeSensitivities(const std::vector<double>& grid, const std::vector<std::complex<double>>& loop) {
  std::vector<std::complex<double>> s(grid.size()), t(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    s[i] = 1.0 / (1.0 + loop[i]);
    t[i] = loop[i] / (1.0 + loop[i]);
  }
  return {Assemble(grid, std::move(s), 0.0), Assemble(grid, std::move(t), 0.0)};
}

}  // namespace dctsync::design
