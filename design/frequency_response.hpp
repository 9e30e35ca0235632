#pragma once
// Frequency responses (magnitude, dB, unwrapped phase) of models and of the sensitivity
// functions S = 1/(1 + L), T = L/(1 + L).

#include <complex>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/frequency_function.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// A response sampled on a frequency grid; phase_deg is unwrapped along the grid.
struct FrequencyResponse {
  std::vector<double> frequency_rad_per_s;
  std::vector<std::complex<double>> value;
  std::vector<double> magnitude;
  std::vector<double> magnitude_dB;
  std::vector<double> phase_deg;
};

/// The sensitivity S = 1/(1 + L) and complementary sensitivity T = L/(1 + L) of a loop.
struct SensitivityResponses {
  FrequencyResponse sensitivity;
  FrequencyResponse complementary;
};

/// Returns points logarithmically spaced from low to high rad/s inclusive; throws
/// std::invalid_argument unless 0 < low < high and points >= 2.
std::vector<double> LogGrid(double low_rad_per_s, double high_rad_per_s, int points);
/// Returns a log grid of the given size over the model's natural range (see NaturalRange).
std::vector<double> DefaultGrid(const FrequencyFunction& f, int points);
/// Returns the response of f on the grid; the delay's phase −ω·delay is added analytically.
FrequencyResponse ComputeFrequencyResponse(const FrequencyFunction& f, const std::vector<double>& grid_rad_per_s);
/// Returns the response of g on the grid (rad/s), delay included; throws like ValidateStructure.
FrequencyResponse ComputeFrequencyResponse(const TransferFunction& g, const std::vector<double>& grid_rad_per_s);
/// Returns the response of g on the grid (rad/s), delay included; throws like ValidateStructure.
FrequencyResponse ComputeFrequencyResponse(const DiscreteTransferFunction& g, const std::vector<double>& grid_rad_per_s);
/// Returns S and T of the unity-feedback loop with open loop f on the grid (rad/s).
SensitivityResponses ComputeSensitivities(const FrequencyFunction& loop, const std::vector<double>& grid_rad_per_s);
/// Returns S and T from the open loop's values on its grid (what the above computes, without evaluating it again).
SensitivityResponses ComputeSensitivities(const FrequencyResponse& open_loop);
/// Returns S and T from the open-loop values loop[i] = L(grid[i]) (sizes equal).
SensitivityResponses ComputeSensitivities(const std::vector<double>& grid_rad_per_s,
                                          const std::vector<std::complex<double>>& loop);

}  // namespace dctsync::design
