#include "sim/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dctsync::sim::plant {

namespace {

constexpr double kInactive = -1.0;         // guard value of a guard that cannot fire in this mode
constexpr double kLocateTolerance_s = 2e-13;
constexpr std::size_t kPendingReserve = 64;
constexpr std::uint64_t kStallSteps = 20000;  // steps beyond the regular ones before an Advance is stalled
// A step with the sleeve held (Plant::Held, Plant::Anchored) may be this many times max_step_s: the
// fork is at rest or in closed form, and only ω_i is integrated, whose rate varies with the drag
// law alone (relative change < 1e-3 over 3.2 ms at the default step).
constexpr double kHeldStepFactor = 32.0;
// Bisections locating the sync-force maximum inside a long blocked step (to dt·2⁻²⁴ ≈ 0.2 ns).
constexpr int kPeakBisections = 24;
// The search for a guard's maximum inside a step (a double crossing): at most this many evaluations,
// ending once the bracket is below dt·2⁻²⁰ (3 ns at 3.2 ms; a maximum within ½|g''|·(3 ns)² of zero,
// < 1e-14 m for the positions, may pass unseen).
constexpr int kHiddenIterations = 24;
constexpr double kHiddenResolution = 0x1.0p-20;

// A guard fires when it reaches zero from below, or leaves zero upwards (a contact that was
// released exactly at its boundary and is pushed back into it).
bool Fires(double g_start, double g_end) { return (g_start < 0.0 && g_end >= 0.0) || (g_start == 0.0 && g_end > 0.0); }

int SideOf(double position_m) { return position_m >= 0.0 ? 1 : -1; }
std::size_t Index(int side) { return side > 0 ? 0 : 1; }
Gear GearOf(int side) { return side > 0 ? Gear::kPositive : Gear::kNegative; }
int SideOf(Gear gear) { return gear == Gear::kPositive ? 1 : gear == Gear::kNegative ? -1 : 0; }
bool SleeveHeld(const PlantModes& m) { return m.sleeve == SleeveMode::kBlocked || m.sleeve == SleeveMode::kAtEndStop; }

// splitmix64: a small, fast generator whose whole state is one integer in PlantState.
double NextUniform(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace

const char* EventKindName(PlantEventKind kind) {
  switch (kind) {
    case PlantEventKind::kForkStick: return "fork_stick";
    case PlantEventKind::kForkSlip: return "fork_slip";
    case PlantEventKind::kSyncArrival: return "sync_arrival";
    case PlantEventKind::kSyncPassed: return "sync_passed";
    case PlantEventKind::kSynchronized: return "synchronized";
    case PlantEventKind::kSyncReleased: return "sync_released";
    case PlantEventKind::kDoggingEntry: return "dogging_entry";
    case PlantEventKind::kDoggingSeparation: return "dogging_separation";
    case PlantEventKind::kDoggingExit: return "dogging_exit";
    case PlantEventKind::kDoggingMeshed: return "dogging_meshed";
    case PlantEventKind::kGearLocked: return "gear_locked";
    case PlantEventKind::kGearUnlocked: return "gear_unlocked";
    case PlantEventKind::kEndStopImpact: return "end_stop_impact";
    case PlantEventKind::kEndStopRest: return "end_stop_rest";
    case PlantEventKind::kEndStopRelease: return "end_stop_release";
  }
  return "unknown";
}

PlantSetup PlantSetupOf(const config::Config& config) {
  return {config.scenario.oil_temperature_C, config.scenario.output_speed_rad_per_s, config.seed,
          config.simulation};
}

// Forces, torques and the rates of [x_f, v_f, x_s, v_s, ω_i, impulse] at one instant.
struct Plant::Evaluation {
  double actuator_N = 0.0;
  double coupling_N = 0.0;
  double fork_other_N = 0.0;   // F_a,r: all forces on the fork but its friction
  double fork_friction_N = 0.0;
  double sleeve_other_N = 0.0;  // F_s,r: all forces on the sleeve but blocking, dogging, end stop
  double detent_N = 0.0;
  double sync_force_N = 0.0;
  double dogging_force_N = 0.0;
  double chamfer_force_N = 0.0;  // F_c ≥ 0 in contact
  double end_stop_force_N = 0.0;
  double sync_torque_Nm = 0.0;
  double dogging_torque_Nm = 0.0;
  double drag_torque_Nm = 0.0;
  std::array<double, 6> rate{};
};

enum Plant::Guard : int {
  kForkStop,
  kForkBreakaway,
  kSyncPositive,
  kSyncNegative,
  kSynchronized,
  kBlockRelease,
  kDoggingEntry,
  kDoggingSeparation,
  kDoggingRetreat,
  kGearLock,
  kGearUnlock,
  kEndStop,
  kEndStopRelease,
  kDetentBreakpoint,  // the free sleeve leaves the detent segment its closed form holds for
};

Plant::Plant(const PlantParams& params, const PlantSetup& setup)
    : hydraulics_(params.hydraulics),
      fork_(params.fork),
      anchored_fork_(params.fork, params.coupling, params.hydraulics),
      free_sleeve_(params.fork, params.coupling, params.sleeve, params.sleeve.detent, params.hydraulics),
      coupling_(params.coupling),
      sensor_(params.sensor),
      sleeve_(params.sleeve, params.sleeve.detent),
      dogging_(params.sleeve, params.shafts.input_inertia_kg_m2),
      synchronizer_(params.synchronizer),
      shafts_(params.shafts, setup.oil_temperature_C, setup.output_speed_rad_per_s),
      simulation_(setup.simulation),
      speed_noise_rad_per_s_(params.sensor.speed_noise_rad_per_s),
      seed_(setup.seed),
      decay_half_(hydraulics_.Decay(0.5 * setup.simulation.max_step_s)),
      decay_full_(hydraulics_.Decay(setup.simulation.max_step_s)) {}

PlantState Plant::InitialState(double input_speed_rad_per_s) const {
  PlantState s;
  s.x.input_speed_rad_per_s = input_speed_rad_per_s;
  s.pending.reserve(kPendingReserve);
  s.rng_state = seed_;
  Redraw(s, 1);
  Redraw(s, -1);
  Settle(s, nullptr);
  return s;
}

void Plant::Jolt(PlantState& s, double input_speed_rad_per_s) const {
  s.impact_impulse_N_m_s += shafts_.inertia_kg_m2() * (input_speed_rad_per_s - s.x.input_speed_rad_per_s);
  s.x.input_speed_rad_per_s = input_speed_rad_per_s;
}

void Plant::Redraw(PlantState& s, int side) const {
  const std::size_t i = Index(side);
  s.dogging_start_m[i] = dogging_.Start(NextUniform(s.rng_state));
  s.dogging_flank[i] = NextUniform(s.rng_state) < 0.5 ? 1 : -1;
  s.dogging_done[i] = false;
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
  if (s.pending_head == s.pending.size()) {
    s.pending.clear();
    s.pending_head = 0;
  } else if (s.pending.size() == s.pending.capacity() && s.pending_head > 0) {
    s.pending.erase(s.pending.begin(), s.pending.begin() + static_cast<std::ptrdiff_t>(s.pending_head));
    s.pending_head = 0;
  }
  s.pending.push_back(request);
}

void Plant::ApplyArrivedRequests(PlantState& s) {
  const double tolerance = 1e-12 * std::max(1.0, std::abs(s.x.t_s));
  while (s.pending_head < s.pending.size() && s.pending[s.pending_head].arrival_s <= s.x.t_s + tolerance) {
    s.p1_valve_request_Pa = s.pending[s.pending_head].p1_Pa;
    s.p2_valve_request_Pa = s.pending[s.pending_head].p2_Pa;
    ++s.pending_head;
  }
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
      sleeve_accel = e.sleeve_other_N / sleeve_.mass_kg();
      break;
    case SleeveMode::kBlocked:
      // Eq. 2.9: the blocker ring takes whatever pushes the sleeve outward.
      e.sync_force_N = sigma * std::max(0.0, sigma * e.sleeve_other_N);
      e.sync_torque_Nm = synchronizer_.Torque(e.sync_force_N, m.slip_sign_at_block);
      break;
    case SleeveMode::kAtEndStop:
      e.end_stop_force_N = -sigma * std::max(0.0, sigma * e.sleeve_other_N);
      break;
    case SleeveMode::kDogging: {
      const double flank_drag = m.flank * e.drag_torque_Nm;
      const double outward_accel = dogging_.Acceleration(sigma * e.sleeve_other_N, flank_drag);
      sleeve_accel = sigma * outward_accel;
      e.chamfer_force_N = dogging_.ContactForce(outward_accel, flank_drag);
      e.dogging_force_N = -sigma * e.chamfer_force_N;
      // The shaft follows the chamfer: J_i·dω_i/dt = J_i·d·k·q̈ = M_dogg + M_drag.
      e.dogging_torque_Nm =
          shafts_.inertia_kg_m2() * m.flank * dogging_.turn_rad_per_m() * outward_accel - e.drag_torque_Nm;
      break;
    }
  }
  const bool locked = m.locked_gear != Gear::kNeutral;
  const double shaft_torque = e.sync_torque_Nm + e.dogging_torque_Nm + e.drag_torque_Nm;
  e.rate = {m.fork == ForkMode::kStuck ? 0.0 : x.fork_velocity_m_per_s,
            fork_.Acceleration(m, x.fork_velocity_m_per_s, e.fork_other_N),
            x.sleeve_velocity_m_per_s,
            sleeve_accel,
            locked ? 0.0 : shaft_torque / shafts_.inertia_kg_m2(),
            locked ? 0.0 : shaft_torque};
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

std::array<double, 6> Plant::Rates(const PlantModes& m, const Evaluation& k1, const Kinematics& y) const {
  if (!Held(m)) return Evaluate(m, y).rate;
  // Fork and sleeve rest, so every force on them but the actuator's (which moves nothing while the
  // fork is stuck) is that of k1; the same sums as Evaluate's, so the result is bitwise the same.
  if (m.locked_gear != Gear::kNeutral) return {};
  const double torque = k1.sync_torque_Nm + k1.dogging_torque_Nm + shafts_.Drag(y.input_speed_rad_per_s);
  return {0.0, 0.0, 0.0, 0.0, torque / shafts_.inertia_kg_m2(), torque};
}

void Plant::Step(const PlantState& s, const Evaluation& k1, double dt, Kinematics& out, Evaluation& out_eval) const {
  const bool full = dt == simulation_.max_step_s;
  const double half_decay = full ? decay_half_ : hydraulics_.Decay(0.5 * dt);
  const double full_decay = full ? decay_full_ : half_decay * half_decay;
  const Kinematics& x = s.x;
  Kinematics mid = x, end = x;
  mid.t_s = x.t_s + 0.5 * dt;
  end.t_s = x.t_s + dt;
  mid.p1_Pa = Hydraulics::PressureAfter(x.p1_Pa, s.p1_valve_request_Pa, half_decay);
  mid.p2_Pa = Hydraulics::PressureAfter(x.p2_Pa, s.p2_valve_request_Pa, half_decay);
  end.p1_Pa = Hydraulics::PressureAfter(x.p1_Pa, s.p1_valve_request_Pa, full_decay);
  end.p2_Pa = Hydraulics::PressureAfter(x.p2_Pa, s.p2_valve_request_Pa, full_decay);
  out = end;
  if (Anchored(s.mode)) StepAnchored(s, k1, dt, half_decay, full_decay, out);
  else if (ExactFree(s)) StepFree(s, k1, dt, full_decay, out);
  else StepRk4(s, k1, dt, mid, out);
  out_eval = Evaluate(s.mode, out);
}

void Plant::StepRk4(const PlantState& s, const Evaluation& k1, double dt, const Kinematics& mid,
                    Kinematics& end) const {
  const Kinematics& x = s.x;
  auto set = [&x](Kinematics& y, const std::array<double, 6>& r, double h) {
    y.fork_position_m = x.fork_position_m + h * r[0];
    y.fork_velocity_m_per_s = x.fork_velocity_m_per_s + h * r[1];
    y.sleeve_position_m = x.sleeve_position_m + h * r[2];
    y.sleeve_velocity_m_per_s = x.sleeve_velocity_m_per_s + h * r[3];
    y.input_speed_rad_per_s = x.input_speed_rad_per_s + h * r[4];
    y.shaft_impulse_N_m_s = x.shaft_impulse_N_m_s + h * r[5];
  };
  Kinematics y = mid;
  set(y, k1.rate, 0.5 * dt);
  const std::array<double, 6> k2 = Rates(s.mode, k1, y);
  set(y, k2, 0.5 * dt);
  const std::array<double, 6> k3 = Rates(s.mode, k1, y);
  y = end;
  set(y, k3, dt);
  const std::array<double, 6> k4 = Rates(s.mode, k1, y);
  std::array<double, 6> r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = (k1.rate[i] + 2.0 * (k2[i] + k3[i]) + k4[i]) / 6.0;
  set(end, r, dt);
}

AnchoredFork::Motion Plant::AnchoredMotion(const PlantState& s, double t, double decay) const {
  const Kinematics& x = s.x;
  const double constant_N = hydraulics_.PistonForce(s.p1_valve_request_Pa, s.p2_valve_request_Pa);
  const double decaying_N =
      hydraulics_.PistonForce(x.p1_Pa - s.p1_valve_request_Pa, x.p2_Pa - s.p2_valve_request_Pa);
  return anchored_fork_.After(t, decay, x.fork_position_m, x.fork_velocity_m_per_s, x.sleeve_position_m,
                              s.mode.fork_direction, constant_N, decaying_N);
}

double Plant::PeakSyncForce(const PlantState& s, double dt) const {
  const Kinematics& x = s.x;
  const int sigma = s.mode.side;
  // Returns σ·dF_s,r/dt at t and sets `force` to F_s,r (the sleeve rests: its friction is zero, its detent constant).
  auto rise = [&](double t, double& force) {
    const double decay = hydraulics_.Decay(t);
    const AnchoredFork::Motion f = AnchoredMotion(s, t, decay);
    const double coupling = coupling_.Force(f.position_m, f.velocity_m_per_s, x.sleeve_position_m, 0.0);
    const double piston = hydraulics_.PistonForce(Hydraulics::PressureAfter(x.p1_Pa, s.p1_valve_request_Pa, decay),
                                                  Hydraulics::PressureAfter(x.p2_Pa, s.p2_valve_request_Pa, decay));
    const double accel = fork_.Acceleration(s.mode, f.velocity_m_per_s, piston - coupling);
    force = coupling + sleeve_.Detent(x.sleeve_position_m);
    return sigma * coupling_.Force(f.velocity_m_per_s, accel, 0.0, 0.0);  // F_fs is linear: k_fs·v + c_fs·a
  };
  double force = 0.0;
  if (rise(0.0, force) <= 0.0 || rise(dt, force) >= 0.0) return 0.0;  // no maximum inside the step
  double lo = 0.0, hi = dt;
  for (int i = 0; i < kPeakBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rise(mid, force) > 0.0 ? lo : hi) = mid;
  }
  rise(lo, force);
  return std::max(0.0, sigma * force);
}

void Plant::StepAnchored(const PlantState& s, const Evaluation& k1, double dt, double half_decay, double full_decay,
                         Kinematics& end) const {
  const Kinematics& x = s.x;
  const PlantModes& m = s.mode;
  const AnchoredFork::Motion half = AnchoredMotion(s, 0.5 * dt, half_decay), full = AnchoredMotion(s, dt, full_decay);
  end.fork_position_m = full.position_m;
  end.fork_velocity_m_per_s = full.velocity_m_per_s;
  if (m.locked_gear != Gear::kNeutral) return;
  // Sync impulse ∫M_a dt in closed form (M_a is linear in F_s,r = F_fs + F_s,det while blocked, eq. 2.9;
  // the sleeve rests, so its friction is zero); the drag, slow in ω_i, by RK4 on ω_i − ∫M_a dt / J_i.
  auto sync_impulse = [&](const AnchoredFork::Motion& f, double t) {
    if (m.sleeve != SleeveMode::kBlocked) return 0.0;
    return -m.slip_sign_at_block * synchronizer_.gain_m() * m.side * (f.coupling_impulse_N_s + k1.detent_N * t);
  };
  AddShaftImpulse(x, k1.drag_torque_Nm, dt, sync_impulse(half, 0.5 * dt), sync_impulse(full, dt), end);
}

void Plant::AddShaftImpulse(const Kinematics& x, double drag_Nm, double dt, double half_sync, double full_sync,
                            Kinematics& end) const {
  const double j = shafts_.inertia_kg_m2();
  const double d1 = drag_Nm;
  const double d2 = shafts_.Drag(x.input_speed_rad_per_s + (half_sync + 0.5 * dt * d1) / j);
  const double d3 = shafts_.Drag(x.input_speed_rad_per_s + (half_sync + 0.5 * dt * d2) / j);
  const double d4 = shafts_.Drag(x.input_speed_rad_per_s + (full_sync + dt * d3) / j);
  const double impulse = full_sync + dt * (d1 + 2.0 * (d2 + d3) + d4) / 6.0;
  end.input_speed_rad_per_s = x.input_speed_rad_per_s + impulse / j;
  end.shaft_impulse_N_m_s = x.shaft_impulse_N_m_s + impulse;
}

void Plant::StepFree(const PlantState& s, const Evaluation& k1, double dt, double full_decay, Kinematics& end) const {
  const Kinematics& x = s.x;
  const double constant_N = hydraulics_.PistonForce(s.p1_valve_request_Pa, s.p2_valve_request_Pa);
  const double decaying_N =
      hydraulics_.PistonForce(x.p1_Pa - s.p1_valve_request_Pa, x.p2_Pa - s.p2_valve_request_Pa);
  const int direction = s.mode.fork == ForkMode::kSliding ? s.mode.fork_direction : 0;
  const FreeSleeve::Motion m =
      free_sleeve_.After(free_sleeve_.Segment(x.sleeve_position_m), direction, dt, full_decay, x.fork_position_m,
                         x.fork_velocity_m_per_s, x.sleeve_position_m, x.sleeve_velocity_m_per_s, constant_N, decaying_N);
  end.fork_position_m = m.fork_position_m;
  end.fork_velocity_m_per_s = m.fork_velocity_m_per_s;
  end.sleeve_position_m = m.sleeve_position_m;
  end.sleeve_velocity_m_per_s = m.sleeve_velocity_m_per_s;
  if (s.mode.locked_gear == Gear::kNeutral) AddShaftImpulse(x, k1.drag_torque_Nm, dt, 0.0, 0.0, end);
}

void Plant::Guards(const PlantState& s, const Kinematics& x, const Evaluation& e, GuardValues& g) const {
  g.fill(kInactive);
  const PlantModes& m = s.mode;
  const double position = x.sleeve_position_m;
  if (m.fork == ForkMode::kSliding) g[kForkStop] = -m.fork_direction * x.fork_velocity_m_per_s;
  else g[kForkBreakaway] = std::abs(e.fork_other_N) - fork_.static_friction_N();
  const bool locked = m.locked_gear != Gear::kNeutral;
  switch (m.sleeve) {
    case SleeveMode::kFree: {
      g[kEndStop] = std::abs(position) - sleeve_.end_stop_m();
      if (ExactFree(s)) {
        const std::size_t segment = free_sleeve_.Segment(s.x.sleeve_position_m);
        g[kDetentBreakpoint] = std::max(position - free_sleeve_.upper_m(segment), free_sleeve_.lower_m(segment) - position);
      }
      if (locked) {
        g[kGearUnlock] = sleeve_.dogging_start_m() - SideOf(m.locked_gear) * position;
        break;
      }
      // A sleeve let through after synchronizing does not arrive again until it has been back inside.
      if (m.passed_sync_side != 1) g[kSyncPositive] = position - sleeve_.sync_position_m();
      if (m.passed_sync_side != -1) g[kSyncNegative] = -position - sleeve_.sync_position_m();
      const int side = SideOf(position);
      if (!s.dogging_done[Index(side)]) g[kDoggingEntry] = side * position - s.dogging_start_m[Index(side)];
      g[kGearLock] = side * position - sleeve_.dogging_end_m();
      break;
    }
    case SleeveMode::kBlocked:
      g[kSynchronized] = -m.slip_sign_at_block * Slip(x, m.side);
      g[kBlockRelease] = -m.side * e.sleeve_other_N;
      break;
    case SleeveMode::kDogging:
      g[kDoggingSeparation] = -e.chamfer_force_N;
      g[kDoggingRetreat] = s.dogging_start_m[Index(m.side)] - m.side * position;
      g[kGearLock] = m.side * position - sleeve_.dogging_end_m();
      break;
    case SleeveMode::kAtEndStop:
      g[kEndStopRelease] = -m.side * e.sleeve_other_N;
      break;
  }
}

void Plant::GuardSlopes(const PlantState& s, const Kinematics& x, const Evaluation& e, GuardValues& d) const {
  d.fill(0.0);
  const PlantModes& m = s.mode;
  if (m.fork == ForkMode::kSliding) d[kForkStop] = -m.fork_direction * e.rate[1];
  const double position = x.sleeve_position_m, v = x.sleeve_velocity_m_per_s;
  switch (m.sleeve) {
    case SleeveMode::kFree: {
      d[kEndStop] = SideOf(position) * v;
      if (m.locked_gear != Gear::kNeutral) {
        d[kGearUnlock] = -SideOf(m.locked_gear) * v;
      } else {
        d[kSyncPositive] = v;
        d[kSyncNegative] = -v;
        d[kDoggingEntry] = SideOf(position) * v;
        d[kGearLock] = SideOf(position) * v;
      }
      if (ExactFree(s)) {
        const std::size_t segment = free_sleeve_.Segment(s.x.sleeve_position_m);
        d[kDetentBreakpoint] =
            position - free_sleeve_.upper_m(segment) > free_sleeve_.lower_m(segment) - position ? v : -v;
      }
      return;
    }
    case SleeveMode::kDogging:
      d[kDoggingRetreat] = -m.side * v;
      d[kGearLock] = m.side * v;
      return;
    default:
      return;
  }
}

double Plant::HiddenCrossing(const PlantState& s, const Evaluation& k1, const GuardValues& g0, double dt,
                             const Kinematics& x1, const Evaluation& e1, const GuardValues& g1) const {
  GuardValues d0, d1, g, d;
  GuardSlopes(s, s.x, k1, d0);
  GuardSlopes(s, x1, e1, d1);
  // Guards negative at both ends that rise at the start and fall at the end have a maximum inside.
  std::array<bool, kGuardCount> rises_and_falls{};
  for (int i = 0; i < kGuardCount; ++i) rises_and_falls[i] = g0[i] < 0.0 && g1[i] < 0.0 && d0[i] > 0.0 && d1[i] < 0.0;
  Kinematics x;
  Evaluation e;
  double shortest = dt;
  // Illinois search for the root of guard `slope_guard`'s slope, returning early where any of `group`
  // has reached zero. The sleeve-position guards (slope ±v_s) share their maximum, where v_s = 0.
  auto search = [&](int slope_guard, auto in_group) {
    double lo = 0.0, hi = dt, d_lo = d0[slope_guard], d_hi = d1[slope_guard];
    int last = 0;
    for (int iteration = 0; iteration < kHiddenIterations && hi - lo > kHiddenResolution * dt; ++iteration) {
      double t = lo - d_lo * (hi - lo) / (d_hi - d_lo);
      if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
      Step(s, k1, t, x, e);
      Guards(s, x, e, g);
      for (int i = 0; i < kGuardCount; ++i)
        if (in_group(i) && g[i] >= 0.0) {
          shortest = std::min(shortest, t);
          return;
        }
      GuardSlopes(s, x, e, d);
      if (d[slope_guard] > 0.0) {
        lo = t;
        d_lo = d[slope_guard];
        if (last == 1) d_hi *= 0.5;
        last = 1;
      } else {
        hi = t;
        d_hi = d[slope_guard];
        if (last == -1) d_lo *= 0.5;
        last = -1;
      }
    }
  };
  if (rises_and_falls[kForkStop]) search(kForkStop, [](int i) { return i == kForkStop; });
  for (int i = 0; i < kGuardCount; ++i)
    if (i != kForkStop && rises_and_falls[i]) {
      search(i, [&](int j) { return j != kForkStop && rises_and_falls[j]; });
      break;
    }
  return shortest;
}

double Plant::Locate(const PlantState& s, const Evaluation& k1, double dt, int guard, double g_lo,
                     double g_hi) const {
  // Illinois regula falsi on the step length; returns a length at which the guard has fired. A
  // guard starting at zero (a contact left exactly at its boundary) fires only once it is positive:
  // a length too short to move the state would otherwise count and repeat the last event forever.
  const double g_start = g_lo;
  double lo = 0.0, hi = dt;
  int last = 0;
  Kinematics x;
  Evaluation e;
  GuardValues g;
  for (int iteration = 0; iteration < 100 && hi - lo > kLocateTolerance_s; ++iteration) {
    double tau = hi - g_hi * (hi - lo) / (g_hi - g_lo);
    if (!(tau > lo && tau < hi)) tau = 0.5 * (lo + hi);
    Step(s, k1, tau, x, e);
    Guards(s, x, e, g);
    if (Fires(g_start, g[guard])) {
      hi = tau;
      g_hi = g[guard];
      if (last == 1) g_lo *= 0.5;
      last = 1;
    } else {
      lo = tau;
      g_lo = g[guard];
      if (last == -1) g_hi *= 0.5;
      last = -1;
    }
  }
  return hi;
}

void Plant::Log(std::vector<PlantEvent>* events, PlantEventKind kind, const Kinematics& x, int side,
                double value) const {
  if (!events) return;
  events->push_back({kind, x.t_s, side, x.sleeve_position_m, x.sleeve_velocity_m_per_s,
                     Slip(x, side == 0 ? 1 : side), value});
}

void Plant::Transition(PlantState& s, int guard, std::vector<PlantEvent>* events) const {
  Kinematics& x = s.x;
  PlantModes& m = s.mode;
  const Evaluation e = Evaluate(m, x);
  switch (guard) {
    case kForkStop:
      x.fork_velocity_m_per_s = 0.0;
      if (fork_.Holds(e.fork_other_N)) {
        m.fork = ForkMode::kStuck;
        m.fork_direction = 0;
        Log(events, PlantEventKind::kForkStick, x, 0, e.fork_other_N);
      } else {
        m.fork_direction = e.fork_other_N > 0.0 ? 1 : -1;  // reverses at once: |F_a,r| > f_static
      }
      return;
    case kForkBreakaway:
      m.fork = ForkMode::kSliding;
      m.fork_direction = e.fork_other_N > 0.0 ? 1 : -1;
      Log(events, PlantEventKind::kForkSlip, x, 0, e.fork_other_N);
      return;
    case kSyncPositive:
    case kSyncNegative: {
      const int side = guard == kSyncPositive ? 1 : -1;
      const double slip = Slip(x, side);
      Redraw(s, side);
      if (std::abs(slip) < sleeve_.min_blocking_slip_rad_per_s()) {
        Log(events, PlantEventKind::kSyncPassed, x, side, 0.0);
        m.passed_sync_side = side;
        return;
      }
      Log(events, PlantEventKind::kSyncArrival, x, side, 0.0);
      x.sleeve_position_m = side * sleeve_.sync_position_m();
      x.sleeve_velocity_m_per_s = 0.0;  // stopped at once by the blocker ring (2.2.1)
      m.sleeve = SleeveMode::kBlocked;
      m.side = side;
      m.slip_sign_at_block = slip > 0.0 ? 1 : -1;
      s.peak_sync_force_N = 0.0;
      return;
    }
    case kSynchronized:
    case kBlockRelease:
      Log(events, guard == kSynchronized ? PlantEventKind::kSynchronized : PlantEventKind::kSyncReleased, x, m.side,
          s.peak_sync_force_N);
      if (guard == kSynchronized) m.passed_sync_side = m.side;
      m.sleeve = SleeveMode::kFree;
      m.side = 0;
      return;
    case kDoggingEntry: {
      const int side = SideOf(x.sleeve_position_m);
      const int flank = s.dogging_flank[Index(side)];
      const double outward = side * x.sleeve_velocity_m_per_s;
      const double flank_slip = flank * Slip(x, side);
      if (!dogging_.Touches(outward, flank_slip)) {
        s.dogging_done[Index(side)] = true;  // the shaft turns away faster than the chamfer asks
        return;
      }
      // A chamfer turning into the sleeve throws it back (after < 0) and the fork pushes it in again:
      // a Zeno series of ever weaker touches. A throw-back slower than contact_rest_speed_m_per_s
      // rests on the chamfer instead (as at the end stops), losing J_i·k·|after| of shaft momentum.
      double after = dogging_.SpeedAfterTouch(outward, flank_slip);
      if (after < 0.0 && -after < simulation_.contact_rest_speed_m_per_s) after = 0.0;
      Log(events, PlantEventKind::kDoggingEntry, x, side, after);
      x.sleeve_velocity_m_per_s = side * after;
      Jolt(s, shafts_.Reference(side) + flank * dogging_.turn_rad_per_m() * after);
      s.peak_chamfer_force_N = 0.0;
      m.sleeve = SleeveMode::kDogging;
      m.side = side;
      m.flank = flank;
      // Thrown back, the sleeve leaves the chamfer zone at once (the retreat guard starts at zero and rises):
      // the contact ends at this instant with the chamfer force of now, unless that pulls (Settle separates),
      // the sleeve left on the zone's boundary (≈1e-16 m from where the entry was located).
      // Left to the integrator, a step longer than the sleeve's reversal under the fork misses the exit.
      if (after < 0.0) {
        const double chamfer_N = Evaluate(m, x).chamfer_force_N;
        if (chamfer_N >= 0.0) {
          s.peak_chamfer_force_N = chamfer_N;
          x.sleeve_position_m = side * s.dogging_start_m[Index(side)];  // on the boundary: a return fires again
          Transition(s, kDoggingRetreat, events);
        }
      }
      return;
    }
    case kDoggingSeparation:
    case kDoggingRetreat:
      Log(events, guard == kDoggingSeparation ? PlantEventKind::kDoggingSeparation : PlantEventKind::kDoggingExit, x,
          m.side, s.peak_chamfer_force_N);
      if (guard == kDoggingSeparation) s.dogging_done[Index(m.side)] = true;
      m.sleeve = SleeveMode::kFree;
      m.side = 0;
      m.flank = 0;
      return;
    case kGearLock: {
      const int side = m.sleeve == SleeveMode::kDogging ? m.side : SideOf(x.sleeve_position_m);
      if (m.sleeve == SleeveMode::kDogging) Log(events, PlantEventKind::kDoggingMeshed, x, side, s.peak_chamfer_force_N);
      // The splines mesh (5.2, fig. 5.4): the output side, whose inertia the vehicle dominates, takes
      // the residual slip as one plastic impact, J_i·(i·ω_o − ω_i), booked as impact impulse.
      const double impulse = shafts_.inertia_kg_m2() * (shafts_.Reference(side) - x.input_speed_rad_per_s);
      Log(events, PlantEventKind::kGearLocked, x, side, impulse);
      Jolt(s, shafts_.Reference(side));
      m.locked_gear = GearOf(side);
      m.sleeve = SleeveMode::kFree;
      m.side = 0;
      m.flank = 0;
      return;
    }
    case kGearUnlock:
      Log(events, PlantEventKind::kGearUnlocked, x, SideOf(m.locked_gear), 0.0);
      m.locked_gear = Gear::kNeutral;
      return;
    case kEndStop: {
      const int side = SideOf(x.sleeve_position_m);
      const double impact = side * x.sleeve_velocity_m_per_s;
      const double rebound = sleeve_.restitution() * impact;
      Log(events, PlantEventKind::kEndStopImpact, x, side,
          sleeve_.penetration_per_speed_s() * impact + sleeve_.StaticPenetration(side * e.sleeve_other_N));
      x.sleeve_position_m = side * sleeve_.end_stop_m();
      if (rebound > simulation_.contact_rest_speed_m_per_s) {
        x.sleeve_velocity_m_per_s = -side * rebound;
      } else {
        x.sleeve_velocity_m_per_s = 0.0;
        m.sleeve = SleeveMode::kAtEndStop;
        m.side = side;
        Log(events, PlantEventKind::kEndStopRest, x, side, rebound);
      }
      return;
    }
    case kEndStopRelease:
      Log(events, PlantEventKind::kEndStopRelease, x, m.side, 0.0);
      m.sleeve = SleeveMode::kFree;
      m.side = 0;
      return;
    case kDetentBreakpoint:  // the next step's closed form is that of the segment beyond
    default:
      return;
  }
}

void Plant::Settle(PlantState& s, std::vector<PlantEvent>* events) const {
  for (int round = 0; round < 8; ++round) {
    const Evaluation e = Evaluate(s.mode, s.x);
    const PlantModes& m = s.mode;
    int guard = -1;
    if (m.fork == ForkMode::kStuck && !fork_.Holds(e.fork_other_N)) guard = kForkBreakaway;
    else if (m.sleeve == SleeveMode::kBlocked && m.side * e.sleeve_other_N <= 0.0) guard = kBlockRelease;
    else if (m.sleeve == SleeveMode::kAtEndStop && m.side * e.sleeve_other_N <= 0.0) guard = kEndStopRelease;
    else if (m.sleeve == SleeveMode::kDogging && e.chamfer_force_N < 0.0) guard = kDoggingSeparation;
    if (guard < 0) return;
    Transition(s, guard, events);
  }
}

bool Plant::Healthy(const Kinematics& x) const {
  const double p = simulation_.max_abs_position_m, w = simulation_.max_abs_speed_rad_per_s;
  return std::isfinite(x.p1_Pa) && std::isfinite(x.p2_Pa) && std::isfinite(x.fork_velocity_m_per_s) &&
         std::isfinite(x.sleeve_velocity_m_per_s) && std::isfinite(x.shaft_impulse_N_m_s) &&
         std::abs(x.fork_position_m) <= p && std::abs(x.sleeve_position_m) <= p &&
         std::abs(x.input_speed_rad_per_s) <= w;
}

AdvanceSummary Plant::Advance(PlantState& s, double t_end_s, std::vector<PlantEvent>* events,
                              PlantRecorder* recorder) const {
  Evaluation k1 = Evaluate(s.mode, s.x);
  GuardValues g0, g1;
  Guards(s, s.x, k1, g0);
  Kinematics x1;
  Evaluation e1;
  // Regular motion needs one step per max_step_s plus a few per located event; far more means the
  // located events chatter (a Zeno sequence) and time no longer advances.
  const double span_steps = std::max(0.0, t_end_s - s.x.t_s) / simulation_.max_step_s;
  const std::uint64_t step_budget = s.steps + static_cast<std::uint64_t>(16.0 * span_steps) + kStallSteps;
  while (s.x.t_s < t_end_s) {
    if (s.steps > step_budget) return {AdvanceStatus::kStalled, "the integrator stalled: located events chatter"};
    ApplyArrivedRequests(s);
    // Step lengths are exact (not t_next − t) so that full steps reuse the cached valve decay.
    double dt = Held(s.mode) || Anchored(s.mode) || ExactFree(s) ? kHeldStepFactor * simulation_.max_step_s
                                                                 : simulation_.max_step_s;
    double t_next = s.x.t_s + dt;
    auto stop_at = [&](double t) {
      if (t < t_next) {
        t_next = t;
        dt = t - s.x.t_s;
      }
    };
    stop_at(t_end_s);
    if (s.pending_head < s.pending.size()) stop_at(s.pending[s.pending_head].arrival_s);
    Step(s, k1, dt, x1, e1);
    Guards(s, x1, e1, g1);
    if (const double hidden = HiddenCrossing(s, k1, g0, dt, x1, e1, g1); hidden < dt) {
      dt = hidden;
      t_next = s.x.t_s + dt;
      Step(s, k1, dt, x1, e1);
      Guards(s, x1, e1, g1);
    }
    double tau = dt;
    int first = -1;  // the guard that fires first
    for (int i = 0; i < kGuardCount; ++i)
      if (Fires(g0[i], g1[i])) {
        const double tau_i = Locate(s, k1, dt, i, g0[i], g1[i]);
        if (first < 0 || tau_i < tau) {
          tau = tau_i;
          first = i;
        }
      }
    const bool fired = first >= 0;
    if (fired && tau < dt) {
      Step(s, k1, tau, x1, e1);
      Guards(s, x1, e1, g1);
    }
    if (!fired || tau == dt) x1.t_s = t_next;  // land exactly on the end or the valve switch
    if (s.mode.sleeve == SleeveMode::kDogging)
      s.peak_chamfer_force_N = std::max({s.peak_chamfer_force_N, k1.chamfer_force_N, e1.chamfer_force_N});
    if (s.mode.sleeve == SleeveMode::kBlocked) {
      // At the start (the fork's damper force jumps at arrival), inside and at the end of the step.
      const double inside = Anchored(s.mode) ? PeakSyncForce(s, x1.t_s - s.x.t_s) : 0.0;
      s.peak_sync_force_N =
          std::max({s.peak_sync_force_N, std::abs(k1.sync_force_N), inside, std::abs(e1.sync_force_N)});
    }
    const Kinematics before = s.x;
    s.x = x1;
    ++s.steps;
    s.peak_pressure_Pa = std::max({s.peak_pressure_Pa, x1.p1_Pa, x1.p2_Pa});
    if (s.mode.passed_sync_side != 0 && s.mode.passed_sync_side * s.x.sleeve_position_m < sleeve_.sync_position_m())
      s.mode.passed_sync_side = 0;
    if (recorder) recorder->OnStep(*this, before, s);
    if (!Healthy(s.x)) return {AdvanceStatus::kDiverged, "the plant state became non-finite or left the bounds"};
    if (!fired) {
      k1 = e1;
      g0 = g1;
      continue;
    }
    // The fork, the sleeve and the detent segment switch independently: one located instant may switch
    // each (the breakpoints coincide with l_synch, l_dogg,start and the end stops in the default table).
    auto group = [](int guard) { return guard == kForkStop || guard == kForkBreakaway ? 0 : guard == kDetentBreakpoint ? 2 : 1; };
    std::array<bool, 3> switched{};
    switched[group(first)] = true;
    Transition(s, first, events);
    for (int i = 0; i < kGuardCount; ++i)
      if (!switched[group(i)] && Fires(g0[i], g1[i])) {
        switched[group(i)] = true;
        Transition(s, i, events);
      }
    Settle(s, events);
    k1 = Evaluate(s.mode, s.x);
    Guards(s, s.x, k1, g0);
  }
  ApplyArrivedRequests(s);
  return {AdvanceStatus::kOk, "reached the end time"};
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
