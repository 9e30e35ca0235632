#include "sim/control/transport_gains.hpp"

#include "design/tuning_rules.hpp"

namespace dctsync::sim {

IntegratingApproximation TransportIntegratingModel(const PlantParams& nominal, const ControllerParams& controller) {
  return ApproximateTransport(nominal, controller.control_delay_samples * controller.sample_time_s);
}

PidGains ZieglerNicholsStepGains(const IntegratingApproximation& model) {
  const design::PidController pid =
      design::ToController(design::ZieglerNicholsStep({model.b_m_per_N_s, model.L_s}));
  return {pid.K, pid.Ki_per_s, pid.Kd_s};
}

PidGains StateGains(const StatePid& state, const IntegratingApproximation& model, bool derive) {
  if (!derive) return {state.K_N_per_m, state.Ki_per_s, state.Kd_s};
  PidGains g = ZieglerNicholsStepGains(model);
  g.K_N_per_m *= state.gain_factor;
  return g;
}

ControllerParams WithDerivedTransportGains(const ControllerParams& controller, const PlantParams& nominal) {
  ControllerParams out = controller;
  if (!controller.transport.derive_from_model) return out;
  const IntegratingApproximation model = TransportIntegratingModel(nominal, controller);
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
