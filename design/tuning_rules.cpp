#include "design/tuning_rules.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "design/root_locus.hpp"

namespace dctsync::design {

namespace {

void RequirePositive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream m;
    m << field << " = " << value << "; must be finite and > 0";
    throw std::invalid_argument(m.str());
  }
}

void Validate(const IntegratingModel& m) {
  RequirePositive("integrating_model.b", m.b);
  RequirePositive("integrating_model.L_s", m.L_s);
}

std::optional<UltimateCycle> FromLimit(const GainLimit& g) {
  if (g.status != GainLimitStatus::kLimited || !g.crossing_frequency_rad_per_s ||
      !(*g.crossing_frequency_rad_per_s > 0.0) || !std::isfinite(*g.crossing_frequency_rad_per_s)) {
    return std::nullopt;
  }
  return UltimateCycle{*g.k_max, 2 * std::numbers::pi / *g.crossing_frequency_rad_per_s};
}

}  // namespace

PidController ToController(const PidSetting& s) {
  return {s.K, std::isfinite(s.Ti_s) && s.Ti_s > 0.0 ? 1.0 / s.Ti_s : 0.0, s.Td_s};
}

IntegratingFit FitIntegratingModel(const TransferFunction& g, double extra_delay_s) {
  ValidatePlant(g);
  if (!std::isfinite(extra_delay_s) || extra_delay_s < 0.0) {
    std::ostringstream m;
    m << "extra_delay_s = " << extra_delay_s << " s; must be finite and >= 0";
    throw std::invalid_argument(m.str());
  }
  const int origin_poles = g.den.RootMultiplicityAtZero();
  if (origin_poles != 1 || g.num(0.0) == 0.0) {
    std::ostringstream m;
    m << "den has " << origin_poles << " pole(s) at s = 0 and num(0) = " << g.num(0.0)
      << "; an integrating model needs exactly one pole at the origin and num(0) != 0";
    throw std::invalid_argument(m.str());
  }
  // den = s·den1: den1(0) = den'(0), den1'(0) = den''(0)/2.
  const Polynomial d1 = g.den.Derivative();
  const double den1_0 = d1(0.0), den1_d = d1.Derivative()(0.0) / 2.0;
  IntegratingFit fit;
  fit.model = {g.num(0.0) / den1_0, g.input_delay_s + extra_delay_s};
  // G1 = num/den1 normalised: T_ar = −G1'(0)/G1(0) = den1'(0)/den1(0) − num'(0)/num(0).
  fit.residence_time_s = den1_d / den1_0 - g.num.Derivative()(0.0) / g.num(0.0);
  fit.apparent_lag_s = fit.model.L_s + fit.residence_time_s;
  return fit;
}

PidSetting ZieglerNicholsStep(const IntegratingModel& m) {
  Validate(m);
  return {1.2 / (m.b * m.L_s), 2.0 * m.L_s, 0.5 * m.L_s};
}

PidSetting ZieglerNicholsUltimate(const UltimateCycle& u) {
  RequirePositive("Ku", u.Ku);
  RequirePositive("Tu_s", u.Tu_s);
  return {0.6 * u.Ku, 0.5 * u.Tu_s, 0.125 * u.Tu_s};
}

PidSetting AmigoIntegrating(const IntegratingModel& m) {
  Validate(m);
  return {0.45 / (m.b * m.L_s), 8.0 * m.L_s, 0.5 * m.L_s};
}

PidSetting SimcIntegrating(const IntegratingModel& m, double lag_s, std::optional<double> tau_c_s) {
  Validate(m);
  if (!std::isfinite(lag_s) || lag_s < 0.0) {
    std::ostringstream msg;
    msg << "lag_s = " << lag_s << " s; must be finite and >= 0";
    throw std::invalid_argument(msg.str());
  }
  const double tau_c = tau_c_s.value_or(m.L_s);
  RequirePositive("tau_c_s", tau_c);
  const double kc = 1.0 / (m.b * (tau_c + m.L_s));
  const double ti = 4.0 * (tau_c + m.L_s);
  const double td = lag_s;
  return {kc * (1.0 + td / ti), ti + td, ti * td / (ti + td)};
}

std::optional<UltimateCycle> FindUltimateCycle(const TransferFunction& plant) {
  ValidatePlant(plant);
  return FromLimit(LargestStableGain(plant));
}

std::optional<UltimateCycle> FindUltimateCycle(const DiscreteTransferFunction& plant) {
  ValidatePlant(plant);
  return FromLimit(LargestStableGain(plant));
}

}  // namespace dctsync::design
