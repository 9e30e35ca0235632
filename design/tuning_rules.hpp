#pragma once
// PID tuning rules for the integrating-plus-delay model b/s·e^{−sL} and the ultimate cycle.

#include <optional>

#include "design/discrete_transfer_function.hpp"
#include "design/pid.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// G(s) ≈ b/s·e^{−s·L_s} (thesis eq. 4.9): b is the step-response slope per unit input.
struct IntegratingModel {
  double b = 0.0;
  double L_s = 0.0;
};

/// The model extracted from a transfer function, with the lag information beside it.
struct IntegratingFit {
  IntegratingModel model;          ///< b = lim s·G(s), L = the delays
  double residence_time_s = 0.0;   ///< average residence time −G1'(0)/G1(0) of G1 = s·G/b (no delay)
  double apparent_lag_s = 0.0;     ///< L + residence time: the delay of the fitted asymptote
};

/// Tuning-rule result in standard form K(1 + 1/(Ti s) + Td s); Ki = 1/Ti, Kd = Td.
struct PidSetting {
  double K = 0.0;
  double Ti_s = 0.0;
  double Td_s = 0.0;
};

/// Ultimate gain and period of P control (the loop at its stability limit).
struct UltimateCycle {
  double Ku = 0.0;
  double Tu_s = 0.0;
};

/// Returns the parallel-form controller K(1 + Ki/s + Kd s) with Ki = 1/Ti (thesis erratum 1:
/// table 4.5 lists Ti = 2L, the controller uses Ki = 1/Ti) and Kd = Td.
PidController ToController(const PidSetting& setting);
/// Fits b/s·e^{−sL} to g: b = lim_{s→0} s·G(s), L = g.input_delay_s + extra_delay_s (e.g. the
/// control delay); throws std::invalid_argument unless g has exactly one pole at the origin
/// and a nonzero num(0), or if extra_delay_s < 0.
IntegratingFit FitIntegratingModel(const TransferFunction& g, double extra_delay_s = 0.0);
/// Ziegler–Nichols step-response rule (Ziegler & Nichols 1942, Trans. ASME 64:759–768;
/// Åström & Hägglund 2006, "Advanced PID Control"; thesis table 4.5): K = 1.2/(bL), Ti = 2L, Td = L/2. Throws unless b, L > 0.
PidSetting ZieglerNicholsStep(const IntegratingModel& m);
/// Ziegler–Nichols ultimate-cycle rule (Ziegler & Nichols 1942): K = 0.6 Ku, Ti = Tu/2,
/// Td = Tu/8. Throws unless Ku, Tu > 0.
PidSetting ZieglerNicholsUltimate(const UltimateCycle& u);
/// AMIGO PID rule for integrating processes (Åström & Hägglund 2006, "Advanced PID Control",
/// ch. 7, AMIGO step-response rules, integrating-process case): K = 0.45/(bL), Ti = 8L, Td = 0.5L. Throws
/// unless b, L > 0.
PidSetting AmigoIntegrating(const IntegratingModel& m);
/// SIMC rule (Skogestad 2003, J. Process Control 13:291–309, table 1) for k'/s·e^{−θs}:
/// Kc = 1/(k'(τc + θ)), τI = 4(τc + θ) (PI, Td = 0), with the recommended τc = θ by default.
/// With lag_s = τ2 > 0 (model k'/(s(τ2 s + 1))e^{−θs}) the series PID τD = τ2 is returned
/// converted to this parallel form: K = Kc(1 + τD/τI), Ti = τI + τD, Td = τIτD/(τI + τD).
/// Throws unless b, L > 0, lag_s >= 0 and tau_c_s > 0.
PidSetting SimcIntegrating(const IntegratingModel& m, double lag_s = 0.0, std::optional<double> tau_c_s = std::nullopt);
/// Returns the exact ultimate cycle of P control on the continuous plant (k_max machinery;
/// Tu = 2π/ω at the crossing); nullopt when the P loop has no finite limit, is unstable for
/// small gains or loses stability through s = 0.
std::optional<UltimateCycle> FindUltimateCycle(const TransferFunction& plant);
/// Returns the exact ultimate cycle of P control on the discrete plant; nullopt as above.
std::optional<UltimateCycle> FindUltimateCycle(const DiscreteTransferFunction& plant);

}  // namespace dctsync::design
