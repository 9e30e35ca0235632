#pragma once
// One view of continuous and discrete models for frequency-domain algorithms:
// L(ω) = num(x)/den(x)·e^{−jω·delay_s} with x = jω (continuous) or x = e^{jωT} (discrete).

#include <complex>
#include <utility>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/polynomial.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Frequency-domain view of a model; sample_time_s = 0 means continuous.
struct FrequencyFunction {
  Polynomial num;
  Polynomial den;
  double delay_s = 0.0;
  double sample_time_s = 0.0;

  /// Returns the rational part num/den at frequency_rad_per_s (without the delay).
  std::complex<double> Rational(double frequency_rad_per_s) const;
  /// Returns the full response including the delay at frequency_rad_per_s.
  std::complex<double> operator()(double frequency_rad_per_s) const;
  /// Returns true for a discrete model.
  bool IsDiscrete() const { return sample_time_s > 0.0; }
  /// Returns a frequency range [low, high] in rad/s covering the model's dynamics: two decades
  /// beyond its pole/zero/delay frequencies, capped at π/T for discrete models.
  std::pair<double, double> NaturalRange() const;
  /// Returns NaturalRange() from the roots of num and den given (DynamicsRoots of each, joined).
  std::pair<double, double> NaturalRangeOf(const std::vector<std::complex<double>>& roots) const;
};

/// Largest delay phase ω·delay_s over the analysed band of a continuous loop: every algorithm
/// on a delayed loop (margins, k_max, stabilizing regions) samples this phase finely, so its
/// cost grows with it; 10⁴ rad is 10⁵ margin-grid points.
inline constexpr double kMaxDelayPhaseSpan_rad = 1.0e4;

/// Returns delay_s times the top of NaturalRange() for a continuous model, 0 for a discrete one.
double DelayPhaseSpan_rad(const FrequencyFunction& f);

/// Returns the roots NaturalRange considers of p: p.Roots(), or none when p is constant after trimming.
std::vector<std::complex<double>> DynamicsRoots(const Polynomial& p);

/// Returns the frequency view of g (validated; throws like ValidateStructure).
FrequencyFunction ToFrequencyFunction(const TransferFunction& g);
/// Returns the frequency view of g with delay_s = delay_samples·T (throws like ValidateStructure).
FrequencyFunction ToFrequencyFunction(const DiscreteTransferFunction& g);

}  // namespace dctsync::design
