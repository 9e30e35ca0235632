#pragma once
// Stability margins of every transport state's loop (states ±1, ±3, ±4, 10): the discrete PID of
// eq. 4.10 with the state's gains on the ZOH model of G_t(s) with the control delay.

#include <optional>
#include <string>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Margins of one state's loop; missing margins are nullopt (e.g. K = 0 has no crossover).
struct StateLoopMargins {
  std::string state;  // "before_sync", "after_sync", "engaging", "disengaging"
  double K_N_per_m = 0.0, Ki_per_s = 0.0, Kd_s = 0.0;
  bool stable = false;
  std::optional<double> gain_margin_dB;
  std::optional<double> phase_margin_deg;
  std::optional<double> delay_margin_s;
  std::optional<double> k_max;  // largest stable K (zeros fixed); only with TransportMarginOptions::gain_limits
  TransportFeedback feedback = TransportFeedback::kMeasured;  // the loop analysed: the PID on y1 or on a prediction
};

/// What TransportLoopMargins computes beyond gain, phase and delay margins.
struct TransportMarginOptions {
  bool gain_limits = false;  // also k_max per state (the exact root search of design::LargestStableGain)
  // The plant the Smith and Kalman predictors believe (the controller's nominal plant) when it
  // differs from the analysed `plant` (a sweep's true plant); null: `plant` itself.
  const PlantParams* predictor_model = nullptr;
};

/// Returns the loop margins of each transport state with its integral part enabled (the
/// controller's gains as resolved in `controller`, on the nominal `plant`). A state whose
/// feedback is smith or kalman is analysed with that predictor in the loop, broken at the plant
/// input (design/smith_loop.hpp, design/predictor_loop.hpp).
std::vector<StateLoopMargins> TransportLoopMargins(const PlantParams& plant, const ControllerParams& controller,
                                                   const TransportMarginOptions& options = {});

}  // namespace dctsync::sim
