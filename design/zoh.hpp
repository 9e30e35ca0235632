#pragma once
// Zero-order-hold discretisation of a continuous transfer function with an input delay of any
// length (integer and fractional part handled exactly).

#include "design/discrete_transfer_function.hpp"
#include "design/sampled_state_space.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// The transition and input matrices of one held-input interval of length t.
struct HoldIntegral {
  Eigen::MatrixXd transition;  ///< e^{A t}
  Eigen::MatrixXd input;       ///< ∫_0^t e^{A s} ds · B (one column per input)
};

/// Returns e^{At} and ∫_0^t e^{As}ds·B from one augmented matrix exponential (singular A such as
/// integrators is fine); A is n×n, B n×m, t >= 0 in the units of A's inverse.
HoldIntegral IntegrateHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double t);

/// Returns the exact ZOH sampled model of g at sample_time_s: the delay τ = d·T + θ
/// (0 <= θ < T) gives delay_samples = d and, for θ > 0, Gamma0 = ∫_0^{T−θ} e^{As}ds·B,
/// Gamma1 = e^{A(T−θ)}∫_0^θ e^{As}ds·B (integrals from augmented matrix exponentials, so
/// singular A such as integrators is fine); throws std::invalid_argument for an invalid or
/// improper g or sample_time_s <= 0.
SampledStateSpace Sample(const TransferFunction& g, double sample_time_s);
/// Returns the ZOH equivalent of g at sample_time_s as num/den in z with integer delay_samples
/// (modified z-transform for the fractional delay); throws like Sample.
DiscreteTransferFunction Discretize(const TransferFunction& g, double sample_time_s);

}  // namespace dctsync::design
