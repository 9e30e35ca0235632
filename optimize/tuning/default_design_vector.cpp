#include "optimize/tuning/default_design_vector.hpp"

#include <algorithm>
#include <cmath>

#include "optimize/tuning/case_score.hpp"

namespace dctsync::optimize {

const std::vector<std::string>& TransportStatePaths() {
  static const std::vector<std::string> paths = {"controller.transport.before_sync", "controller.transport.after_sync",
                                                 "controller.transport.engaging", "controller.transport.disengaging"};
  return paths;
}

double ReachableSyncForceLimit_N(const config::Config& config) {
  const auto& h = config.plant.hydraulics;
  const double back = config.controller.state_machine.back_pressure_Pa;
  const double positive = h.area_1_m2 * h.max_pressure_Pa - h.area_2_m2 * back;
  // The negative side requests f_max·A_2/A_1 from line 2 (controller_params.hpp).
  const double negative = (h.area_2_m2 * h.max_pressure_Pa - h.area_1_m2 * back) * h.area_1_m2 / h.area_2_m2;
  return std::min(positive, negative);
}

std::vector<DesignVariable> DefaultDesignVariables(const config::Config& base) {
  std::vector<DesignVariable> out;
  const sim::StatePid* pids[] = {&base.controller.transport.before_sync, &base.controller.transport.after_sync,
                                 &base.controller.transport.engaging, &base.controller.transport.disengaging};
  double largest_K = 0.0;
  for (const sim::StatePid* pid : pids) largest_K = std::max(largest_K, pid->K_N_per_m);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string& group = TransportStatePaths()[i];
    const sim::StatePid& pid = *pids[i];
    // K up to 3× the largest seed (0.3·K̃) reaches past the largest stable gain (≈2.8×, table 4.5)
    // in every state — the engaging state's soft 0.05·K̃ seed included, so that it can hold the
    // sleeve against the detent's push: the margin constraints, not the bounds, keep the loops
    // stable. K_d = 0 is allowed, and K_i = 0 (a PD) except in Disengaging: that state ends when
    // the fork has settled within settle_band of neutral, and the detent compensation's table may
    // be off by half (the uncertainty set), ≈15 N at the groove. The P part alone leaves that
    // ≈1.3 mm from neutral at the seed gain, outside the 0.5 mm band; the integral removes it at a
    // rate ≈K_i (e ∝ exp(−K_i t)), so at a quarter of the seed's 52 1/s in ln(1.3/0.5)/13 ≈ 75 ms.
    // Tuned to 6 1/s, it took ≈165 ms and the next gear missed its 0.5 s in 4 held-out draws.
    const bool disengaging = i == 3;
    out.push_back({group + ".K_N_per_m", 0.1 * pid.K_N_per_m, 3.0 * largest_K});
    out.push_back({group + ".Ki_per_s", disengaging ? 0.25 * pid.Ki_per_s : 0.0, 4.0 * pid.Ki_per_s});
    out.push_back({group + ".Kd_s", 0.0, 3.0 * pid.Kd_s});
  }
  const auto& s = base.controller.sync;
  const double split_0_ss = std::max(0.5 * (s.f_0_N + s.f_ss_N), s.f_end_N);
  const double split_ss_max = 0.5 * (s.f_ss_N + s.f_max_N);
  const double split_k = std::sqrt(s.k_s_lo_N_per_s * s.k_s_hi_N_per_s);
  out.push_back({"controller.sync.f_0_N", s.f_0_N / 3.0, split_0_ss});
  out.push_back({"controller.sync.f_ss_N", split_0_ss, split_ss_max});
  out.push_back({"controller.sync.f_max_N", split_ss_max, std::max(ReachableSyncForceLimit_N(base), s.f_max_N)});
  out.push_back({"controller.sync.f_end_N", s.f_end_N / 3.0, split_0_ss});
  out.push_back({"controller.sync.k_s_lo_N_per_s", s.k_s_lo_N_per_s / 4.0, split_k});
  out.push_back({"controller.sync.k_s_hi_N_per_s", split_k, 5.0 * s.k_s_hi_N_per_s});
  out.push_back({"controller.sync.omega_end_rad_per_s", 0.0, std::max(6.0 * s.omega_end_rad_per_s, 30.0)});
  // With the Kalman predictor as feedback its noise model is tuned too, within a decade of the
  // defaults either way (they set how far the filter trusts the model over the sensor).
  if (base.controller.transport.Uses(sim::TransportFeedback::kKalman)) {
    const sim::KalmanParams& k = base.controller.transport.kalman;
    out.push_back({"controller.transport.kalman.position_noise_m", k.position_noise_m / 10.0, 10.0 * k.position_noise_m});
    out.push_back({"controller.transport.kalman.force_noise_N", k.force_noise_N / 10.0, 10.0 * k.force_noise_N});
    out.push_back({"controller.transport.kalman.bias_rate_N_per_sqrt_s", k.bias_rate_N_per_sqrt_s / 10.0,
                   10.0 * k.bias_rate_N_per_sqrt_s});
  }
  // What decides the motion after the blocker releases: the sleeve has to reach the dog
  // teeth fast and soon, before the drag regrows the slip, or the chamfers throw it back
  // (sim/plant/dogging.hpp). The engaging reference ramp, from half the thesis' 0.1 mm/ms up to the
  // thesis' end-stop speed (fig. 5.1, 0.4 m/s): a reference faster than the speed the sleeve may hit
  // the end stop with has no use. The wait before the integral part of ±3 and ±4 enters, from none
  // (the integral acts from the state's first sample) to twice the thesis' 50 ms (or the base's,
  // if longer). Where ±3 hands over to ±4 once the sleeve passed l_dogg,start without settling,
  // anywhere in the dogging zone: beyond l_dogg,end the gear is engaged and the handover would
  // never come.
  const auto& sm = base.controller.state_machine;
  out.push_back({"controller.state_machine.ramp_rate_m_per_s", 0.5 * sm.ramp_rate_m_per_s,
                 std::max(sm.ramp_rate_m_per_s, ScoreReferences::kEndStopSpeed_m_per_s)});
  for (const std::size_t i : {std::size_t{1}, std::size_t{2}})  // ±3, ±4
    out.push_back({TransportStatePaths()[i] + ".integral_delay_s", 0.0, std::max(2.0 * pids[i]->integral_delay_s, 0.1)});
  const double zone_m = base.plant.sleeve.dogging_end_m - sm.dogging_start_m;
  out.push_back({"controller.state_machine.engage_transition_offset_m", 0.0,
                 std::max(zone_m, sm.engage_transition_offset_m)});
  return out;
}

}  // namespace dctsync::optimize
