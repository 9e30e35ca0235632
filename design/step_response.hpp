#pragma once
// Step responses of closed loops (unity negative feedback) and open-loop plants, and step
// information (overshoot, 10–90 % rise time, settling time, final value).

#include <optional>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Settings of the step simulations; zeros select automatic values.
struct StepOptions {
  double duration_s = 0.0;        ///< 0: 8 dominant closed-loop time constants + the delay
  int max_samples = 20000;        ///< cap on simulated samples (the step grows for continuous loops)
  double settling_band = 0.02;    ///< settling band, fraction of the final value
  double continuous_step_s = 0.0; ///< 0: 1/20 of the fastest model time scale (delay, poles, zeros)
};

/// What the step information means.
enum class StepStatus {
  kSettled,     ///< stable, inside the settling band before the end of the simulation
  kNotSettled,  ///< stable but still outside the band at the end (info partly missing)
  kUnstable,    ///< closed loop unstable: no step information
  kUnbounded,   ///< open-loop plant with a pole at the origin or outside: no final value
};

/// A sampled step response.
struct StepResponse {
  std::vector<double> time_s;
  std::vector<double> output;
};

/// Step information; fields that do not apply are nullopt.
struct StepInfo {
  StepStatus status = StepStatus::kUnstable;
  std::optional<double> final_value;      ///< exact steady state (DC gain), not the last sample
  std::optional<double> overshoot_pct;    ///< (peak − final)/|final|·100, >= 0
  std::optional<double> rise_time_s;      ///< 10 % to 90 % of the final value, interpolated
  std::optional<double> settling_time_s;  ///< last exit from the band, interpolated
  std::optional<double> peak_value;
  std::optional<double> peak_time_s;
};

/// A response with its information.
struct StepResult {
  StepResponse response;
  StepInfo info;
};

/// Returns the unit-step response of the closed loop L/(1 + L) (difference equation in state
/// space) and its information; throws like ValidateStructure.
StepResult ClosedLoopStep(const DiscreteTransferFunction& loop, const StepOptions& options = {});
/// Returns the unit-step response of the closed loop around a continuous L: without delay the
/// rational closed loop is sampled exactly; with a delay L is ZOH-sampled exactly (fractional
/// delay included) at a fine step h and the loop closed on the samples, which is accurate to
/// O(h) (the error signal is held over h). Stability is decided exactly (argument principle).
/// Throws like ValidateStructure and for an improper loop.
StepResult ClosedLoopStep(const TransferFunction& loop, const StepOptions& options = {});
/// Returns the open-loop unit-step response of a discrete plant; integrating or unstable
/// plants give status kUnbounded (response still returned over options.duration_s or 50 samples).
StepResult OpenLoopStep(const DiscreteTransferFunction& plant, const StepOptions& options = {});
/// Returns the open-loop unit-step response of a continuous plant (exact at the samples);
/// integrating or unstable plants give status kUnbounded.
StepResult OpenLoopStep(const TransferFunction& plant, const StepOptions& options = {});
/// Computes overshoot, rise and settling time of a response towards final_value (band is a
/// fraction of |final_value|); status kSettled or kNotSettled.
StepInfo ComputeStepInfo(const StepResponse& response, double final_value, double settling_band);

}  // namespace dctsync::design
