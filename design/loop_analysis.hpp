#pragma once
// One-call analysis of a PID-family loop around a plant: open loop, k_max, margins, step, S/T.

#include <utility>
#include <variant>

#include "design/discrete_transfer_function.hpp"
#include "design/frequency_response.hpp"
#include "design/margins.hpp"
#include "design/pid.hpp"
#include "design/root_locus.hpp"
#include "design/step_response.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Settings of AnalyzeLoop.
struct LoopAnalysisOptions {
  int frequency_points = 200;  ///< log points of the reported responses (crossovers and peaks are added)
  MarginOptions margins;       ///< margin search (dense bracketing grid)
  StepOptions step;            ///< closed-loop step simulation
};

/// Everything `dctsync design` reports for one controller.
struct LoopAnalysis {
  PidController controller;
  std::variant<TransferFunction, DiscreteTransferFunction> controller_tf;
  std::variant<TransferFunction, DiscreteTransferFunction> open_loop;  ///< L = C·P (·z^{−cd})
  GainLimit gain_limit;             ///< k_max of K·C0·P with C0 = controller at K = 1
  bool closed_loop_stable = false;  ///< at the controller's own K
  Margins margins;                  ///< disk margin alpha = 0 when the closed loop is unstable
  StepResult step;
  FrequencyResponse open_loop_response;
  SensitivityResponses sensitivities;  ///< S and T on the same grid
};

/// Returns the log grid of the reported responses of loop `f` joined by its own frequencies
/// (every crossover and the peaks of |S|, |T| and the disk margin in `m`).
std::vector<double> ResponseGrid(const FrequencyFunction& f, const Margins& m, int points);
/// Returns the same grid for a loop whose natural range is already known (f.NaturalRange()).
std::vector<double> ResponseGrid(std::pair<double, double> natural_range, const Margins& m, int points);

/// Analyses the continuous loop C(s)·P(s) (plant input delay included); throws
/// std::invalid_argument for an invalid plant (ValidatePlant) or controller (Validate).
LoopAnalysis AnalyzeLoop(const TransferFunction& plant, const PidController& controller,
                         const LoopAnalysisOptions& options = {});
/// Analyses the discrete loop C(z)·P(z)·z^{−control_delay_samples} with the discrete PID of
/// eq. 4.10 at the plant's sample time; throws std::invalid_argument for an invalid plant,
/// controller or control_delay_samples < 0.
LoopAnalysis AnalyzeLoop(const DiscreteTransferFunction& plant, const PidController& controller,
                         int control_delay_samples, const LoopAnalysisOptions& options = {});

}  // namespace dctsync::design
