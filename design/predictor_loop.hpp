#pragma once
// The discrete loop of a PID acting on a linear prediction of the plant output (issue 15):
// u = C·(r − p), p = H_y·y + H_u·u, y = P·u — a Smith predictor (H_y = 1, H_u = M0 − M) or an
// observer-based predictor such as a steady-state Kalman filter.

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "design/discrete_transfer_function.hpp"
#include "design/loop_analysis.hpp"

namespace dctsync::design {

/// A linear predictor with two inputs, the measured plant output y and the plant input u:
///   ξ[k+1] = A·ξ[k] + B_output·y[k] + B_input·u[k],   p[k] = C·ξ[k] + D_output·y[k] + D_input·u[k].
struct LinearPredictor {
  Eigen::MatrixXd A;
  Eigen::VectorXd B_output;
  Eigen::VectorXd B_input;
  Eigen::RowVectorXd C;
  double D_output = 0.0;
  double D_input = 0.0;
  double sample_time_s = 0.0;
};

/// The loop of a PID on a prediction, broken at the plant input (where the delay is).
struct PredictorLoopAnalysis {
  DiscreteTransferFunction controller;  ///< C·H_y/(1 + C·H_u): from −y to the plant input
  DiscreteTransferFunction open_loop;   ///< that controller times P
  /// k_max of K in the characteristic equation 1 + K·C0·(H_u + H_y·P) = 0, C0 the PID at K = 1.
  GainLimit gain_limit;
  /// Roots of that characteristic equation at the controller's own K.
  std::vector<std::complex<double>> closed_loop_poles;
  bool closed_loop_stable = false;  ///< every closed_loop_poles entry strictly inside the unit circle
  Margins margins;                  ///< of open_loop
  SensitivityResponses sensitivities;  ///< S = 1/(1 + open_loop), T = open_loop/(1 + open_loop)
};

/// The predictor's two transfer functions over one denominator det(zI − A).
struct PredictorTransferFunctions {
  DiscreteTransferFunction from_output;  ///< H_y
  DiscreteTransferFunction from_input;   ///< H_u (the same den as H_y)
};

/// Returns H_y and H_u of `predictor`; throws std::invalid_argument for inconsistent sizes, a
/// non-finite entry or sample_time_s <= 0.
PredictorTransferFunctions ToTransferFunctions(const LinearPredictor& predictor);

/// Analyses the discrete PID `pid` (eq. 4.10) acting on the prediction of `predictor` around
/// `plant` (every delay of the loop included); throws std::invalid_argument like Validate(pid),
/// ValidatePlant and ToTransferFunctions, or if the sample times differ.
PredictorLoopAnalysis AnalyzePredictorLoop(const DiscreteTransferFunction& plant, const LinearPredictor& predictor,
                                           const PidController& pid, const LoopAnalysisOptions& options = {});

/// Fills margins and S/T of `loop` from its open_loop on the grid AnalyzeLoop uses (shared by
/// the Smith and the observer loops).
void AddMarginsAndSensitivities(PredictorLoopAnalysis& loop, const LoopAnalysisOptions& options);

}  // namespace dctsync::design
