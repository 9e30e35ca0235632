#pragma once
// The discrete loop of a Smith predictor around a PID: u = C·(r − y − (M0 − M)·u), y = P·u.

#include "design/discrete_transfer_function.hpp"
#include "design/predictor_loop.hpp"

namespace dctsync::design {

/// Margins, k_max, stability and S/T of a Smith-predictor loop (all at one sample time):
/// `controller` is C/(1 + C·(M0 − M)), `gain_limit` and `closed_loop_poles` those of
/// 1 + K·C0·(P + M0 − M) = 0. The model's poles are not moved by the loop (they are not among
/// closed_loop_poles): an integrating model leaves a pole at z = 1, so a constant load
/// disturbance is not rejected (the Smith predictor's known limitation).
using SmithLoopAnalysis = PredictorLoopAnalysis;

/// Returns G_a + G_b with the delays folded in; throws like Difference.
DiscreteTransferFunction Sum(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b);
/// Returns G_a − G_b with the delays folded in; throws std::invalid_argument if either is
/// invalid or the sample times differ.
DiscreteTransferFunction Difference(const DiscreteTransferFunction& a, const DiscreteTransferFunction& b);

/// Analyses the discrete PID `pid` (eq. 4.10) with a Smith predictor whose model is `model`
/// (delay included) and `model_delay_free`, around the true loop `plant` (control delay
/// included); a delay mismatch is a `model` whose delay differs from the plant's. Throws
/// std::invalid_argument like Feedback and Validate(pid).
SmithLoopAnalysis AnalyzeSmithLoop(const DiscreteTransferFunction& plant, const DiscreteTransferFunction& model,
                                   const DiscreteTransferFunction& model_delay_free, const PidController& pid,
                                   const LoopAnalysisOptions& options = {});

}  // namespace dctsync::design
