#include "design/frequency_function.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dctsync::design {

std::complex<double> FrequencyFunction::Rational(double frequency_rad_per_s) const {
  const std::complex<double> x = IsDiscrete() ? std::polar(1.0, frequency_rad_per_s * sample_time_s)
                                              : std::complex<double>(0.0, frequency_rad_per_s);
  return num(x) / den(x);
}

std::complex<double> FrequencyFunction::operator()(double frequency_rad_per_s) const {
  return Rational(frequency_rad_per_s) * std::polar(1.0, -frequency_rad_per_s * delay_s);
}

std::vector<std::complex<double>> DynamicsRoots(const Polynomial& p) {
  if (p.Trimmed().Degree() < 1) return {};
  return p.Roots();
}

std::pair<double, double> FrequencyFunction::NaturalRange() const {
  std::vector<std::complex<double>> roots = DynamicsRoots(num);
  const std::vector<std::complex<double>> poles = DynamicsRoots(den);
  roots.insert(roots.end(), poles.begin(), poles.end());
  return NaturalRangeOf(roots);
}

std::pair<double, double> FrequencyFunction::NaturalRangeOf(const std::vector<std::complex<double>>& roots) const {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  auto consider = [&](double w) {
    if (w > 0.0 && std::isfinite(w)) { lo = std::min(lo, w); hi = std::max(hi, w); }
  };
  for (const auto& r : roots) consider(IsDiscrete() ? std::abs(std::log(r)) / sample_time_s : std::abs(r));
  if (delay_s > 0.0) consider(1.0 / delay_s);
  if (hi == 0.0) { lo = 1.0; hi = 1.0; }
  lo *= 1e-2;
  hi *= 1e2;
  if (IsDiscrete()) {
    hi = std::numbers::pi / sample_time_s;
    lo = std::min(lo, hi * 1e-4);
  }
  return {lo, hi};
}

double DelayPhaseSpan_rad(const FrequencyFunction& f) {
  return f.IsDiscrete() || f.delay_s == 0.0 ? 0.0 : f.delay_s * f.NaturalRange().second;
}

FrequencyFunction ToFrequencyFunction(const TransferFunction& g) {
  ValidateStructure(g);
  return {g.num, g.den, g.input_delay_s, 0.0};
}

FrequencyFunction ToFrequencyFunction(const DiscreteTransferFunction& g) {
  ValidateStructure(g);
  return {g.num, g.den, g.delay_samples * g.sample_time_s, g.sample_time_s};
}

}  // namespace dctsync::design
