#pragma once
// The lag from a valve pressure request to the synchronization force (appendix B's T_d term that
// the thesis sets to 10 ms for its plant), from the linear model of chapters 2–3.

#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Returns the mean lag in s of the synchronization force behind the valve request with the sleeve
/// blocked: the first moment of the linear response, a_h + μ_a,vf/k_fs (valve lag 1/(a_h s + 1),
/// then the fork on the coupling against the held sleeve, (c_fs s + k_fs)/(m_f s² + (μ_a,vf + c_fs) s + k_fs)).
double PressureToSyncForceLag(const PlantParams& plant);

/// Returns T_d = T_ad + T_cd + the pressure-to-force lag of `plant`, in s: how long a requested
/// force takes, on average, to act on the rings (the area A_- of appendix B integrates over it).
double IdentifiedForceDelay(const PlantParams& plant, const ControllerParams& controller);

}  // namespace dctsync::sim
