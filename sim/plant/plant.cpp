// The plant's assembly, pressure commands, the forces at an instant, measurements and signals (the
// integrator is plant_integrator.cpp, the events plant_events.cpp).

#include "sim/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/plant/plant_internal.hpp"

namespace dctsync::sim::plant {

using namespace internal;

const char* EventKindName(PlantEventKind kind) {
  switch (kind) {
    case PlantEventKind::kForkStick: return "fork_stick";
    case PlantEventKind::kForkSlip: return "fork_slip";
    case PlantEventKind::kSyncArrival: return "sync_arrival";
    case PlantEventKind::kSyncPassed: return "sync_passed";
    case PlantEventKind::kSynchronized: return "synchronized";
    case PlantEventKind::kSyncReleased: return "sync_released";
    case PlantEventKind::kToothOffsetDrawn: return "tooth_offset_drawn";
    case PlantEventKind::kToothTouch: return "tooth_touch";
    case PlantEventKind::kToothSeparation: return "tooth_separation";
    case PlantEventKind::kToothRetreat: return "tooth_retreat";
    case PlantEventKind::kToothRatchet: return "tooth_ratchet";
    case PlantEventKind::kTeethMeshed: return "teeth_meshed";
    case PlantEventKind::kGearLocked: return "gear_locked";
    case PlantEventKind::kGearUnlocked: return "gear_unlocked";
    case PlantEventKind::kEndStopImpact: return "end_stop_impact";
    case PlantEventKind::kEndStopRest: return "end_stop_rest";
    case PlantEventKind::kEndStopRelease: return "end_stop_release";
  }
  return "unknown";
}

PlantSetup PlantSetupOf(const config::Config& config) {
  PlantSetup setup;
  setup.oil_temperature_C = config.scenario.oil_temperature_C;
  setup.output_speed_rad_per_s = config.scenario.output_speed_rad_per_s;
  setup.seed = config.seed;
  if (config.scenario.tooth_offset_fraction) setup.tooth_offset_fraction = *config.scenario.tooth_offset_fraction;
  setup.simulation = config.simulation;
  return setup;
}

Plant::Plant(const PlantParams& params, const PlantSetup& setup)
    : hydraulics_(params.hydraulics),
      fork_(params.fork),
      anchored_fork_(params.fork, params.coupling, params.hydraulics),
      free_sleeve_(params.fork, params.coupling, params.sleeve, params.sleeve.detent, params.hydraulics),
      coupling_(params.coupling),
      sensor_(params.sensor),
      sleeve_(params.sleeve, params.sleeve.detent),
      teeth_(params.sleeve, params.shafts.input_inertia_kg_m2),
      synchronizer_(params.synchronizer),
      shafts_(params.shafts, setup.oil_temperature_C, setup.output_speed_rad_per_s),
      simulation_(setup.simulation),
      speed_noise_rad_per_s_(params.sensor.speed_noise_rad_per_s),
      seed_(setup.seed),
      tooth_offset_fraction_(setup.tooth_offset_fraction),
      decay_half_(hydraulics_.Decay(0.5 * setup.simulation.max_step_s)),
      decay_full_(hydraulics_.Decay(setup.simulation.max_step_s)) {}

PlantState Plant::InitialState(double input_speed_rad_per_s) const {
  PlantState s;
  s.x.input_speed_rad_per_s = input_speed_rad_per_s;
  s.pending.reserve(kPendingReserve);
  s.rng_state = seed_;
  Settle(s, nullptr);
  return s;
}

void Plant::CommandPressures(PlantState& s, double t_s, double p1_request_Pa, double p2_request_Pa) const {
  const double arrival = t_s + hydraulics_.delay_s();
  const double tolerance = 1e-12 * std::max(1.0, std::abs(t_s));
  if (arrival < s.x.t_s - tolerance)
    throw std::logic_error("Plant::CommandPressures: request at t = " + std::to_string(t_s) +
                           " s would reach the valve before the state time " + std::to_string(s.x.t_s) + " s");
  if (s.pending_head < s.pending.size() && arrival < s.pending.back().arrival_s - tolerance)
    throw std::logic_error("Plant::CommandPressures: requests must be issued in time order");
  s.p1_request_Pa = p1_request_Pa;
  s.p2_request_Pa = p2_request_Pa;
  const PendingRequest request{arrival, hydraulics_.Saturate(p1_request_Pa), hydraulics_.Saturate(p2_request_Pa)};
  if (arrival <= s.x.t_s + tolerance) {
    s.p1_valve_request_Pa = request.p1_Pa;
    s.p2_valve_request_Pa = request.p2_Pa;
    return;
  }
  // A request equal to the one the valve will hold at its arrival changes nothing there, and would
  // only split a step (about a third of the requests of `normal`: the controller holding its output).
  const bool none_pending = s.pending_head == s.pending.size();
  const double p1_before_Pa = none_pending ? s.p1_valve_request_Pa : s.pending.back().p1_Pa;
  const double p2_before_Pa = none_pending ? s.p2_valve_request_Pa : s.pending.back().p2_Pa;
  if (request.p1_Pa == p1_before_Pa && request.p2_Pa == p2_before_Pa) return;
  if (none_pending) {
    s.pending.clear();
    s.pending_head = 0;
  } else if (s.pending.size() == s.pending.capacity() && s.pending_head > 0) {
    s.pending.erase(s.pending.begin(), s.pending.begin() + static_cast<std::ptrdiff_t>(s.pending_head));
    s.pending_head = 0;
  }
  s.pending.push_back(request);
}

bool Plant::ApplyArrivedRequests(PlantState& s) {
  const std::size_t first = s.pending_head;
  if (first == s.pending.size()) return false;
  const double tolerance = 1e-12 * std::max(1.0, std::abs(s.x.t_s));
  while (s.pending_head < s.pending.size() && s.pending[s.pending_head].arrival_s <= s.x.t_s + tolerance) {
    s.p1_valve_request_Pa = s.pending[s.pending_head].p1_Pa;
    s.p2_valve_request_Pa = s.pending[s.pending_head].p2_Pa;
    ++s.pending_head;
  }
  return s.pending_head != first;
}

Plant::Evaluation Plant::Evaluate(const PlantModes& m, const Kinematics& x) const {
  Evaluation e;
  e.actuator_N = hydraulics_.PistonForce(x.p1_Pa, x.p2_Pa);
  e.coupling_N = coupling_.Force(x.fork_position_m, x.fork_velocity_m_per_s, x.sleeve_position_m,
                                 x.sleeve_velocity_m_per_s);
  e.fork_other_N = e.actuator_N - e.coupling_N;
  e.fork_friction_N = fork_.Friction(m, x.fork_velocity_m_per_s, e.fork_other_N);
  e.detent_N = sleeve_.Detent(x.sleeve_position_m);
  e.sleeve_other_N = e.coupling_N + sleeve_.Friction(x.sleeve_velocity_m_per_s) + e.detent_N;
  e.drag_torque_Nm = shafts_.Drag(x.input_speed_rad_per_s);
  const double sigma = m.side;
  double sleeve_accel = 0.0;
  switch (m.sleeve) {
    case SleeveMode::kFree:
      sleeve_accel = sleeve_.Acceleration(e.sleeve_other_N);
      break;
    case SleeveMode::kBlocked:
      // Eq. 2.9: the blocker ring takes whatever pushes the sleeve outward.
      e.sync_force_N = sigma * std::max(0.0, sigma * e.sleeve_other_N);
      e.sync_torque_Nm = synchronizer_.Torque(e.sync_force_N, m.slip_sign_at_block);
      break;
    case SleeveMode::kAtEndStop:
      e.end_stop_force_N = -sigma * std::max(0.0, sigma * e.sleeve_other_N);
      break;
    case SleeveMode::kOnFlank: {
      // The tooth plane's applied forces: σ·F_s,r along q, M_drag/r along y (DogTeeth).
      const double applied_q = sigma * e.sleeve_other_N, applied_y = e.drag_torque_Nm / teeth_.radius_m();
      ToothForce f;
      if (m.slide != 0) {
        f = teeth_.FlankSliding(m.flank, m.slide, applied_q, applied_y, &e.chamfer_force_N);
        sleeve_accel = sigma * sleeve_.Acceleration(applied_q + f.q_N);
        const ToothVelocity v = ToothVelocityOf(x, m.side);
        e.tooth_friction_power_W = teeth_.friction() * std::abs(e.chamfer_force_N * teeth_.FlankSlideRate(m.flank, v));
      } else {
        f = teeth_.FlankHolding(m.flank, applied_q, applied_y, &e.chamfer_force_N, &e.tooth_tangential_N);
      }
      e.tooth_force_N = std::max(0.0, -f.q_N);
      e.dogging_force_N = sigma * f.q_N;
      e.dogging_torque_Nm = teeth_.radius_m() * f.y_N;
      break;
    }
    case SleeveMode::kOnTip: {
      // The land holds the sleeve at q_tip with N = σ·F_s,r; its friction μ_c·N·r brakes the slip.
      const double normal = sigma * e.sleeve_other_N;
      e.chamfer_force_N = normal;
      e.tooth_force_N = std::max(0.0, normal);
      e.dogging_force_N = -sigma * normal;
      if (m.slide != 0) {
        e.dogging_torque_Nm = -m.slide * teeth_.friction() * teeth_.radius_m() * normal;
        e.tooth_friction_power_W = std::abs(e.dogging_torque_Nm * Slip(x, m.side));
      } else {
        e.dogging_torque_Nm = -e.drag_torque_Nm;
      }
      break;
    }
  }
  const bool held = ShaftHeld(m);
  const double shaft_torque = e.sync_torque_Nm + e.dogging_torque_Nm + e.drag_torque_Nm;
  e.rate = {m.fork == ForkMode::kStuck ? 0.0 : x.fork_velocity_m_per_s,
            fork_.Acceleration(m, x.fork_velocity_m_per_s, e.fork_other_N),
            x.sleeve_velocity_m_per_s,
            sleeve_accel,
            held ? 0.0 : shafts_.AngularAcceleration(shaft_torque),
            held ? 0.0 : shaft_torque,
            x.input_speed_rad_per_s};
  return e;
}

bool Plant::Held(const PlantModes& m) { return m.fork == ForkMode::kStuck && SleeveHeld(m); }

bool Plant::Anchored(const PlantModes& m) const {
  return m.fork == ForkMode::kSliding && SleeveHeld(m) && anchored_fork_.available();
}

bool Plant::ExactFree(const PlantState& s) const {
  return simulation_.free_motion == FreeMotion::kExact && s.mode.sleeve == SleeveMode::kFree &&
         free_sleeve_.available_at(s.x.sleeve_position_m, s.mode.fork == ForkMode::kSliding);
}

double Plant::UnwrappedOffset(const PlantState& s, const Kinematics& x, int side) const {
  return teeth_.radius_m() * (x.input_angle_rad - shafts_.Reference(side) * x.t_s) + s.tooth_anchor_m[Index(side)];
}

double Plant::CellOffset(const PlantState& s, const Kinematics& x, int side) const {
  const double start = UnwrappedOffset(s, s.x, side);
  return UnwrappedOffset(s, x, side) - (start - teeth_.Wrap(start));
}

ToothVelocity Plant::ToothVelocityOf(const Kinematics& x, int side) const {
  return {side * x.sleeve_velocity_m_per_s, teeth_.radius_m() * Slip(x, side)};
}

void Plant::ApplyToothVelocity(PlantState& s, int side, const ToothVelocity& v) const {
  s.tooth_energy_J[Index(side)] += teeth_.Energy(ToothVelocityOf(s.x, side)) - teeth_.Energy(v);
  s.x.sleeve_velocity_m_per_s = side * v.q_m_per_s;
  Jolt(s, shafts_.Reference(side) + v.y_m_per_s / teeth_.radius_m());
}

Kinematics Plant::Within(const Kinematics& before, const PlantState& after, double t_s) const {
  PlantState s;
  s.x = before;
  s.mode = after.mode;
  s.p1_valve_request_Pa = after.p1_valve_request_Pa;
  s.p2_valve_request_Pa = after.p2_valve_request_Pa;
  Kinematics x;
  Evaluation e;
  Step(s, Evaluate(s.mode, before), t_s - before.t_s, x, e);
  x.t_s = t_s;
  return x;
}

Measurement Plant::Measure(const Kinematics& x, std::mt19937_64* rng) const {
  Measurement y;
  y.y1_fork_position_m = sensor_.Measure(x.fork_position_m, x.fork_velocity_m_per_s, x.sleeve_velocity_m_per_s, rng);
  y.y2_input_speed_rad_per_s = x.input_speed_rad_per_s;
  y.y3_output_speed_rad_per_s = shafts_.output_speed_rad_per_s();
  if (rng && speed_noise_rad_per_s_ > 0.0) {
    std::normal_distribution<double> noise(0.0, speed_noise_rad_per_s_);
    y.y2_input_speed_rad_per_s += noise(*rng);
    y.y3_output_speed_rad_per_s += noise(*rng);
  }
  return y;
}

PlantSignals Plant::Signals(const PlantModes& mode, const Kinematics& x) const {
  const Evaluation e = Evaluate(mode, x);
  PlantSignals out;
  out.actuator_force_N = e.actuator_N;
  out.coupling_force_N = e.coupling_N;
  out.fork_friction_N = e.fork_friction_N;
  out.sync_force_N = e.sync_force_N;
  out.detent_force_N = e.detent_N;
  out.dogging_force_N = e.dogging_force_N;
  out.end_stop_force_N = e.end_stop_force_N;
  out.sync_torque_Nm = e.sync_torque_Nm;
  out.dogging_torque_Nm = e.dogging_torque_Nm;
  out.drag_torque_Nm = e.drag_torque_Nm;
  out.slip_positive_rad_per_s = Slip(x, 1);
  out.slip_negative_rad_per_s = Slip(x, -1);
  return out;
}

}  // namespace dctsync::sim::plant
