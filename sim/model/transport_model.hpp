#pragma once
// The linear transport model G_t(s) of chapter 3 and its integrating approximation (eq. 4.9).

#include "design/discrete_transfer_function.hpp"
#include "design/transfer_function.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Returns G_t(s) = β(s) e^{−T_ad s} / ((a_h s + 1) A_t(s)) of eq. 3.5, requested force (N) to
/// fork position (m), with A_t = αβ − γ² (appendix A.4): α = m_f s² + (μ_a,vf + c_fs) s + k_fs,
/// β = m_s s² + (c_fs + μ_s,df) s + k_fs, γ = c_fs s + k_fs.
design::TransferFunction TransportModel(const PlantParams& plant);

/// Returns the loop plant of the transport PID: the ZOH discretisation of G_t(s) at `sample_time_s`
/// followed by `control_delay_samples` samples of control delay; computed once per distinct
/// G_t(s), sample time and delay (every state's loop, every evaluation of a tuning share it).
design::DiscreteTransferFunction TransportLoopPlant(const PlantParams& plant, double sample_time_s,
                                                   int control_delay_samples);

/// The integrating approximation G_t ≈ b/s·e^{−sL} of eq. 4.9.
struct IntegratingApproximation {
  double b_m_per_N_s = 0.0;  // slope of the step response: lim s→0 s·G_t(s) = 1/(μ_a,vf + μ_s,df)
  double L_s = 0.0;          // total delay from control software to pressure, T_ad + T_cd
};

/// Returns b and L of eq. 4.9 for the plant with `control_delay_s` = T_cd.
IntegratingApproximation ApproximateTransport(const PlantParams& plant, double control_delay_s);

}  // namespace dctsync::sim
