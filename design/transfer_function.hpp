#pragma once
// Continuous-time SISO transfer function num(s)/den(s)·e^{-s·input_delay_s}.

#include <complex>

#include "design/polynomial.hpp"

namespace dctsync::design {

/// G(s) = num(s)/den(s)·e^{-s·input_delay_s}; polynomials in s, descending powers.
struct TransferFunction {
  Polynomial num;
  Polynomial den;
  double input_delay_s = 0.0;
};

/// Checks the structure every transfer function needs (finite coefficients, non-empty num and
/// den, nonzero leading den coefficient, finite delay >= 0); throws std::invalid_argument
/// naming the field (num/den/input_delay_s), the value and the rule.
void ValidateStructure(const TransferFunction& g);
/// Checks a user plant: ValidateStructure plus degree(den) >= 1 and proper (degree(num) <=
/// degree(den)); throws std::invalid_argument naming the field, the value and the rule.
void ValidatePlant(const TransferFunction& g);

/// Evaluates G at a complex point s, including the delay factor e^{-s·input_delay_s}.
std::complex<double> Evaluate(const TransferFunction& g, std::complex<double> s);
/// Evaluates G(jω) at frequency_rad_per_s, including the delay.
std::complex<double> EvaluateAtFrequency(const TransferFunction& g, double frequency_rad_per_s);
/// Returns the series connection a·b (delays add); throws std::invalid_argument if either
/// fails ValidateStructure.
TransferFunction Series(const TransferFunction& a, const TransferFunction& b);
/// Returns the negative-feedback closed loop forward/(1 + forward·feedback); throws
/// std::invalid_argument if a delay is present (the result would not be rational).
TransferFunction Feedback(const TransferFunction& forward, const TransferFunction& feedback);
/// Returns the steady-state gain G(0) (±infinity for a pole at the origin, NaN for 0/0).
double DcGain(const TransferFunction& g);

}  // namespace dctsync::design
