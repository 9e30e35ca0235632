#include "sim/control/transport_gains.hpp"

#include <stdexcept>

namespace dctsync::sim {

IntegratingModel TransportIntegratingModel(const PlantParams& nominal, double sample_time_s,
                                           int control_delay_samples) {
  IntegratingModel m;
  // Eq. 4.9 / 3.5: the low-frequency slope of G_t is 1/(μ_a,vf + μ_s,df) (viscous frictions of
  // fork and sleeve in series with a stiff coupling).
  const double viscous = nominal.fork.viscous_friction_N_s_per_m + nominal.sleeve.dynamic_friction_N_s_per_m;
  m.b_m_per_N_s = viscous > 0.0 ? 1.0 / viscous : 0.0;
  m.L_s = nominal.hydraulics.delay_s + control_delay_samples * sample_time_s;
  return m;
}

PidGains ZieglerNicholsStepGains(const IntegratingModel& model) {
  if (!(model.b_m_per_N_s > 0.0) || !(model.L_s > 0.0))
    throw std::invalid_argument("Ziegler-Nichols rule needs b > 0 and L > 0");
  PidGains g;
  g.K_N_per_m = 1.2 / (model.b_m_per_N_s * model.L_s);
  // Erratum 1: table 4.5's "K_i" column is T_i = 2L; the controller uses K_i = 1/T_i.
  g.Ki_per_s = 1.0 / (2.0 * model.L_s);
  g.Kd_s = model.L_s / 2.0;
  return g;
}

PidGains StateGains(const StatePid& state, const IntegratingModel& model, bool derive) {
  if (!derive) return {state.K_N_per_m, state.Ki_per_s, state.Kd_s};
  PidGains g = ZieglerNicholsStepGains(model);
  g.K_N_per_m *= state.gain_factor;
  return g;
}

ControllerParams WithDerivedTransportGains(const ControllerParams& controller, const PlantParams& nominal) {
  ControllerParams out = controller;
  if (!controller.transport.derive_from_model) return out;
  const IntegratingModel model =
      TransportIntegratingModel(nominal, controller.sample_time_s, controller.control_delay_samples);
  for (StatePid* s : {&out.transport.before_sync, &out.transport.after_sync, &out.transport.engaging,
                      &out.transport.disengaging}) {
    const PidGains g = StateGains(*s, model, true);
    s->K_N_per_m = g.K_N_per_m;
    s->Ki_per_s = g.Ki_per_s;
    s->Kd_s = g.Kd_s;
  }
  return out;
}

}  // namespace dctsync::sim
