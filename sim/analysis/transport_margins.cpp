#include "sim/analysis/transport_margins.hpp"

#include "design/margins.hpp"
#include "design/pid.hpp"
#include "design/root_locus.hpp"
#include "design/stability.hpp"
#include "sim/model/transport_model.hpp"

namespace dctsync::sim {

std::vector<StateLoopMargins> TransportLoopMargins(const PlantParams& plant, const ControllerParams& controller,
                                                   const TransportMarginOptions& options) {
  return TransportLoopMargins(TransportLoopPlant(plant, controller.sample_time_s, controller.control_delay_samples),
                              controller, options);
}

std::vector<StateLoopMargins> TransportLoopMargins(const design::DiscreteTransferFunction& loop_plant,
                                                   const ControllerParams& controller,
                                                   const TransportMarginOptions& options) {
  const double ts = controller.sample_time_s;
  // Gain, phase and delay margins only: no Ms, Mt or disk margin.
  design::MarginOptions crossovers;
  crossovers.peaks = false;
  const std::pair<const char*, const StatePid*> states[] = {{"before_sync", &controller.transport.before_sync},
                                                            {"after_sync", &controller.transport.after_sync},
                                                            {"engaging", &controller.transport.engaging},
                                                            {"disengaging", &controller.transport.disengaging}};
  std::vector<StateLoopMargins> out;
  for (const auto& [name, pid] : states) {
    StateLoopMargins m{name, pid->K_N_per_m, pid->Ki_per_s, pid->Kd_s, false, std::nullopt, std::nullopt,
                       std::nullopt, std::nullopt};
    if (options.gain_limits)
      m.k_max = design::LargestStableGain(design::Series(design::DiscretePid({1.0, pid->Ki_per_s, pid->Kd_s}, ts),
                                                         loop_plant)).k_max;
    if (pid->K_N_per_m > 0.0) {
      const auto open_loop =
          design::Series(design::DiscretePid({pid->K_N_per_m, pid->Ki_per_s, pid->Kd_s}, ts), loop_plant);
      m.stable = design::IsClosedLoopStable(open_loop);
      const auto margins = design::ComputeMargins(open_loop, crossovers);
      m.gain_margin_dB = margins.gain_margin_dB;
      m.phase_margin_deg = margins.phase_margin_deg;
      m.delay_margin_s = margins.delay_margin_s;
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace dctsync::sim
