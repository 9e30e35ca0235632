#include "sim/control/manual_sync_controller.hpp"

#include "sim/model/force_lag.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim {

ManualSyncSettings MakeManualSyncSettings(const ControllerParams& controller, const PlantParams& nominal) {
  const SyncControllerParams& p = controller.sync;
  ManualSyncSettings s;
  s.f_0_N = p.f_0_N;
  s.f_ss_N = p.f_ss_N;
  s.f_max_positive_N = p.f_max_N;
  // controller_params.hpp: the negative side uses f_max·A_2/A_1 (line 2 acts on the smaller area).
  s.f_max_negative_N = p.f_max_N * nominal.hydraulics.area_2_m2 / nominal.hydraulics.area_1_m2;
  s.f_end_N = p.f_end_N;
  s.k_s_lo_N_per_s = p.k_s_lo_N_per_s;
  s.k_s_hi_N_per_s = p.k_s_hi_N_per_s;
  s.omega_end_rad_per_s = p.omega_end_rad_per_s;
  s.sample_time_s = controller.sample_time_s;
  // 4.3.2: T_d = T_ad + T_cd + the force dynamics (the thesis' 10 ms, or the model's lag).
  s.delay_s = p.force_dynamics_delay_s
                  ? nominal.hydraulics.delay_s + controller.control_delay_samples * controller.sample_time_s +
                        *p.force_dynamics_delay_s
                  : IdentifiedForceDelay(nominal, controller);
  const SynchronizerParams& syn = nominal.synchronizer;
  const double sin_theta = std::sin(syn.cone_half_angle_deg * M_PI / 180.0);
  s.shaft_gain_rad_per_s2_per_N = syn.cone_mean_radius_m * syn.friction_surfaces * syn.cone_friction /
                                  (nominal.shafts.input_inertia_kg_m2 * sin_theta);
  return s;
}

ManualSyncController::ManualSyncController(const ManualSyncSettings& settings) : s_(settings) {}

double ManualSyncController::Step(const ManualSyncInputs& in) {
  // Names follow appendix B.
  const double f_0 = s_.f_0_N, f_ss = s_.f_ss_N, f_end = s_.f_end_N;
  const double k_sLo = s_.k_s_lo_N_per_s, k_sHi = s_.k_s_hi_N_per_s;
  const double Omega_end = s_.omega_end_rad_per_s, T_sample = s_.sample_time_s, T_d = s_.delay_s;
  const double w_i = in.input_speed_rad_per_s, RotSpeedReference = in.rot_speed_reference_rad_per_s;

  if (in.first_sample) {
    dec_start_ = false;
    counter_ = 0;  // CounterReset
    f_turn_ = 0.0;
    f_req_old_ = std::max(f_0, in.start_force_N);
  }
  bool& DecStart = dec_start_;
  double& F_turn = f_turn_;
  const double F_reqOld = f_req_old_;

  // There are different maximum actuator forces for the positive and negative side.
  const double f_max = in.direction > 0 ? s_.f_max_positive_N : s_.f_max_negative_N;

  const double slip = w_i - RotSpeedReference;
  const double sgn_ws = slip > 0 ? 1.0 : -1.0;

  double tempT = T_d;
  double A_minus = 0.0;
  const double T_clock = counter_ * T_sample;

  // Interval between f_end and f_ss, on its way down.
  if (F_reqOld < f_ss && DecStart) {
    const double Ftemp = std::min(F_turn, f_ss);
    if (tempT < (Ftemp - F_reqOld) / k_sLo) {
      A_minus = tempT * (tempT * k_sLo / 2 + F_reqOld);
      tempT = 0;
    } else {
      A_minus = (Ftemp * Ftemp - F_reqOld * F_reqOld) / (2 * k_sLo);
      tempT = tempT - (Ftemp - F_reqOld) / k_sLo;
    }
  }
  // Interval between f_ss and f_max, on its way down.
  if ((F_turn > f_ss) && (F_reqOld < f_max) && (tempT > 0) && DecStart) {
    const double Ftemp = std::min(F_turn, f_max);
    const double lo = std::max(F_reqOld, f_ss);
    if (tempT < (Ftemp - lo) / k_sHi) {
      A_minus = A_minus + tempT * (tempT * k_sHi / 2 + lo);
      tempT = 0;
    } else {
      A_minus = A_minus + (Ftemp * Ftemp - lo * lo) / (2 * k_sHi);
      tempT = tempT - (Ftemp - lo) / k_sHi;
    }
  }
  // Held at f_max.
  if ((tempT > 0) && ((F_turn == f_max && DecStart) || F_reqOld == f_max)) {
    if (T_clock >= tempT) {
      A_minus = A_minus + f_max * tempT;
      tempT = 0;
    } else {
      A_minus = A_minus + f_max * T_clock;
      tempT = tempT - T_clock;
    }
  }
  // Ramp up between f_ss and f_max (or its top part).
  if ((tempT > 0) && ((F_turn >= f_ss && DecStart) || F_reqOld > f_ss)) {
    const double Ftemp = DecStart ? std::min(F_turn, f_max) : F_reqOld;
    if (tempT < (Ftemp - f_ss) / k_sHi) {
      A_minus = A_minus + tempT * (Ftemp - k_sHi * tempT / 2);
      tempT = 0;
    } else {
      A_minus = A_minus + (Ftemp * Ftemp - f_ss * f_ss) / (2 * k_sHi);
      tempT = tempT - (Ftemp - f_ss) / k_sHi;
    }
  }
  // Ramp up from the first sample (assumed f_0) to f_ss.
  if (tempT > 0) {
    const double Ftemp = DecStart ? std::min(F_turn, f_ss) : std::min(F_reqOld, f_ss);
    if (tempT < (Ftemp - f_0) / k_sLo) {
      A_minus = A_minus + tempT * (Ftemp - k_sLo * tempT / 2);
    } else {
      A_minus = A_minus + (Ftemp * Ftemp - f_0 * f_0) / (2 * k_sLo);
    }
  }

  // Integrated force from now until the force has reached f_end.
  double A_plus;
  if (F_reqOld > f_ss)
    A_plus = (F_reqOld * F_reqOld - f_ss * f_ss) / (2 * k_sHi) + (f_ss * f_ss - f_end * f_end) / (2 * k_sLo);
  else
    A_plus = (F_reqOld * F_reqOld - f_end * f_end) / (2 * k_sLo);

  const double ForceArea = A_minus + A_plus;  // erratum 6: A_a + A_b
  const double Constant = sgn_ws * s_.shaft_gain_rad_per_s2_per_N;
  const double OmegaSearched = w_i - Constant * ForceArea;
  const double As = (f_ss * f_ss - f_end * f_end) / (2 * k_sLo);

  double F_req;
  double Area_desired = 0.0;
  if ((OmegaSearched <= RotSpeedReference + Omega_end && slip > 0) ||
      (OmegaSearched >= RotSpeedReference - Omega_end && slip < 0)) {
    if (!DecStart) F_turn = F_reqOld;  // the value the decrease turns from
    DecStart = true;
    Area_desired = std::abs((RotSpeedReference + sgn_ws * Omega_end - w_i) / (-Constant));
    if ((Area_desired - A_minus) >= As) {
      F_req = std::min(std::sqrt(std::abs((Area_desired - A_minus - As) * 2 * k_sHi + f_ss * f_ss)), F_reqOld);
    } else {
      F_req = std::min(std::max(std::sqrt(std::abs((Area_desired - A_minus) * 2 * k_sLo + f_end * f_end)), f_end),
                       F_reqOld);
    }
  } else if (DecStart) {
    F_req = F_reqOld;
  } else {
    // Ramp up the force request.
    if (F_reqOld >= f_ss)
      F_req = std::min(T_sample * k_sHi + F_reqOld, f_max);
    else
      F_req = T_sample * k_sLo + F_reqOld;
  }

  // The counter of samples at f_max is enabled while the request is f_max.
  if (F_req >= f_max) ++counter_;

  diag_.a_minus_N_s = A_minus;
  diag_.a_plus_N_s = A_plus;
  diag_.omega_searched_rad_per_s = OmegaSearched;
  diag_.area_desired_N_s = Area_desired;
  diag_.decrease_started = DecStart;
  diag_.turning_force_N = F_turn;
  diag_.counter = counter_;
  f_req_old_ = F_req;
  return F_req;
}

}  // namespace dctsync::sim
