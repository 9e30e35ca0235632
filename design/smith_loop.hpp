#pragma once
// The discrete loop of a Smith predictor around a PID: u = C·(r − y − (M0 − M)·u), y = P·u.

#include "design/discrete_transfer_function.hpp"
#include "design/margins.hpp"
#include "design/pid.hpp"
#include "design/root_locus.hpp"

namespace dctsync::design {

/// Margins, k_max and stability of a Smith-predictor loop (all at one sample time).
struct SmithLoopAnalysis {
  DiscreteTransferFunction controller;  ///< C/(1 + C·(M0 − M)): what the plant input sees
  DiscreteTransferFunction open_loop;   ///< that controller times P (broken at the plant input)
  /// k_max of K: the characteristic equation 1 + K·C0·(P + M0 − M) = 0, C0 the PID at K = 1.
  GainLimit gain_limit;
  /// At the controller's own K, from the characteristic equation above (0 < K < k_max). The
  /// model's poles are not moved by the loop: an integrating model leaves a pole at z = 1, so
  /// a constant load disturbance is not rejected (the Smith predictor's known limitation).
  bool closed_loop_stable = false;
  Margins margins;                  ///< of open_loop
};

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
                                   const MarginOptions& options = {});

}  // namespace dctsync::design
