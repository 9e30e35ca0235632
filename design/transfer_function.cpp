#include "design/transfer_function.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "design/model_checks.hpp"

namespace dctsync::design {

void ValidateStructure(const TransferFunction& g) {
  detail::CheckRationalStructure(g.num, g.den);
  if (!std::isfinite(g.input_delay_s) || g.input_delay_s < 0.0) {
    std::ostringstream m;
    m << "input_delay_s = " << g.input_delay_s << " s; must be finite and >= 0";
    throw std::invalid_argument(m.str());
  }
}

void ValidatePlant(const TransferFunction& g) {
  ValidateStructure(g);
  detail::CheckPlantDegrees(g.num, g.den);
}

std::complex<double> Evaluate(const TransferFunction& g, std::complex<double> s) {
  const std::complex<double> delay = g.input_delay_s == 0.0 ? 1.0 : std::exp(-s * g.input_delay_s);
  return g.num(s) / g.den(s) * delay;
}

std::complex<double> EvaluateAtFrequency(const TransferFunction& g, double frequency_rad_per_s) {
  return Evaluate(g, {0.0, frequency_rad_per_s});
}

TransferFunction Series(const TransferFunction& a, const TransferFunction& b) {
  ValidateStructure(a);
  ValidateStructure(b);
  return {a.num * b.num, a.den * b.den, a.input_delay_s + b.input_delay_s};
}

TransferFunction Feedback(const TransferFunction& forward, const TransferFunction& feedback) {
  ValidateStructure(forward);
  ValidateStructure(feedback);
  if (forward.input_delay_s != 0.0 || feedback.input_delay_s != 0.0) {
    std::ostringstream m;
    m << "input_delay_s = " << forward.input_delay_s << " s (forward) and "
      << feedback.input_delay_s << " s (feedback); Feedback needs 0 (a delayed loop is not rational)";
    throw std::invalid_argument(m.str());
  }
  return {forward.num * feedback.den,
          forward.den * feedback.den + forward.num * feedback.num, 0.0};
}

double DcGain(const TransferFunction& g) { return g.num(0.0) / g.den(0.0); }

}  // namespace dctsync::design
