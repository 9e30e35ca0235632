#include "design/discrete_transfer_function.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "design/model_checks.hpp"

namespace dctsync::design {

namespace {

void CheckSameSampleTime(double a_s, double b_s) {
  if (a_s != b_s) {
    std::ostringstream m;
    m << "sample_time_s = " << a_s << " s and " << b_s << " s; connected systems must share the sample time";
    throw std::invalid_argument(m.str());
  }
}

}  // namespace

void ValidateStructure(const DiscreteTransferFunction& g) {
  detail::CheckRationalStructure(g.num, g.den);
  if (!std::isfinite(g.sample_time_s) || g.sample_time_s <= 0.0) {
    std::ostringstream m;
    m << "sample_time_s = " << g.sample_time_s << " s; must be finite and > 0";
    throw std::invalid_argument(m.str());
  }
  if (g.delay_samples < 0) {
    throw std::invalid_argument("delay_samples = " + std::to_string(g.delay_samples) + "; must be >= 0");
  }
}

void ValidatePlant(const DiscreteTransferFunction& g) {
  ValidateStructure(g);
  detail::CheckPlantDegrees(g.num, g.den);
}

std::complex<double> Evaluate(const DiscreteTransferFunction& g, std::complex<double> z) {
  return g.num(z) / g.den(z) * std::pow(z, -g.delay_samples);
}

std::complex<double> EvaluateAtFrequency(const DiscreteTransferFunction& g, double frequency_rad_per_s) {
  const double theta = frequency_rad_per_s * g.sample_time_s;
  return g.num(std::polar(1.0, theta)) / g.den(std::polar(1.0, theta)) *
         std::polar(1.0, -theta * g.delay_samples);
}

DiscreteTransferFunction FoldDelay(const DiscreteTransferFunction& g) {
  return {g.num, g.den * Polynomial::Monomial(1.0, g.delay_samples), g.sample_time_s, 0};
}

DiscreteTransferFunction Series(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b) {
  ValidateStructure(a);
  ValidateStructure(b);
  CheckSameSampleTime(a.sample_time_s, b.sample_time_s);
  return {a.num * b.num, a.den * b.den, a.sample_time_s, a.delay_samples + b.delay_samples};
}

DiscreteTransferFunction Feedback(const DiscreteTransferFunction& forward,
                                  const DiscreteTransferFunction& feedback) {
  ValidateStructure(forward);
  ValidateStructure(feedback);
  CheckSameSampleTime(forward.sample_time_s, feedback.sample_time_s);
  const DiscreteTransferFunction f = FoldDelay(forward);
  const DiscreteTransferFunction h = FoldDelay(feedback);
  return {f.num * h.den, f.den * h.den + f.num * h.num, f.sample_time_s, 0};
}

double DcGain(const DiscreteTransferFunction& g) { return g.num(1.0) / g.den(1.0); }

DiscreteTransferFunction PureDelay(int delay_samples, double sample_time_s) {
  DiscreteTransferFunction g{{1.0}, {1.0}, sample_time_s, delay_samples};
  ValidateStructure(g);
  return g;
}

}  // namespace dctsync::design
