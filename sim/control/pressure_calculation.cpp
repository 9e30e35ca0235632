#include "sim/control/pressure_calculation.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim {

PressureSettings MakePressureSettings(const PlantParams& nominal, bool drag_compensation) {
  PressureSettings s;
  s.area_1_m2 = nominal.hydraulics.area_1_m2;
  s.area_2_m2 = nominal.hydraulics.area_2_m2;
  s.max_pressure_Pa = nominal.hydraulics.max_pressure_Pa;
  const SynchronizerParams& syn = nominal.synchronizer;
  s.force_per_torque_per_m = std::sin(syn.cone_half_angle_deg * M_PI / 180.0) /
                             (syn.cone_mean_radius_m * syn.cone_friction * syn.friction_surfaces);
  s.drag_compensation = drag_compensation;
  return s;
}

double DragCompensation(const PressureSettings& s, ControlState state, double u, double drag, double slip) {
  if (!s.drag_compensation) return 0.0;
  const double sgn = slip > 0 ? 1.0 : -1.0;
  if (state == ControlState::kSyncPositive) return std::min(-s.force_per_torque_per_m / sgn * drag, u);
  if (state == ControlState::kSyncNegative) return std::max(s.force_per_torque_per_m / sgn * drag, u);
  return 0.0;
}

namespace {

struct LineRequest {
  double p1 = 0.0, p2 = 0.0;
  int active = 0;
  double active_unclamped = 0.0;
};

// Eq. 4.17 with the preferred line, switching to the other when the request would go below zero.
LineRequest Lines(const PressureSettings& s, double f_req, int direction, double back) {
  LineRequest r;
  const double p1_active = (f_req + s.area_2_m2 * back) / s.area_1_m2;
  const double p2_active = (-f_req + s.area_1_m2 * back) / s.area_2_m2;
  const bool line1 = direction >= 0 ? p1_active >= 0.0 : p2_active < 0.0;
  if (line1) {
    r.active = 1;
    r.active_unclamped = p1_active;
    r.p1 = p1_active;
    r.p2 = back;
  } else {
    r.active = 2;
    r.active_unclamped = p2_active;
    r.p1 = back;
    r.p2 = p2_active;
  }
  return r;
}

}  // namespace

PressureOutputs CalculatePressures(const PressureSettings& s, const PressureInputs& in) {
  PressureOutputs out;
  if (in.controller_switch == ControllerSwitch::kNone) return out;
  const double u = in.controller_force_N;
  out.drag_compensation_N = DragCompensation(s, in.state, u, in.drag_estimate_N_m, in.slip_rad_per_s);
  out.force_request_N = u - in.detent_estimate_N - in.friction_estimate_N - out.drag_compensation_N;

  const LineRequest r = Lines(s, out.force_request_N, in.direction, in.back_pressure_Pa);
  out.active_line = r.active;
  out.active_line_saturated = r.active_unclamped > s.max_pressure_Pa;
  out.p1_req_Pa = std::clamp(r.p1, 0.0, s.max_pressure_Pa);
  out.p2_req_Pa = std::clamp(r.p2, 0.0, s.max_pressure_Pa);

  const LineRequest nominal = Lines(s, out.force_request_N, in.direction, in.nominal_back_pressure_Pa);
  out.saturated_at_nominal_back_pressure = nominal.active_unclamped > s.max_pressure_Pa;
  return out;
}

}  // namespace dctsync::sim
