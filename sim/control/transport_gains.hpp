#pragma once
// Transport PID gains from the integrating model G_t ≈ b/s·e^{-sL} (eq. 4.9, table 4.5).
//
// Used by the control software, the `design` command and scenarios that change the sample time
// (section 5.3: "the PID parameters are recalculated ... using equation 4.9 and table 4.5").

#include "sim/params/controller_params.hpp"
#include "sim/model/transport_model.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// PID gains of eq. 4.8/4.10: u = K (e + K_i ∫e + K_d de/dt).
struct PidGains {
  double K_N_per_m = 0.0;
  double Ki_per_s = 0.0;
  double Kd_s = 0.0;
};

/// Returns b and L of eq. 4.9 for the nominal plant and the controller's T_s and T_cd.
IntegratingApproximation TransportIntegratingModel(const PlantParams& nominal, const ControllerParams& controller);

/// Returns the Ziegler–Nichols step-response gains of table 4.5 with erratum 1:
/// K̃ = 1.2/(bL), K_i = 1/T_i = 1/(2L), K_d = T_d = L/2. Throws std::invalid_argument if b or L <= 0.
PidGains ZieglerNicholsStepGains(const IntegratingApproximation& model);

/// Returns the gains of one state: gain_factor·K̃, 1/(2L), L/2 when `derive`, else the state's own.
PidGains StateGains(const StatePid& state, const IntegratingApproximation& model, bool derive);

/// Returns `controller` with K_N_per_m, Ki_per_s, Kd_s of every transport state filled in from the
/// model when transport.derive_from_model is true (unchanged otherwise).
ControllerParams WithDerivedTransportGains(const ControllerParams& controller, const PlantParams& nominal);

}  // namespace dctsync::sim
