#pragma once
// Discrete-time SISO transfer function num(z)/den(z)·z^{-delay_samples}.

#include <complex>

#include "design/polynomial.hpp"

namespace dctsync::design {

/// G(z) = num(z)/den(z)·z^{-delay_samples}; polynomials in z, descending powers.
struct DiscreteTransferFunction {
  Polynomial num;
  Polynomial den;
  double sample_time_s = 0.0;
  int delay_samples = 0;  ///< extra pure delay z^{-delay_samples}, >= 0
};

/// Checks the structure every discrete transfer function needs (finite non-empty num/den,
/// nonzero leading den coefficient, sample_time_s > 0, delay_samples >= 0); throws
/// std::invalid_argument naming the field (num/den/sample_time_s/delay_samples), the value and
/// the rule.
void ValidateStructure(const DiscreteTransferFunction& g);
/// Checks a user plant: ValidateStructure plus degree(den) >= 1 and proper (degree(num) <=
/// degree(den)); throws std::invalid_argument naming the field, the value and the rule.
void ValidatePlant(const DiscreteTransferFunction& g);

/// Evaluates G at a complex point z, including the factor z^{-delay_samples}.
std::complex<double> Evaluate(const DiscreteTransferFunction& g, std::complex<double> z);
/// Evaluates G(e^{jωT}) at frequency_rad_per_s, including the delay.
std::complex<double> EvaluateAtFrequency(const DiscreteTransferFunction& g, double frequency_rad_per_s);
/// Returns the same system with the delay folded into the denominator (den·z^d, delay 0).
DiscreteTransferFunction FoldDelay(const DiscreteTransferFunction& g);
/// Returns the series connection a·b (delays add); throws std::invalid_argument if either is
/// invalid or the sample times differ.
DiscreteTransferFunction Series(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b);
/// Returns the negative-feedback closed loop forward/(1 + forward·feedback) with delays folded
/// in; throws std::invalid_argument if either is invalid or the sample times differ.
DiscreteTransferFunction Feedback(const DiscreteTransferFunction& forward,
                                  const DiscreteTransferFunction& feedback);
/// Returns the steady-state gain G(1) (±infinity for a pole at z = 1, NaN for 0/0).
double DcGain(const DiscreteTransferFunction& g);
/// Returns the pure delay z^{-delay_samples} at sample_time_s; throws std::invalid_argument
/// for sample_time_s <= 0 or delay_samples < 0.
DiscreteTransferFunction PureDelay(int delay_samples, double sample_time_s);

}  // namespace dctsync::design
